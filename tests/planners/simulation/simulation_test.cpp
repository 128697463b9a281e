// The multibody model and the verdicts of planners/simulation: each test is a case that the
// simulation or its judge can get wrong (docs/simulation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planners/simulation/simulator.hpp"
#include "planners/simulation/verdict.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::simulation {
namespace {

const robot::Robot& hrp2() { return robot::default_robot(); }
const SimulationModel& model() {
  static const SimulationModel m = load_simulation_model(robot::default_robot_path());
  return m;
}

// A forward walk of `steps` transitions from a left support, 0.2 m each.
PlannedMotion forward_walk(int steps, double length = 0.2) {
  std::vector<wpg::Placement> placements;
  for (int i = 0; i < steps; ++i) placements.push_back({length, (i % 2 == 0 ? -1.0 : 1.0) * hrp2().gait.via_y, 0});
  const wpg::Sequence seq = wpg::make_walk(hrp2(), robot::Side::left, placements);
  return planned_motion(hrp2(), wpg::sample(hrp2(), seq, hrp2().gait.sample_dt));
}

TEST(SimulationModel, LinkFramesAreThoseOfTheRobotsKinematics) {
  const PlannedMotion walk = forward_walk(2);
  for (std::size_t i : {std::size_t{0}, walk.samples.size() / 3, walk.samples.size() / 2}) {
    const PlannedSample& s = walk.samples[i];
    const robot::BodyFrames expected = robot::body_frames(hrp2(), s.waist, s.q);
    const auto frames = model_link_frames(hrp2(), model(), s.waist, s.q);
    for (int link = 0; link < robot::kLinks; ++link) {
      EXPECT_LT(robot::pose_distance(frames[link], expected.link[link]), 1e-12) << robot::link_name(link) << " at sample " << i;
    }
  }
}

TEST(Simulation, StandingStillTenSecondsStaysUp) {
  const PlannedMotion stand = standing_motion(forward_walk(1).samples.front(), 10.0, hrp2().gait.sample_dt);
  const SimulationTrace trace = simulate(hrp2(), model(), stand, {});
  const SimulationVerdict v = judge(hrp2(), trace);
  EXPECT_FALSE(v.fell);
  EXPECT_FALSE(v.slipped);
  EXPECT_EQ(v.obstacle_contacts, 0);
  EXPECT_TRUE(v.passed()) << (v.reasons.empty() ? "" : v.reasons.front());
  EXPECT_NEAR(trace.total_mass, hrp2().total_mass() + 2 * model().hip_link_mass, 1e-9);
  // Standing still, the floor carries the robot's weight: on average over the last second (the
  // contact forces of single steps jitter with the sway of the stance).
  double sum = 0;
  int n = 0;
  for (const SimulatedSample& s : trace.samples)
    if (s.t > trace.samples.back().t - 1) sum += s.foot[0].force.z() + s.foot[1].force.z(), ++n;
  const double weight = trace.total_mass * hrp2().gait.g;
  EXPECT_NEAR(sum / n, weight, 0.02 * weight);
  EXPECT_LT(v.max_tracking_error, 0.1);
}

}  // namespace
}  // namespace footlab::planners::simulation

