#include "planners/wpg/dynamic_filter.hpp"

#include <Eigen/Sparse>
#include <algorithm>
#include <limits>

#include "planners/wpg/feasibility.hpp"

namespace footlab::planners::wpg {

namespace {

// Delta - h Delta'' = e in least squares over the samples 1..n-2 (Delta'' by the three-point
// stencil of the sample times), the unknowns Delta_2..Delta_{n-3}; the ends are given:
// Delta_0 = Delta_1 = a, Delta_{n-2} = Delta_{n-1} = b (at rest there). One factorisation for
// both axes and every pass: the times and heights do not change.
class ErrorModel {
 public:
  ErrorModel(const std::vector<double>& t, const std::vector<double>& h, double lambda) : n_(t.size()) {
    const int rows = static_cast<int>(n_) - 2, unknowns = static_cast<int>(n_) - 4;
    std::vector<Eigen::Triplet<double>> a, ends;
    for (int i = 1; i <= rows; ++i) {
      const double hm = t[i] - t[i - 1], hp = t[i + 1] - t[i];
      const double cm = 2 / (hm * (hm + hp)), cp = 2 / (hp * (hm + hp));
      const double coefficient[3] = {-h[i] * cm, 1 + h[i] * (cm + cp), -h[i] * cp};
      for (int k = 0; k < 3; ++k) {
        const int j = i - 1 + k;
        if (j < 2) ends.emplace_back(i - 1, 0, coefficient[k]);
        else if (j > rows - 1) ends.emplace_back(i - 1, 1, coefficient[k]);
        else a.emplace_back(i - 1, j - 2, coefficient[k]);
      }
    }
    A_.resize(rows, unknowns);
    A_.setFromTriplets(a.begin(), a.end());
    ends_.resize(rows, 2);
    ends_.setFromTriplets(ends.begin(), ends.end());
    Eigen::SparseMatrix<double> normal = A_.transpose() * A_;
    Eigen::SparseMatrix<double> identity(unknowns, unknowns);
    identity.setIdentity();
    ldlt_.compute(normal + lambda * identity);
  }
  // Delta of one axis for the error e (n values) with the ends a and b.
  std::vector<double> correction(const std::vector<double>& e, double a, double b) const {
    const Eigen::Index rows = A_.rows();
    Eigen::VectorXd rhs = Eigen::Map<const Eigen::VectorXd>(e.data() + 1, rows) - ends_ * Eigen::Vector2d(a, b);
    const Eigen::VectorXd x = ldlt_.solve(A_.transpose() * rhs);
    std::vector<double> d(n_);
    d[0] = d[1] = a, d[n_ - 2] = d[n_ - 1] = b;
    for (Eigen::Index j = 0; j < x.size(); ++j) d[static_cast<std::size_t>(j) + 2] = x[j];
    return d;
  }

 private:
  std::size_t n_;
  Eigen::SparseMatrix<double> A_, ends_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
};

bool all_reachable(const std::vector<Sample>& samples) {
  return std::all_of(samples.begin(), samples.end(), [](const Sample& s) { return s.reachable; });
}

// The largest distance between the planned ZMP and `zmp`, the multibody ZMP of the samples.
double max_deviation(const std::vector<Sample>& samples, const std::vector<Eigen::Vector2d>& zmp) {
  double d = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) d = std::max(d, (samples[i].state.zmp - zmp[i]).norm());
  return d;
}

// The pendulum's h = z / (z'' + g) at each sample: z its height, lowered with the waist.
std::vector<double> pendulum_heights(const robot::Robot& robot, const std::vector<Sample>& s) {
  const std::size_t n = s.size();
  const robot::GaitParameters& G = robot.gait;
  std::vector<double> z(n), h(n);
  for (std::size_t i = 0; i < n; ++i) z[i] = com_height(robot, s[i].state);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = std::clamp<std::size_t>(i, 1, n - 2);
    const double hm = s[c].t - s[c - 1].t, hp = s[c + 1].t - s[c].t;
    const double zdd = 2 * ((z[c + 1] - z[c]) / hp - (z[c] - z[c - 1]) / hm) / (hm + hp);
    h[i] = z[i] / (zdd + G.g);
  }
  return h;
}

void set_offsets(const robot::Robot& robot, const std::vector<Sample>& given, const std::vector<Eigen::Vector2d>& offset,
                 double scale, std::vector<Sample>& out) {
  out = given;
  for (std::size_t i = 0; i < out.size(); ++i) out[i].state.waist_offset += scale * offset[i];
  solve_ik(robot, out);
}

}  // namespace

