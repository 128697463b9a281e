#include "bounds/tightness.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include "support/parallel.hpp"

namespace footlab::bounds {

using Eigen::Vector3d;
using Ipopt::Index;
using Ipopt::Number;

namespace {

// The variables of the search: the configuration (gamma, azimuth of L, lambda, theta), the
// direction of dL (azimuth, elevation) and the point on one sphere (azimuth, elevation).
constexpr Index kVariables = 8;
constexpr Index kConstraints = 2;  // tilt and length of L + dL (the restrictions after the motion)

struct Candidate {
  Perturbation perturbation;
  int sphere = 0;
  Vector3d point = Vector3d::Zero();  // body coordinates
  double displacement = 0;
};

class DisplacementProblem : public Ipopt::TNLP {
 public:
  DisplacementProblem(const Parameters& p, const TightnessQuery& q, const Candidate& start)
      : p_(p), q_(q), sphere_(leg_spheres(p)[static_cast<size_t>(start.sphere)]),
        sign_(start.perturbation.dtheta < 0 ? -1.0 : 1.0), scale_(std::max(1e-12, start.displacement)) {
    const Perturbation& s = start.perturbation;
    x0_ = {leg_tilt(s.from.L), std::atan2(s.from.L.y(), s.from.L.x()), knee_angle(p, s.from.L), s.from.theta,
           std::atan2(s.dL.y(), s.dL.x()), std::asin(std::clamp(s.dL.z() / s.dL.norm(), -1.0, 1.0)), 0, 0};
    const Vector3d v = (start.point - sphere_.centre).normalized();
    x0_[6] = std::atan2(v.y(), v.x());
    x0_[7] = std::asin(std::clamp(v.z(), -1.0, 1.0));
    best_ = x0_;
  }

  Perturbation perturbation(const Number* x) const {
    Perturbation s;
    const double length = 2 * p_.l * std::sin(x[2] / 2);
    s.from.L = length * Vector3d(std::sin(x[0]) * std::cos(x[1]), std::sin(x[0]) * std::sin(x[1]), -std::cos(x[0]));
    s.from.theta = x[3];
    s.dL = q_.dL * Vector3d(std::cos(x[5]) * std::cos(x[4]), std::cos(x[5]) * std::sin(x[4]), std::sin(x[5]));
    s.dtheta = sign_ * q_.dtheta;
    s.to.L = s.from.L + s.dL;
    s.to.theta = s.from.theta + s.dtheta;
    return s;
  }
  Vector3d point(const Number* x) const {
    return sphere_.centre + sphere_.radius * Vector3d(std::cos(x[7]) * std::cos(x[6]), std::cos(x[7]) * std::sin(x[6]), std::sin(x[7]));
  }
  const std::array<double, kVariables>& solution() const { return best_; }
  bool converged() const { return converged_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = kVariables;
    m = kConstraints;
    nnz_jac_g = kVariables * kConstraints;
    nnz_h_lag = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    for (Index i = 0; i < kVariables; ++i) {
      xl[i] = -4 * kPi;
      xu[i] = 4 * kPi;
    }
    // The restrictions, shrunk by a hair so that Ipopt's answer (which may sit on a constraint up
    // to its tolerance) is within them when checked exactly.
    const double hair = 1e-9;
    xl[0] = 0, xu[0] = p_.gamma_max - hair;
    xl[2] = p_.lambda_min + hair, xu[2] = p_.lambda_max - hair;
    gl[0] = std::cos(p_.gamma_max) + hair, gu[0] = 1;  // cos(gamma') of L + dL
    gl[1] = 2 * p_.l * std::sin(p_.lambda_min / 2) + hair;  // ||L + dL||
    gu[1] = 2 * p_.l * std::sin(p_.lambda_max / 2) - hair;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    std::copy(x0_.begin(), x0_.end(), x);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override { return objective(x, f); }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    std::array<double, kVariables> y;
    std::copy(x, x + kVariables, y.begin());
    for (Index i = 0; i < kVariables; ++i) {
      const double h = 1e-7 * std::max(1.0, std::fabs(x[i]));
      double fp = 0, fm = 0;
      y[static_cast<size_t>(i)] = x[i] + h;
      const bool ok_p = objective(y.data(), fp);
      y[static_cast<size_t>(i)] = x[i] - h;
      const bool ok_m = objective(y.data(), fm);
      y[static_cast<size_t>(i)] = x[i];
      if (!ok_p || !ok_m) return false;
      grad[i] = (fp - fm) / (2 * h);
    }
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index r = 0, k = 0; r < kConstraints; ++r)
        for (Index c = 0; c < kVariables; ++c, ++k) rows[k] = r, cols[k] = c;
      return true;
    }
    std::array<double, kVariables> y;
    std::copy(x, x + kVariables, y.begin());
    for (Index c = 0; c < kVariables; ++c) {
      const double h = 1e-7 * std::max(1.0, std::fabs(x[c]));
      double gp[kConstraints], gm[kConstraints];
      y[static_cast<size_t>(c)] = x[c] + h;
      constraints(y.data(), gp);
      y[static_cast<size_t>(c)] = x[c] - h;
      constraints(y.data(), gm);
      y[static_cast<size_t>(c)] = x[c];
      for (Index r = 0; r < kConstraints; ++r) values[r * kVariables + c] = (gp[r] - gm[r]) / (2 * h);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    converged_ = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
    std::copy(x, x + kVariables, best_.begin());
  }

