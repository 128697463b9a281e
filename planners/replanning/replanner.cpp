#include "planners/replanning/replanner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/discrete/plan_motion.hpp"
#include "planners/robot/body.hpp"
#include "support/rng.hpp"

namespace footlab::planners::replanning {

Work& Work::operator+=(const Work& o) {
  transition_checks += o.transition_checks, motion_samples += o.motion_samples, setups += o.setups;
  wall_s += o.wall_s;
  return *this;
}

std::optional<std::size_t> transition_index(const discrete::TransitionModel& model, Side support,
                                            const scene::Step& step) {
  for (std::size_t i = 0; i < model.size(); ++i) {
    const scene::Step m = model.step(i, support);
    if (m.x == step.x && m.y == step.y && m.theta_deg == step.theta_deg) return i;
  }
  return std::nullopt;
}

namespace {

// Measures a job's wall-clock time into work.wall_s.
struct WallTimer {
  Work& work;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~WallTimer() { work.wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
};

double wrap_degrees(double a) {
  a = std::fmod(a, 360.0);
  if (a > 180) a -= 360;
  if (a <= -180) a += 360;
  return a;
}

// The first half-step where `next` differs from `old` (their overlaps and steps compared).
std::optional<std::size_t> first_changed_half_step(const Motion& old, const Motion& next) {
  std::optional<std::size_t> d;
  const std::size_t n = std::min(old.steps.size(), next.steps.size());
  for (std::size_t k = 0; k < n && !d; ++k) {
    const scene::Step &a = old.steps[k], &b = next.steps[k];
    if (a.x != b.x || a.y != b.y || a.theta_deg != b.theta_deg) d = 2 * k;
  }
  if (!d && old.steps.size() != next.steps.size()) d = 2 * n;
  const auto &oa = old.seq.overlaps(), &ob = next.seq.overlaps();
  for (std::size_t j = 0; j < std::min(oa.size(), ob.size()); ++j)
    if (oa[j] != ob[j]) {
      if (!d || j + 1 < *d) d = j + 1;
      break;
    }
  return d;
}

}  // namespace

Replanner::Replanner(const discrete::SimpleSetup& base, RepairSettings settings, std::uint64_t seed)
    : base_(base), settings_(std::move(settings)), seed_(seed) {}

std::optional<scene::Plan> Replanner::plan_from(const discrete::SimpleSetup& setup, const scene::Scene& world,
                                                const scene::Footprint& from, const scene::Goal& goal, Work& work) {
  scene::Scene s = world;
  s.start = from;
  s.goal = goal;
  const discrete::SimpleSetup query(setup, s);
  ++work.setups;
  discrete::Termination termination;
  termination.max_iterations = settings_.iterations;
  const discrete::SolveResult r =
      query.solve(settings_.planner, support::derive_seed(seed_, queries_++), termination);
  work.transition_checks += r.counts.checks;
  if (!r.plan.found) return std::nullopt;
  return r.plan;
}

bool Replanner::transitions_free(const discrete::SimpleSetup& setup, const std::vector<scene::Footprint>& footprints,
                                 const std::vector<scene::Step>& steps, std::size_t from, Work& work) {
  const auto checker = setup.make_checker();
  bool free = true;
  for (std::size_t k = from; k < steps.size() && free; ++k) {
    const auto i = transition_index(setup.model(), footprints[k].foot, steps[k]);
    free = i && checker->free(footprints[k], *i);
  }
  work.transition_checks += checker->counts().checks;
  return free;
}

void Replanner::resmooth(Motion& m, const scene::Scene& world, std::size_t first, std::size_t last, double commit,
                         Work& work) {
  const robot::Robot& robot = base_.robot();
  const robot::SelfCollision self(robot);
  const scene::RobotBoxCollision boxes(robot, world);
  ++work.setups;
  const wpg::TrajectoryCheck kinematic = wpg::kinematic_check(robot, self);
  const double dt = robot.gait.sample_dt;
  const wpg::TrajectoryCheck check = [&](const wpg::Sequence& s, double a, double b) {
    work.motion_samples += static_cast<std::uint64_t>(std::max(0.0, (b - a) / dt)) + 1;
    return discrete::motion_free(robot, world, boxes, s, a, b) && kinematic(s, a, b);
  };
  last = std::min(last, m.seq.overlaps().size());
  for (std::size_t j = first; j < last; ++j) {
    // Delta_j moves half-step j + 1 to s_j + T - Delta_j, which must stay after `commit`.
    const double max_delta = m.seq.start(j) + m.seq.half_step(j).duration() - commit;
    wpg::smooth_overlap(robot, m.seq, j, check, {}, max_delta);
    m.searched_overlaps = std::max(m.searched_overlaps, j + 1);
  }
}

std::optional<Motion> Replanner::initial(const scene::Scene& world, Work& work) {
  const WallTimer timer{work};
  const auto plan = plan_from(base_, world, world.start, world.goal, work);
  if (!plan) return std::nullopt;
  Motion m = raw_motion(base_.robot(), world.start, plan->steps);
  resmooth(m, world, 0, m.seq.overlaps().size(), -std::numeric_limits<double>::infinity(), work);
  return m;
}

bool Replanner::still_valid(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  const WallTimer timer{work};
  const scene::Footprint& last = motion.footprints.back();
  if (!world.reaches_goal(last.x, last.y)) return false;
  scene::Scene ws = world;
  ws.start = motion.start;
  const discrete::SimpleSetup setup(base_, ws);
  ++work.setups;
  // Raw steps not started: the planner's own transition check (the raw motion of a step is
  // the model's transition). Steps under way are what they are.
  const std::size_t current = motion.step_at(t);
  if (!transitions_free(setup, motion.footprints, motion.steps, current + 1, work)) return false;
  // The bodies on what smoothing changed (the windows of the overlaps set) and the closing
  // half-step, from t on.
  const robot::Robot& robot = base_.robot();
  const scene::RobotBoxCollision boxes(robot, ws);
  const double dt = robot.gait.sample_dt;
  auto free_on = [&](double a, double b) {
    a = std::max(a, t);
    if (b < a) return true;
    work.motion_samples += static_cast<std::uint64_t>((b - a) / dt) + 1;
    return discrete::motion_free(robot, ws, boxes, motion.seq, a, b);
  };
  const auto& overlaps = motion.seq.overlaps();
  for (std::size_t j = 0; j < overlaps.size(); ++j)
    if (overlaps[j] > 0 && !free_on(motion.seq.start(j), motion.seq.start(j + 1) + motion.seq.half_step(j + 1).duration()))
      return false;
  // The step under way (its raw transition was checked against other boxes) and the closing
  // half-step (no transition of the model).
  const std::size_t h = motion.landing(current), c = motion.seq.size() - 1;
  const double end = h + 1 < c ? motion.seq.start(h + 1) + motion.seq.half_step(h + 1).duration() : motion.duration();
  return free_on(motion.seq.start(h), end) && free_on(motion.seq.start(c), motion.duration());
}

std::optional<Handover> Replanner::repair(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  const WallTimer timer{work};
  const robot::Robot& robot = base_.robot();
  const double commit = t + settings_.commit_s;
  const std::size_t n = motion.steps.size();
  std::size_t keep = 0;
  while (keep <= n && motion.seq.start(motion.landing(keep)) < commit) ++keep;
  if (keep > n) return std::nullopt;  // even the closing half-step has started
  scene::Scene ws = world;
  ws.start = motion.start;
  const discrete::SimpleSetup setup(base_, ws);
  ++work.setups;
  const scene::Footprint& from = motion.footprints[keep];
  const scene::Footprint& last = motion.footprints.back();
  const bool reaches = world.reaches_goal(last.x, last.y);

  // The old steps from `keep` that collide in the new scene.
  std::optional<std::size_t> last_bad;
  {
    const auto checker = setup.make_checker();
    for (std::size_t k = keep; k < n; ++k) {
      const auto i = transition_index(setup.model(), motion.footprints[k].foot, motion.steps[k]);
      if (!i || !checker->free(motion.footprints[k], *i)) last_bad = k;
    }
    work.transition_checks += checker->counts().checks;
  }
  struct Option {
    std::string kind;
    std::vector<scene::Step> tail;
  };
  std::vector<Option> options;
  const std::vector<scene::Step> old_tail(motion.steps.begin() + static_cast<std::ptrdiff_t>(keep), motion.steps.end());
  if (reaches && !last_bad) options.push_back({"resmooth", old_tail});
  if (reaches && last_bad && *last_bad + 2 <= n) {
    // Back onto the old plan after the collision: one footprint past the last colliding step.
    const std::size_t m = *last_bad + 2;
    const scene::Footprint& target = motion.footprints[m];
    if (const auto p = plan_from(setup, ws, from, {target.x, target.y, settings_.rejoin_radius}, work)) {
      const scene::Footprint& g = p->footprints.back();
      if (g.foot == target.foot && std::abs(wrap_degrees(g.theta_deg - target.theta_deg)) <= settings_.rejoin_yaw_deg) {
        std::vector<scene::Step> tail = p->steps;
        tail.insert(tail.end(), motion.steps.begin() + static_cast<std::ptrdiff_t>(m), motion.steps.end());
        const std::vector<scene::Footprint> fps = scene::footprints_of(g, {tail.begin() + static_cast<std::ptrdiff_t>(p->steps.size()), tail.end()});
        // The old steps from the rejoining footprint, checked again where they now land.
        std::vector<scene::Step> rest(tail.begin() + static_cast<std::ptrdiff_t>(p->steps.size()), tail.end());
        if (world.reaches_goal(fps.back().x, fps.back().y) && transitions_free(setup, fps, rest, 0, work))
          options.push_back({"rejoin", std::move(tail)});
      }
    }
  }
  if (const auto p = plan_from(setup, ws, from, world.goal, work)) options.push_back({"goal", p->steps});
  std::stable_sort(options.begin(), options.end(),
                   [](const Option& a, const Option& b) { return a.tail.size() < b.tail.size(); });
  options.push_back({"stop", {}});

  const double dt = robot.gait.sample_dt;
  const scene::RobotBoxCollision boxes(robot, ws);
  for (const Option& option : options) {
    Motion next = replace_steps(robot, motion, keep, option.tail);
    const std::size_t horizon = keep == 0 ? 0 : 2 * keep - 1;
    resmooth(next, ws, next.searched_overlaps, horizon + 2 * settings_.smooth_steps, commit, work);
    // The closing half-step is no transition of the model: its bodies are checked here.
    const std::size_t c = next.seq.size() - 1;
    const double a = std::max(next.seq.start(c), commit);
    work.motion_samples += static_cast<std::uint64_t>((next.duration() - a) / dt) + 1;
    if (option.kind != "stop" && !discrete::motion_free(robot, ws, boxes, next.seq, a, next.duration())) continue;
    const auto d = first_changed_half_step(motion, next);
    Handover h;
    h.splice_t = d ? splice_time(motion, next, *d) : std::numeric_limits<double>::infinity();
    h.kind = option.kind;
    h.first_step = keep;
    h.replaced_steps = n - keep;
    h.new_steps = option.tail.size();
    h.motion = std::move(next);
    return h;
  }
  return std::nullopt;  // unreachable: "stop" is always accepted
}

std::optional<Handover> Replanner::smooth_next(const Motion& motion, const scene::Scene& world, double t, Work& work) {
  if (motion.searched_overlaps >= motion.seq.overlaps().size()) return std::nullopt;
  const WallTimer timer{work};
  scene::Scene ws = world;
  ws.start = motion.start;
  Handover h;
  h.kind = "smooth";
  h.motion = motion;
  const std::size_t j = motion.searched_overlaps;
  resmooth(h.motion, ws, j, j + 1, t + settings_.commit_s, work);
  const auto d = first_changed_half_step(motion, h.motion);
  h.splice_t = d ? splice_time(motion, h.motion, *d) : std::numeric_limits<double>::infinity();
  h.first_step = j / 2;
  return h;
}

}  // namespace footlab::planners::replanning