DynamicFilterReport filter_waist(const robot::Robot& robot, const robot::SelfCollision& collision,
                                 std::vector<Sample>& samples, const DynamicFilterOptions& options) {
  DynamicFilterReport report;
  const std::size_t n = samples.size();
  if (n < 6 || !all_reachable(samples)) {
    report.scale = 0;
    return report;
  }
  std::vector<Eigen::Vector2d> zmp = multibody_zmp(robot, samples);
  report.deviation_before = report.deviation_after = max_deviation(samples, zmp);
  const std::vector<Sample> given = samples;
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = samples[i].t;
  const ErrorModel model(t, pendulum_heights(robot, samples), options.regularisation);

  std::vector<Eigen::Vector2d> offset(n, Eigen::Vector2d::Zero()), best = offset;
  double best_deviation = report.deviation_before;
  std::vector<double> ex(n), ey(n);
  for (int pass = 1; pass <= options.iterations; ++pass) {
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d e = samples[i].state.zmp - zmp[i];
      ex[i] = e.x(), ey[i] = e.y();
    }
    // At a rest end the waist moves by the end's own error, which there is the static one (the
    // multibody CoM beside the pendulum's) up to the finite differences' acceleration.
    const std::vector<double> cx = model.correction(ex, ex[0], ex[n - 1]), cy = model.correction(ey, ey[0], ey[n - 1]);
    // A pass that would take the waist out of the legs' reach is shortened (halved, at most
    // three times); the filter ends where no part of it is in reach. (Fading the correction out
    // only around the samples out of reach was tried: its own accelerations raise the largest
    // deviation, and fewer transitions end with f_sigma >= 0.)
    bool reached = false;
    double share = options.relaxation;
    for (int tries = 0; tries < 4 && !reached; ++tries, share /= 2) {
      std::vector<Eigen::Vector2d> trial = offset;
      for (std::size_t i = 0; i < n; ++i) trial[i] += share * Eigen::Vector2d(cx[i], cy[i]);
      set_offsets(robot, given, trial, 1, samples);
      if ((reached = all_reachable(samples))) offset = std::move(trial);
    }
    if (!reached) break;
    zmp = multibody_zmp(robot, samples);
    const double deviation = max_deviation(samples, zmp);
    if (deviation < best_deviation) best_deviation = deviation, best = offset, report.passes = pass;
  }

  // The share of the offsets kept: the one of 1, 3/4, 1/2, 1/4, 0 whose motion has the largest
  // f_sigma (eq. 3.3: moving the waist trades the ZMP's deviation for the joints' margins), among
  // those that keep §5.1.1's criterion (reachability alone if the motion as given broke it); one
  // evaluation of eq. 3.3 per share gives both, its minima being §5.1.1's distances.
  auto keeps_criterion = [](const Feasibility& f) {
    return f.reachable && f.min_self_distance > 0 && f.min_joint_margin >= -kJointLimitRounding;
  };
  constexpr double kShares[] = {1.0, 0.75, 0.5, 0.25, 0.0};
  std::vector<Feasibility> f;
  for (double share : kShares) {
    set_offsets(robot, given, best, share, samples);
    f.push_back(evaluate_feasibility(robot, collision, samples, options.margins));
  }
  const bool given_feasible = keeps_criterion(f.back());
  std::size_t chosen = f.size();  // none yet; ties go to the larger share (the earlier)
  for (std::size_t k = 0; k < f.size(); ++k) {
    const bool allowed = k + 1 == f.size() || (f[k].reachable && (!given_feasible || keeps_criterion(f[k])));
    if (allowed && (chosen == f.size() || f[k].f_sigma > f[chosen].f_sigma)) chosen = k;
  }
  report.scale = kShares[chosen];
  set_offsets(robot, given, best, report.scale, samples);
  report.deviation_after = f[chosen].max_zmp_deviation;
  for (const Eigen::Vector2d& o : best) report.max_offset = std::max(report.max_offset, report.scale * o.norm());
  if (report.scale == 0) report.passes = 0;
  return report;
}

support::Json DynamicFilterReport::to_json() const {
  return {{"max_zmp_deviation_before_m", deviation_before},
          {"max_zmp_deviation_after_m", deviation_after},
          {"max_waist_offset_m", max_offset},
          {"scale", scale},
          {"passes", passes}};
}

}  // namespace footlab::planners::wpg
