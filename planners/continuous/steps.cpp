#include "planners/continuous/steps.hpp"

#include <algorithm>
#include <cmath>

#include "planners/continuous/box_sizing.hpp"
#include "planners/continuous/long_steps.hpp"

namespace footlab::planners::continuous {

using robot::Side;

namespace {
Part part_of(Side s) { return s == Side::left ? Part::left : Part::right; }
}  // namespace

const char* to_string(StepSource s) {
  switch (s) {
    case StepSource::start: return "start";
    case StepSource::phi: return "phi";
    case StepSource::beyond_phi: return "beyond_phi";
  }
  return "?";
}

std::size_t StepsResult::count(StepSource source) const {
  std::size_t n = 0;
  for (const Footprint& f : footprints) n += f.source == source;
  return n;
}

PathFunction::PathFunction(const ContinuousModel& m, std::vector<PhiConfig> states) : states_(std::move(states)) {
  cumulative_.push_back(0);
  for (std::size_t i = 1; i < states_.size(); ++i) {
    const PhiConfig &a = states_[i - 1], &b = states_[i];
    total_ += geometry::distance(a.c, b.c) + (1 + m.phi.delta_max) * m.phi.r / 2 * std::abs(b.theta - a.theta) +
              m.phi.r / 2 * std::abs(b.delta - a.delta);
    cumulative_.push_back(total_);
  }
}

PhiConfig PathFunction::at(double t) const {
  if (states_.size() == 1 || total_ == 0) return states_.front();
  const double s = std::clamp(t, 0.0, 1.0) * total_;
  std::size_t k = std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin();
  k = std::clamp<std::size_t>(k, 1, states_.size() - 1);
  const double span = cumulative_[k] - cumulative_[k - 1];
  const double u = span > 0 ? (s - cumulative_[k - 1]) / span : 1;
  const PhiConfig &a = states_[k - 1], &b = states_[k];
  return {a.c + u * (b.c - a.c), a.theta + u * (b.theta - a.theta), a.delta + u * (b.delta - a.delta)};
}

StepSetter::StepSetter(const Validity& v, const PathFunction& path, const GoalDisk& goal, Footprint start,
                       const StepsOptions& options)
    : v_(v), path_(path), goal_(goal), options_(options), support_(start.foot) {
  (start.foot == Side::left ? left_ : right_) = start;
}

std::optional<FootPose> StepSetter::try_step(double t_new, Side moving, bool toward_goal, int* executable_budget) const {
  const PhiConfig c = path_.at(t_new);
  const std::optional<Footprint>& support = moving == Side::left ? right_ : left_;
  if (!v_.pose_in_part(c, part_of(robot::other(moving)), support->pose)) return std::nullopt;
  const Part part = part_of(moving);
  std::vector<FootPose> candidates;
  if (toward_goal) {
    for (std::size_t i = 0; i < 32; ++i) {
      const double rho = i == 0 ? 0 : goal_.radius * std::sqrt(halton(i, 2)), phi = 2 * M_PI * halton(i, 3);
      candidates.push_back({goal_.centre + Vec2{rho * std::cos(phi), rho * std::sin(phi)}, c.theta});
    }
  } else {
    candidates = v_.candidates(c, part);
    if (const Verdict w = v_.check(c); w.valid) candidates.push_back(*(part == Part::left ? w.left : w.right));
  }
  // Each position with Φ's orientation first (then the stance is in E_L, E_R seen from the new
  // foot, Fig. 6.9), then with the support's, then with the candidate's own yaw.
  std::vector<FootPose> poses;
  for (const FootPose& f : candidates)
    for (double yaw : {c.theta, support->pose.theta, f.theta}) {
      const FootPose g{f.p, yaw};
      if (v_.pose_in_part(c, part, g)) poses.push_back(g);
    }
  candidates.swap(poses);
  // Among the admissible poses, the one that stays longest in its part along the path (it is the
  // next step's support: the longer it stays, the longer that step can be); with a budget, the
  // first in that order whose raw transition is executable.
  std::vector<std::pair<double, FootPose>> admissible;  // (stay, pose)
  for (const FootPose& f : candidates) {
    const geometry::Stance stance = moving == Side::left ? geometry::Stance{f, support->pose} : geometry::Stance{support->pose, f};
    if (!v_.lower_box_free(f) || !stance_admitted(v_.model(), stance)) continue;
    double stay = 0;
    const double dt = options_.delta_max / 64;
    if (!toward_goal)
      while (stay < options_.delta_max && t_new + stay + dt <= 1 && v_.pose_in_part(path_.at(t_new + stay + dt), part, f)) stay += dt;
    admissible.push_back({stay, f});
    if (toward_goal && !executable_budget) break;
  }
  std::stable_sort(admissible.begin(), admissible.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  if (!executable_budget || admissible.empty()) return admissible.empty() ? std::nullopt : std::optional<FootPose>(admissible.front().second);
  // Two evaluations at this parameter: the longest stay, and the pose nearest the part's deepest
  // point (furthest from the corners of the admitted set, where the infeasible pairs lie).
  const Vec2 deepest = v_.candidates(c, part).front().p;
  std::size_t central = 0;
  for (std::size_t i = 1; i < admissible.size(); ++i)
    if (distance(admissible[i].second.p, deepest) < distance(admissible[central].second.p, deepest)) central = i;
  std::vector<std::size_t> order{0};
  if (central != 0) order.push_back(central);
  for (const std::size_t i : order) {
    if (*executable_budget <= 0) break;
    --*executable_budget;
    if (options_.beyond_phi->executable(*support, admissible[i].second)) return admissible[i].second;
  }
  return std::nullopt;
}

std::optional<std::pair<double, FootPose>> StepSetter::step_beyond_phi(double t_found, Side moving) const {
  const StepFeasibility* feasibility = options_.beyond_phi;
  const double t_hi = std::min(1.0, t_ + options_.delta_max);
  if (!feasibility || !(t_hi > t_found)) return std::nullopt;
  const Footprint& support = *(moving == Side::left ? right_ : left_);
  const Part part = part_of(moving);
  int evaluations = 0;
  for (int k = 0; k < options_.beyond_times; ++k) {
    const double t_new = t_hi - (t_hi - t_found) * k / options_.beyond_times;  // > t_found, furthest first
    const PhiConfig c = path_.at(t_new);
    std::vector<FootPose> positions = v_.candidates(c, part);
    if (const Verdict w = v_.check(c); w.valid) positions.insert(positions.begin(), *(part == Part::left ? w.left : w.right));
    // The first pose of the part that passes the cheap tests is evaluated (one per parameter).
    for (const FootPose& p : positions) {
      std::optional<FootPose> pose;
      for (double yaw : {p.theta, c.theta, support.pose.theta}) {
        const FootPose g{p.p, yaw};
        if (v_.pose_in_part(c, part, g) && feasibility->within_reach(support, g) && v_.lower_box_free(g)) {
          pose = g;
          break;
        }
      }
      if (!pose) continue;
      if (++evaluations > options_.beyond_evaluations) return std::nullopt;
      if (feasibility->executable(support, *pose)) return std::make_pair(t_new, *pose);
      break;
    }
  }
  return std::nullopt;
}

std::optional<Footprint> StepSetter::next() {
  if (done_ || !failure_.empty()) return std::nullopt;
  const Side moving = robot::other(support_);
  std::optional<Footprint>& moving_foot = moving == Side::left ? left_ : right_;
  const std::optional<Footprint>& support_foot = moving == Side::left ? right_ : left_;
  if (t_ >= 1) {
    // At the goal's configuration: done when the support foot is in the goal disk; otherwise the
    // moving foot lands in it (or, if it cannot, steps once more to let the other foot do it).
    if (distance(support_foot->pose.p, goal_.centre) <= goal_.radius) {
      done_ = true;
      return std::nullopt;
    }
    std::optional<FootPose> f = try_step(1, moving, true);
    if (!f) f = try_step(1, moving, false);
    if (f && options_.beyond_phi && !options_.beyond_phi->executable(*support_foot, *f)) {
      int budget = options_.fallback_evaluations;
      f = try_step(1, moving, true, &budget);
      if (!f) f = try_step(1, moving, false, &budget);
    }
    if (!f || ++count_ > options_.max_steps) {
      failure_ = "no step into the goal disk from the path's last configuration";
      return std::nullopt;
    }
    moving_foot = Footprint{moving, *f, 1, StepSource::phi};
    support_ = moving;
    return moving_foot;
  }
  // Algorithm 4 (SETNEXTLEFTSTEP for moving = left; its twin for the right foot).
  double t_min = t_, t_max = std::min(1.0, t_ + options_.delta_max);
  std::optional<std::pair<double, FootPose>> best;
  for (;;) {
    const double t_new = 0.5 * (t_min + t_max);
    ++iterations_;
    const std::optional<FootPose> f = try_step(t_new, moving, false);
    if (f) {
      best = {t_new, *f};
      if (t_max - t_new < options_.epsilon) break;
      t_min = t_new;
    } else {
      // Nothing at t_new: halve toward t. Below ε, keep halving (to a floor) while nothing was
      // found at all, since a step just after t exists whenever the path is valid there.
      t_max = t_new;
      if (t_max - t_min < (best ? options_.epsilon : options_.epsilon * 1e-4)) break;
    }
  }
  // At the path's end the dichotomy cannot reach t = 1 exactly: try it.
  if (best && t_ + options_.delta_max >= 1 && best->first < 1) {
    if (const auto f = try_step(1, moving, false)) best = {1.0, *f};
  }
  // Steps beyond Φ, further along the path than the dichotomy's: the furthest wins.
  StepSource source = StepSource::phi;
  if (const auto beyond = step_beyond_phi(best ? best->first : t_, moving)) best = *beyond, source = StepSource::beyond_phi;
  // Φ's stepping capability was verified on sampled pairs, which miss corners of the admitted set
  // (docs/continuous.md): with the feasibility test, a step of Φ whose raw transition is not
  // executable is replaced by the next candidate that is, back toward t.
  if (best && source == StepSource::phi && options_.beyond_phi &&
      !options_.beyond_phi->executable(*support_foot, best->second)) {
    ++replaced_;
    int budget = options_.fallback_evaluations;
    const double t_found = best->first;
    best.reset();
    for (int k = 0; k < 32 && budget > 0 && !best; ++k) {
      const double t_new = t_found - (t_found - t_) * k / 32;
      if (const auto f = try_step(t_new, moving, false, &budget)) best = {t_new, *f};
    }
  }
  if (!best || ++count_ > options_.max_steps) {
    failure_ = best ? "too many steps" : "Algorithm 4 found no next step at t = " + std::to_string(t_);
    return std::nullopt;
  }
  t_ = best->first;
  moving_foot = Footprint{moving, best->second, t_, source};
  support_ = moving;
  return moving_foot;
}

StepsResult set_all_steps(const Validity& v, const PathFunction& path, const GoalDisk& goal, const Footprint& start,
                          const StepsOptions& options) {
  StepsResult r;
  r.footprints.push_back(start);
  StepSetter setter(v, path, goal, start, options);
  while (const auto f = setter.next()) r.footprints.push_back(*f);
  r.complete = setter.done();
  r.failure = setter.failure();
  r.dichotomy_iterations = setter.iterations();
  r.replaced_phi_steps = setter.replaced();
  return r;
}

std::vector<wpg::Placement> relative_steps(const std::vector<Footprint>& f) {
  std::vector<wpg::Placement> out;
  for (std::size_t k = 1; k < f.size(); ++k) out.push_back(relative_placement(f[k - 1].pose, f[k].pose));
  return out;
}

std::string check_footprints(const Validity& v, const std::vector<Footprint>& f, const GoalDisk& goal,
                             const StepFeasibility* beyond) {
  if (f.empty()) return "no footprint";
  geometry::SteppingModel sm;
  sm.params = v.model().phi.params();
  sm.interior = true;
  auto stance = [](const Footprint& a, const Footprint& b) {
    return a.foot == Side::left ? geometry::Stance{a.pose, b.pose} : geometry::Stance{b.pose, a.pose};
  };
  for (std::size_t k = 0; k < f.size(); ++k) {
    const std::string at = "footprint " + std::to_string(k);
    if (!v.lower_box_free(f[k].pose)) return at + ": its lower box is not free";
    if (k > 0 && f[k].foot == f[k - 1].foot) return at + ": the feet do not alternate";
    if (k == 0) continue;
    if (f[k].source == StepSource::beyond_phi) {
      if (!beyond) return at + ": a step beyond Φ, and no feasibility test to check it";
      if (!beyond->executable(f[k - 1], f[k].pose)) return at + ": the step beyond Φ is not executable";
      continue;
    }
    if (!geometry::stance_acceptable(sm, stance(f[k - 1], f[k]))) return at + ": the stance is not acceptable";
    if (beyond && !beyond->executable(f[k - 1], f[k].pose)) return at + ": the step of Φ is not executable";
    if (k >= 2 && f[k - 1].source != StepSource::beyond_phi) {
      // The step from (f[k-2], f[k-1]) to (f[k-1], f[k]): support f[k-1], the other foot moves.
      const std::string why = geometry::why_step_infeasible(sm, stance(f[k - 2], f[k - 1]), stance(f[k - 1], f[k]), std::nullopt);
      if (!why.empty()) return at + ": " + why;
    }
  }
  if (distance(f.back().pose.p, goal.centre) > goal.radius) return "the last footprint is outside the goal disk";
  return "";
}

}  // namespace footlab::planners::continuous
