#include "support/ratio_estimate.hpp"

#include <cmath>
#include <numeric>

#include "support/error.hpp"
#include "support/text.hpp"

namespace footlab::support {

double student_t_975(std::size_t df) {
  ensure(df >= 1, "student_t_975: no degree of freedom");
  // Two-sided 95 % quantiles for df = 1 .. 30, then 40, 60, 120 (standard tables).
  static const double table[] = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                 2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                 2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
  if (df <= 30) return table[df - 1];
  if (df <= 40) return 2.021;
  if (df <= 60) return 2.000;
  if (df <= 120) return 1.980;
  return df <= 1000 ? 1.962 : 1.960;
}

namespace {
double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }
double sample_variance(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / double(v.size() - 1);
}
Estimate interval(double value, double se, std::size_t df, std::size_t samples) {
  const double h = student_t_975(df) * se;
  return {value, value - h, value + h, samples};
}
}  // namespace

Estimate mean_estimate(const std::vector<double>& s) {
  ensure(!s.empty(), "mean_estimate: no sample");
  const double m = mean(s);
  if (s.size() < 2) return {m, m, m, 1};
  return interval(m, std::sqrt(sample_variance(s) / double(s.size())), s.size() - 1, s.size());
}

Estimate paired_ratio(const std::vector<double>& a, const std::vector<double>& b) {
  ensure(a.size() == b.size() && a.size() >= 2, "paired_ratio: two pairs at least, as many a as b");
  const double ma = mean(a), mb = mean(b);
  ensure(mb > 0, "paired_ratio: the denominator's mean is not positive");
  const double r = ma / mb;
  std::vector<double> d(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - r * b[i];
  return interval(r, std::sqrt(sample_variance(d) / double(d.size())) / mb, a.size() - 1, a.size());
}

Estimate ratio_of_group_means(const std::vector<std::vector<double>>& a, const std::vector<std::vector<double>>& b) {
  ensure(a.size() == b.size() && !a.empty(), "ratio_of_group_means: as many groups of a as of b, one at least");
  double sa = 0, sb = 0, va = 0, vb = 0;
  std::size_t df = 0, samples = 0;
  for (std::size_t g = 0; g < a.size(); ++g) {
    ensure(a[g].size() >= 2 && b[g].size() >= 2, "ratio_of_group_means: a group with fewer than two samples");
    sa += mean(a[g]), sb += mean(b[g]);
    va += sample_variance(a[g]) / double(a[g].size());
    vb += sample_variance(b[g]) / double(b[g].size());
    df += a[g].size() + b[g].size() - 2;
    samples += a[g].size() + b[g].size();
  }
  ensure(sb > 0, "ratio_of_group_means: the denominator's sum is not positive");
  const double r = sa / sb;
  return interval(r, std::sqrt(va + r * r * vb) / sb, df, samples);
}

Decision above(const Estimate& e, double threshold) {
  if (e.lo > threshold) return Decision::yes;
  if (e.hi <= threshold) return Decision::no;
  return Decision::undecided;
}

const char* to_string(Decision d) {
  switch (d) {
    case Decision::yes: return "yes";
    case Decision::no: return "no";
    case Decision::undecided: return "undecided";
  }
  return "?";
}

std::string format_estimate(const Estimate& e, int digits) {
  return format_measured(e.value, digits) + " [" + format_measured(e.lo, digits) + ", " + format_measured(e.hi, digits) + "]";
}

}  // namespace footlab::support
