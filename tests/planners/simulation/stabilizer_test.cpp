// The stabilizer of the simulated robot (planners/simulation/stabilizer.hpp): its desired centres
// of pressure, its law on made-up measurements, and what it buys in simulation; each a case that
// the stabilizer can get wrong (docs/simulation.md, "The stabilizer").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planners/simulation/simulator.hpp"
#include "tests/planners/simulation/model_fixture.hpp"
#include "planners/simulation/stabilizer.hpp"
#include "planners/simulation/verdict.hpp"
#include "planners/wpg/sequence.hpp"
#include "planners/wpg/smoothing.hpp"

namespace footlab::planners::simulation {
namespace {

using fixture::hrp2;
using fixture::model;
double weight() { return hrp2().total_mass() * hrp2().gait.g; }

Eigen::Vector2d centre_of(const robot::Pose& sole) {
  const Eigen::Vector3d c = hrp2().foot_box.centre;
  return sole.apply(Eigen::Vector3d(c.x(), c.y(), 0)).head<2>();
}
// A point given in the sole's frame, relative to the sole's centre, in world x, y.
Eigen::Vector2d on_sole(const robot::Pose& sole, double x, double y) {
  const Eigen::Vector3d c = hrp2().foot_box.centre;
  return sole.apply(Eigen::Vector3d(c.x() + x, c.y() + y, 0)).head<2>();
}

const robot::Pose kRight = robot::yaw_pose(0.05, -0.1, 0, 0.3), kLeft = robot::yaw_pose(0, 0.1, 0, -0.1);

TEST(StabilizerDesiredCop, OneSupportingFootTakesTheZmpClampedIntoItsSole) {
  const double margin = model().stabilizer.cop_margin;
  const Eigen::Vector2d inside = on_sole(kRight, 0.03, -0.02);
  const auto d = desired_cops(hrp2(), margin, {kRight, kLeft}, {true, false}, inside);
  EXPECT_LT((d[0] - inside).norm(), 1e-12);
  EXPECT_LT((d[1] - centre_of(kLeft)).norm(), 1e-12);  // in the air: its centre
  // A ZMP ahead of the toe: the desired CoP is on the line margin behind the toe, straight behind it.
  const double half = hrp2().foot_box.size.x() / 2;
  const auto ahead = desired_cops(hrp2(), margin, {kRight, kLeft}, {true, false}, on_sole(kRight, 0.5, 0.01));
  EXPECT_LT((ahead[0] - on_sole(kRight, half - margin, 0.01)).norm(), 1e-12);
}

// Both feet on the floor: each desired CoP is its sole's centre moved by the ZMP's offset from the
// segment between the centres, and two CoPs carrying the lever's shares of the weight have the ZMP
// as their centre of pressure (the shares statics then give).
TEST(StabilizerDesiredCop, TwoSupportingFeetShareTheZmpAsTheLever) {
  const Eigen::Vector2d cr = centre_of(kRight), cl = centre_of(kLeft), along = cl - cr;
  const Eigen::Vector2d offset = 0.01 * Eigen::Vector2d(-along.y(), along.x()).normalized();
  const Eigen::Vector2d zmp = cr + 0.25 * along + offset;
  const auto d = desired_cops(hrp2(), model().stabilizer.cop_margin, {kRight, kLeft}, {true, true}, zmp);
  EXPECT_LT((d[0] - (cr + offset)).norm(), 1e-12);
  EXPECT_LT((d[1] - (cl + offset)).norm(), 1e-12);
  EXPECT_LT((0.75 * d[0] + 0.25 * d[1] - zmp).norm(), 1e-12);
}

// Measurements whose centres of pressure are the desired ones leave the planned angles untouched.
TEST(AnkleStabilizer, NoCorrectionWhereTheCentresOfPressureAreTheDesiredOnes) {
  const Eigen::Vector2d zmp = 0.4 * centre_of(kRight) + 0.6 * centre_of(kLeft);
  const auto d = desired_cops(hrp2(), model().stabilizer.cop_margin, {kRight, kLeft}, {true, true}, zmp);
  AnkleStabilizer stabilizer(hrp2(), model().stabilizer);
  const std::array<FootMeasurement, 2> feet = {FootMeasurement{0.4 * weight(), d[0], kRight},
                                               FootMeasurement{0.6 * weight(), d[1], kLeft}};
  for (int i = 0; i < 1000; ++i) stabilizer.step(feet, zmp, {true, true}, 0.001);
  robot::JointVector q{}, dq{};
  stabilizer.correct(q, dq);
  for (int j = 0; j < robot::kJoints; ++j) {
    EXPECT_LT(std::abs(q[j]), 1e-15) << "joint " << j;
    EXPECT_LT(std::abs(dq[j]), 1e-15) << "joint " << j;
  }
}

// The whole weight on the right foot (yaw 0), its CoP 2 cm behind and 1 cm left of the desired
// one: the floor's moment on the foot is +0.02 W about y and +0.01 W about x, and the foot yields
// to it (d(dq)/dt = tau / D at the first step), the heel rising (ankle pitch up) and the left side
// rising (ankle roll up); held, the correction settles at T_relax tau / D; the CoP back at the
// desired one, it relaxes by exp(-dt / T_relax) per step.
TEST(AnkleStabilizer, TheFootYieldsToTheFloorsMomentThenRelaxes) {
  const StabilizerGains& g = model().stabilizer;
  const robot::Pose right = robot::yaw_pose(0, -0.1, 0, 0);
  const Eigen::Vector2d zmp = centre_of(right);
  const std::array<FootMeasurement, 2> off = {FootMeasurement{weight(), on_sole(right, -0.02, 0.01), right},
                                              FootMeasurement{0, Eigen::Vector2d::Zero(), kLeft}};
  AnkleStabilizer stabilizer(hrp2(), g);
  const double dt = 0.001;
  stabilizer.step(off, zmp, {true, false}, dt);
  const Eigen::Vector2d rate(0.02 * weight() / g.pitch_damping, 0.01 * weight() / g.roll_damping);
  const double first = g.relax_time * (1 - std::exp(-dt / g.relax_time)) / dt;  // the exact step's share of a dt
  EXPECT_NEAR(stabilizer.rate()[0].x(), rate.x() * first, 1e-9);
  EXPECT_NEAR(stabilizer.rate()[0].y(), rate.y() * first, 1e-9);
  EXPECT_EQ(stabilizer.correction()[1], Eigen::Vector2d::Zero());  // the foot in the air
  for (int i = 0; i < 20000; ++i) stabilizer.step(off, zmp, {true, false}, dt);
  EXPECT_NEAR(stabilizer.correction()[0].x(), rate.x() * g.relax_time, 1e-9);
  EXPECT_NEAR(stabilizer.correction()[0].y(), rate.y() * g.relax_time, 1e-9);
  robot::JointVector q{}, dq{};
  stabilizer.correct(q, dq);
  EXPECT_EQ(q[robot::joint_index(robot::Side::right, 4)], stabilizer.correction()[0].x());
  EXPECT_EQ(q[robot::joint_index(robot::Side::right, 5)], stabilizer.correction()[0].y());
  const Eigen::Vector2d held = stabilizer.correction()[0];
  std::array<FootMeasurement, 2> on = off;
  on[0].cop = zmp;
  stabilizer.step(on, zmp, {true, false}, dt);
  EXPECT_LT((stabilizer.correction()[0] - held * std::exp(-dt / g.relax_time)).norm(), 1e-15);
}

// The smoothed forward walk of examples/walk.json on a softer layer (3e6 N/m, 0.19 mm under the
// weight; the robot file's is 3e7): open loop the robot rocks on its soles, more at every
// landing, and falls; the stabilizer damps the rocking and it passes.
TEST(StabilizerInSimulation, ASmoothedWalkThatFallsOpenLoopOnSofterSolesPasses) {
  const double deg = std::numbers::pi / 180;
  const std::vector<wpg::Placement> steps = {{0.2, -0.19, 0}, {0.2, 0.19, 10 * deg}, {0.15, -0.19, 0}, {0.2, 0.19, -10 * deg}};
  wpg::Sequence seq = wpg::make_walk(hrp2(), robot::Side::left, steps);
  const robot::SelfCollision collision(hrp2());
  wpg::smooth(hrp2(), seq, wpg::kinematic_check(hrp2(), collision));
  const PlannedMotion walk = planned_motion(hrp2(), wpg::sample(hrp2(), seq, hrp2().gait.sample_dt));
  SimulationModel soft = model();
  soft.sole.stiffness = 3e6;
  SimulationOptions open_loop;
  open_loop.open_loop = true;
  const SimulationVerdict open = judge(hrp2(), simulate(hrp2(), soft, walk, {}, open_loop));
  EXPECT_TRUE(open.fell);
  const SimulationVerdict stabilized = judge(hrp2(), simulate(hrp2(), soft, walk, {}));
  EXPECT_TRUE(stabilized.passed()) << (stabilized.reasons.empty() ? "" : stabilized.reasons.front());
}

// Standing on both feet a quarter of the way through a ZMP shift: the stabilizer's desired CoPs
// share the weight by the lever, and the right foot's share is within 0.02 of the lever's for the
// CoM of the point masses (open loop the layers alone decide: 0.16 against 0.13).
TEST(StabilizerInSimulation, ADoubleSupportSharesTheWeightByTheLever) {
  wpg::Sequence seq = wpg::make_walk(hrp2(), robot::Side::left, {{0.2, -0.19, 0}});
  const PlannedMotion walk = planned_motion(hrp2(), wpg::sample(hrp2(), seq, hrp2().gait.sample_dt));
  const double t = hrp2().gait.t1 + 0.25 * (hrp2().gait.T - 2 * hrp2().gait.t1);
  const auto at = std::find_if(walk.samples.begin(), walk.samples.end(), [&](const PlannedSample& s) { return s.t >= t - 1e-9; });
  ASSERT_NE(at, walk.samples.end());
  const SimulationTrace trace = simulate(hrp2(), model(), standing_motion(*at, 1.5, hrp2().gait.sample_dt), {});
  const SimulatedSample& s = trace.samples.back();
  const robot::MassPoints masses = robot::mass_points(hrp2(), robot::body_frames(hrp2(), s.waist, s.q));
  Eigen::Vector2d com = Eigen::Vector2d::Zero();
  for (int link = 0; link < robot::kLinks; ++link) com += masses.mass[link] * masses.position[link].head<2>();
  com /= hrp2().total_mass();
  const Eigen::Vector2d right = centre_of(s.foot[0].sole), left = centre_of(s.foot[1].sole);
  const double lever = (com - left).dot(right - left) / (right - left).squaredNorm();
  EXPECT_NEAR(s.foot[0].force.z() / (s.foot[0].force.z() + s.foot[1].force.z()), lever, 0.02);
}

}  // namespace
}  // namespace footlab::planners::simulation