 private:
  bool objective(const Number* x, Number& f) const {
    const Perturbation s = perturbation(x);
    const auto from = inverse_kinematics(p_, s.from);
    const auto to = inverse_kinematics(p_, s.to);
    if (!from || !to) return false;
    const double d = point_displacement(*from, *to, sphere_.body, point(x)) / scale_;
    f = -d * d;  // Ipopt minimises; scaled to order 1 so that its tolerances mean the same at every size
    return true;
  }
  void constraints(const Number* x, Number* g) const {
    const Perturbation s = perturbation(x);
    g[0] = -s.to.L.z() / s.to.L.norm();
    g[1] = s.to.L.norm();
  }

  Parameters p_;
  TightnessQuery q_;
  BodySphere sphere_;
  double sign_;
  double scale_;
  std::array<double, kVariables> x0_{}, best_{};
  bool converged_ = false;
};

Candidate evaluate(const DisplacementSampler& sampler, const Perturbation& s) {
  Candidate c;
  c.perturbation = s;
  const auto from = inverse_kinematics(sampler.params, s.from);
  const auto to = inverse_kinematics(sampler.params, s.to);
  if (!from || !to) return c;
  const Displacement d = largest_displacement(sampler, *from, *to);
  c.displacement = d.largest;
  c.sphere = d.sphere;
  c.point = d.point;
  if (c.sphere < 0) {  // on a cylinder (Lemma 4.3.1 says the spheres hold the maximum): start on the best sphere
    c.sphere = static_cast<int>(std::max_element(d.per_sphere.begin(), d.per_sphere.end()) - d.per_sphere.begin());
    c.point = sampler.spheres[static_cast<size_t>(c.sphere)].centre +
              sampler.spheres[static_cast<size_t>(c.sphere)].radius * Vector3d::UnitX();
  }
  return c;
}

}  // namespace

TightnessResult maximise_displacement(const Parameters& p, const TightnessQuery& q) {
  TightnessResult r;
  r.dL = q.dL;
  r.dtheta = q.dtheta;
  r.proof = leg_bound(p, Variant::proof, q.dL, q.dtheta);
  r.printed = leg_bound(p, Variant::printed, q.dL, q.dtheta);
  const DisplacementSampler sampler(p);
  std::vector<Candidate> candidates(q.random_samples);
  support::parallel_for(q.random_samples, q.jobs, [&](std::size_t i) {
    support::Rng rng(support::derive_seed(q.seed, i));
    candidates[i] = evaluate(sampler, sample_perturbation(p, rng, PerturbationSize{q.dL, q.dtheta, true}));
  });
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.displacement > b.displacement; });
  if (candidates.empty()) return r;
  r.best_sampled = candidates.front().displacement;
  r.worst_found = r.best_sampled;
  r.sphere = candidates.front().sphere;
  r.at = candidates.front().perturbation;

  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetNumericValue("tol", 1e-10);
  app->Options()->SetIntegerValue("max_iter", 300);
  app->Options()->SetNumericValue("bound_relax_factor", 0);
  if (app->Initialize() != Ipopt::Solve_Succeeded) return r;
  const int starts = std::min<int>(q.starts, static_cast<int>(candidates.size()));
  for (int k = 0; k < starts; ++k) {
    Ipopt::SmartPtr<DisplacementProblem> problem = new DisplacementProblem(p, q, candidates[static_cast<size_t>(k)]);
    app->OptimizeTNLP(problem);
    ++r.ipopt_runs;
    if (problem->converged()) ++r.ipopt_converged;
    // The optimiser's answer counts only if both configurations are within the restrictions;
    // it is re-evaluated over every point of the leg.
    const Perturbation s = problem->perturbation(problem->solution().data());
    if (!within_restrictions(p, s.from) || !within_restrictions(p, s.to)) {
      ++r.ipopt_rejected;
      continue;
    }
    const Candidate c = evaluate(sampler, s);
    if (c.displacement > r.worst_found) {
      r.worst_found = c.displacement;
      r.sphere = c.sphere;
      r.at = s;
    }
  }
  return r;
}

}  // namespace footlab::bounds
