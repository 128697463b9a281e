#pragma once
// Means and ratios of measured means with their 95 % confidence intervals, and the decision a
// claim draws from them: a ratio is beyond a threshold when its whole interval is, within it when
// its whole interval is, and undecided otherwise (more runs are needed to say). Two-sided
// intervals from Student's t (delta method for the ratios), so that a handful of runs gives a wide
// interval rather than a confident order that the next run reverses.
#include <cstddef>
#include <string>
#include <vector>

namespace footlab::support {

// Student's t quantile at 0.975 for `df` degrees of freedom (df >= 1; the normal's 1.96 beyond 1000).
double student_t_975(std::size_t df);

struct Estimate {
  double value = 0, lo = 0, hi = 0;  // the estimate and its 95 % interval
  std::size_t samples = 0;
};

// The mean of the samples (two at least for an interval; with one, lo = hi = the sample).
Estimate mean_estimate(const std::vector<double>& samples);

// Paired samples (a[r], b[r]) of round r, measured side by side: mean(a) / mean(b), its interval by
// the delta method on the differences a[r] - R b[r] (what the rounds share, such as the machine's
// load in that round, cancels).
Estimate paired_ratio(const std::vector<double>& a, const std::vector<double>& b);

// Independent groups (a goal each): the ratio of the sums of the groups' means,
// sum_g mean(a[g]) / sum_g mean(b[g]), its interval by the delta method from the groups' sample
// variances (each group needs two samples at least), sum_g (n_g - 1) degrees of freedom.
Estimate ratio_of_group_means(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b);

enum class Decision { yes, no, undecided };
// Is the estimated quantity above `threshold`? yes when lo > threshold, no when hi <= threshold.
Decision above(const Estimate& e, double threshold);
const char* to_string(Decision d);
// "1.23 [1.05, 1.41]"
std::string format_estimate(const Estimate& e, int digits = 3);

}  // namespace footlab::support