namespace footlab::planners::simulation {
namespace {

TEST(Simulation, AnklePitchOffsetByHalfARadianFalls) {
  PlannedMotion walk = forward_walk(2);
  for (PlannedSample& s : walk.samples) {
    s.q[robot::joint_index(robot::Side::right, 4)] += 0.5;
    s.q[robot::joint_index(robot::Side::left, 4)] += 0.5;
  }
  const SimulationVerdict v = judge(hrp2(), simulate(hrp2(), model(), walk, {}));
  EXPECT_TRUE(v.fell);
  EXPECT_FALSE(v.passed());
}

// Standing on both feet (the end of a walk's first half-step: the swing foot has landed, the CoM
// between the feet), the right foot is commanded 8 cm forward in 0.4 s, the waist held: the closed
// chain can only follow by sliding a sole. (Slower, the stiff servos rock the robot from foot to
// foot and each sole slides while the other one carries the weight: docs/simulation.md.)
TEST(Simulation, ACommandedSlideOfAStanceFootIsReportedAsSlipping) {
  const PlannedMotion walk = forward_walk(1);
  const auto at_T = std::find_if(walk.samples.begin(), walk.samples.end(),
                                 [](const PlannedSample& s) { return s.t >= hrp2().gait.T - 1e-9; });
  ASSERT_NE(at_T, walk.samples.end());
  const PlannedSample start = *at_T;
  PlannedMotion slide = standing_motion(start, 1.5, hrp2().gait.sample_dt);
  const robot::Side side = robot::Side::right;
  const robot::Pose foot = robot::foot_pose(hrp2(), side, start.waist, robot::leg_angles(start.q, side));
  for (PlannedSample& s : slide.samples) {
    const double a = std::min(1.0, (s.t - start.t) / 0.4);
    robot::Pose moved = foot;
    moved.p.x() += 0.08 * a;
    const auto leg = robot::leg_ik(hrp2(), side, s.waist, moved);
    ASSERT_TRUE(leg.has_value());
    robot::set_leg_angles(s.q, side, *leg);
  }
  const SimulationVerdict v = judge(hrp2(), simulate(hrp2(), model(), slide, {}));
  EXPECT_TRUE(v.slipped) << "largest slide " << v.max_slip << " m";
  EXPECT_FALSE(v.passed());
}

TEST(Simulation, AWalkThroughABoxReportsTheContact) {
  const PlannedMotion walk = forward_walk(4);
  scene::Box box;
  box.centre = {0.5, 0, 0.15};
  box.size = {0.1, 1.0, 0.3};
  const SimulationTrace trace = simulate(hrp2(), model(), walk, {box});
  const SimulationVerdict v = judge(hrp2(), trace);
  ASSERT_GT(v.obstacle_contacts, 0);
  EXPECT_EQ(trace.obstacle_contacts.front().other, box_body(0));
  EXPECT_FALSE(v.passed());
}

// The judge alone, on a made-up trace: a loaded foot that moves 6 mm has slipped, 4 mm has not;
// an unloaded one may move freely.
SimulationTrace sliding_trace(double slide, double force) {
  SimulationTrace trace;
  for (int i = 0; i <= 10; ++i) {
    SimulatedSample s;
    s.t = 0.005 * i;
    s.waist = robot::yaw_pose(0, 0, 0.62, 0);
    for (auto& f : s.foot) {
      f.sole = robot::yaw_pose(slide * i / 10, 0, 0, 0);
      f.force = {0, 0, force};
      f.cop = f.sole.p.head<2>();
    }
    trace.samples.push_back(s);
  }
  return trace;
}

TEST(SimulationVerdict, SlipIsAMotionOfALoadedSoleBeyondFiveMillimetres) {
  EXPECT_TRUE(judge(hrp2(), sliding_trace(0.006, 200)).slipped);
  EXPECT_FALSE(judge(hrp2(), sliding_trace(0.004, 200)).slipped);
  EXPECT_FALSE(judge(hrp2(), sliding_trace(0.05, 10)).slipped);
}

TEST(SimulationVerdict, FallIsATiltBeyondTwentyDegreesOrALowWaist) {
  robot::Pose waist = robot::yaw_pose(0, 0, 0.62, 0.3);
  EXPECT_FALSE(has_fallen(waist));
  waist.R = waist.R * robot::rot_y(21 * M_PI / 180);
  EXPECT_TRUE(has_fallen(waist));
  EXPECT_TRUE(has_fallen(robot::yaw_pose(0, 0, 0.39, 0)));
}

TEST(SimulationVerdict, ACentreOfPressureAtTheEdgeForLongerThanFiftyMillisecondsFails) {
  SimulationTrace trace = sliding_trace(0, 200);  // 11 samples 5 ms apart
  const robot::Box& b = hrp2().foot_box;
  const Eigen::Vector2d toe(b.centre.x() + b.size.x() / 2 - 0.001, 0);
  for (std::size_t i = 0; i < 10; ++i) trace.samples[i].foot[0].cop = toe;  // 45 ms at the toe
  EXPECT_NEAR(judge(hrp2(), trace).max_edge_time, 0.045, 1e-12);
  EXPECT_TRUE(judge(hrp2(), trace).passed());
  trace.samples[10].foot[0].cop = toe;
  SimulatedSample extra = trace.samples.back();
  extra.t += 0.005;
  trace.samples.push_back(extra);  // 55 ms
  EXPECT_FALSE(judge(hrp2(), trace).passed());
}

}  // namespace
}  // namespace footlab::planners::simulation
