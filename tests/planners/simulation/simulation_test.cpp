// The multibody model and the verdicts of planners/simulation: each test is a case that the
// simulation or its judge can get wrong (docs/simulation.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planners/simulation/compliant_sole.hpp"
#include "planners/simulation/simulator.hpp"
#include "tests/planners/simulation/model_fixture.hpp"
#include "planners/simulation/verdict.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::simulation {
namespace {

using fixture::hrp2;
using fixture::model;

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

// A walk on a slippery floor (mu = 0.03, wet ice): the stance foot's friction cannot carry the
// horizontal force of the CoM's motion (m ddc, up to 0.1 of the weight in a ZMP shift), the sole
// slides while loaded. The same walk at mu = 0.7 does not slip. (A slide commanded to a stance
// foot in double support does not do: the robot rocks onto the other foot and moves the unloaded
// one, with compliant soles as with rigid ones: docs/simulation.md.)
TEST(Simulation, AWalkOnASlipperyFloorIsReportedAsSlipping) {
  const PlannedMotion walk = forward_walk(2);
  SimulationOptions ice;
  ice.friction = 0.03;
  const SimulationVerdict on_ice = judge(hrp2(), simulate(hrp2(), model(), walk, {}, ice));
  EXPECT_TRUE(on_ice.slipped) << "largest slide " << on_ice.max_slip << " m";
  EXPECT_FALSE(on_ice.passed());
  const SimulationVerdict dry = judge(hrp2(), simulate(hrp2(), model(), walk, {}));
  EXPECT_FALSE(dry.slipped) << "largest slide " << dry.max_slip << " m";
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

// The compliant sole, standing on one foot (the first posture of a walk: the swing foot up):
// statically the layer's springs carry the weight, so their weighted mean compression is the
// weight over the stiffness (19 um). The tolerance: the 2 % to which the floor carries the weight
// when standing (the sway of the stance), and 1 % for the layer's damping and the time average.
TEST(SimulationCompliantSole, CompressesUnderTheStandingRobotByTheWeightOverItsStiffness) {
  const PlannedMotion stand = standing_motion(forward_walk(1).samples.front(), 2.0, hrp2().gait.sample_dt);
  const SimulationTrace trace = simulate(hrp2(), model(), stand, {});
  const SoleGrid grid = sole_grid(hrp2().foot_box, model().sole);
  double compression = 0, force = 0;
  int n = 0;
  for (const SimulatedSample& s : trace.samples) {
    if (s.t < trace.samples.back().t - 1) continue;
    for (const FootRecord& f : s.foot)
      for (std::size_t i = 0; i < grid.point.size(); ++i) compression += grid.weight[i] * std::max(0.0, -f.sole.apply(grid.point[i]).z());
    force += s.foot[0].force.z() + s.foot[1].force.z();
    ++n;
  }
  const double weight = trace.total_mass * hrp2().gait.g;
  EXPECT_NEAR(force / n, weight, 0.02 * weight);
  EXPECT_NEAR(compression / n, weight / model().sole.stiffness, 0.03 * weight / model().sole.stiffness);
}

// Standing still on both feet at postures of a ZMP shift (the CoM a quarter, half and three
// quarters of the way from the left foot to the right one): the layer's springs decide how the
// weight is shared, and the share follows the statics of the lever: the right foot carries the
// fraction of the weight that puts the robot's centre of mass (its point masses, at the simulated
// posture) where it is between the feet's centres. The soles' tilt stiffness carries moments too
// (in roll k W^2/12 against the feet's k (d/2)^2: 1 to 5), so within 0.1 of the lever's share;
// and no centre of pressure at an edge.
TEST(SimulationCompliantSole, ADoubleSupportSharesTheWeightAsTheLeverDoes) {
  const PlannedMotion walk = forward_walk(1);
  const double t1 = hrp2().gait.t1, t2 = hrp2().gait.T - hrp2().gait.t1;
  for (double a : {0.25, 0.5, 0.75}) {
    const double t = t1 + a * (t2 - t1);
    const auto at = std::find_if(walk.samples.begin(), walk.samples.end(), [&](const PlannedSample& s) { return s.t >= t - 1e-9; });
    ASSERT_NE(at, walk.samples.end());
    const PlannedMotion stand = standing_motion(*at, 1.5, hrp2().gait.sample_dt);
    const SimulationTrace trace = simulate(hrp2(), model(), stand, {});
    const SimulationVerdict v = judge(hrp2(), trace);
    EXPECT_TRUE(v.passed()) << (v.reasons.empty() ? "" : v.reasons.front());
    const SimulatedSample& s = trace.samples.back();
    const robot::MassPoints masses = robot::mass_points(hrp2(), robot::body_frames(hrp2(), s.waist, s.q));
    Eigen::Vector2d com = Eigen::Vector2d::Zero();
    for (int link = 0; link < robot::kLinks; ++link) com += masses.mass[link] * masses.position[link].head<2>();
    com /= hrp2().total_mass();
    const Eigen::Vector2d right = s.foot[0].sole.apply(hrp2().foot_box.centre).head<2>();
    const Eigen::Vector2d left = s.foot[1].sole.apply(hrp2().foot_box.centre).head<2>();
    const double lever = (com - left).dot(right - left) / (right - left).squaredNorm();
    const double share = s.foot[0].force.z() / (s.foot[0].force.z() + s.foot[1].force.z());
    EXPECT_NEAR(share, lever, 0.1) << "CoM " << a << " of the way";
  }
}

// The layer's tilt stiffness is that of a uniform layer: k W^2 / 12 in roll and k L^2 / 12 in
// pitch, plus the trapezoidal rule's error on n points, exact for y^2: h^2 / 6 on the mean with
// h = W / (n - 1), that is a factor 1 + 2 / (n - 1)^2 (5.6 % on the 7 points across, 3.1 % on
// the 9 along).
TEST(SimulationCompliantSole, TiltStiffnessIsThatOfAUniformLayer) {
  const robot::Box& b = hrp2().foot_box;
  const SoleCompliance& c = model().sole;
  const Eigen::Vector2d k = sole_tilt_stiffness(b, c);
  const double roll = c.stiffness * b.size.y() * b.size.y() / 12, pitch = c.stiffness * b.size.x() * b.size.x() / 12;
  EXPECT_NEAR(k.x(), roll * (1 + 2.0 / ((c.grid_y - 1) * (c.grid_y - 1))), 1e-9 * roll);
  EXPECT_NEAR(k.y(), pitch * (1 + 2.0 / ((c.grid_x - 1) * (c.grid_x - 1))), 1e-9 * pitch);
}

// A sole pressed flat and evenly: friction's largest moment about the vertical is mu N times the
// mean distance of a uniform pressure from the sole's centre (integrated here on a fine grid, not
// the layer's 9 x 7 points: within 3 %); a small twist is held by the layer's spring, below it, and
// a large one slides at it.
TEST(SimulationCompliantSole, FrictionsYawMomentIsMuNTimesTheMeanLever) {
  const robot::Box& b = hrp2().foot_box;
  const SoleCompliance& c = model().sole;
  const SoleGrid grid = sole_grid(b, c);
  const double depth = 1e-5, mu = 0.7;
  const double bottom = b.centre.z() - b.size.z() / 2;
  double lever = 0;
  const int n = 400;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      lever += std::hypot(b.size.x() * ((i + 0.5) / n - 0.5), b.size.y() * ((j + 0.5) / n - 0.5));
  lever /= n * n;
  auto forces = [&](double yaw, SoleContactState& state) {
    robot::Pose foot = robot::yaw_pose(0, 0, 0, yaw);
    foot.p.z() = -bottom - depth;
    return sole_forces(grid, c, mu, foot, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), state);
  };
  SoleContactState state;
  const SoleForces rest = forces(0, state);
  const double normal = c.stiffness * depth;
  ASSERT_NEAR(rest.force.z(), normal, 1e-9 * normal);
  EXPECT_NEAR(rest.yaw_limit, mu * normal * lever, 0.03 * mu * normal * lever);
  const SoleForces held = forces(0.001, state);
  EXPECT_LT(std::abs(held.torque.z()), held.yaw_limit);
  EXPECT_LT(held.torque.z(), 0);  // against the twist
  const SoleForces slid = forces(0.05, state);
  EXPECT_NEAR(slid.torque.z(), -slid.yaw_limit, 1e-12);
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
