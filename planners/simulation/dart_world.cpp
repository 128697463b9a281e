// The one translation unit that includes DART: the multibody model of the lower body, the world
// (floor, boxes, contacts with friction), the joint servos and the loop that records the trace
// (docs/simulation.md).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>
#include <type_traits>
#include <unordered_map>

#include <dart/collision/CollisionObject.hpp>
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/collision/fcl/FCLCollisionDetector.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/dynamics/UniversalJoint.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>

#include "planners/robot/link_geometry.hpp"
#include "planners/simulation/compliant_sole.hpp"
#include "planners/simulation/simulator.hpp"
#include "planners/simulation/stabilizer.hpp"
#include "planners/simulation/verdict.hpp"
#include "support/error.hpp"

namespace footlab::planners::simulation {

namespace dd = dart::dynamics;
using robot::Link;
using robot::Side;

std::string body_name(int body) {
  if (body >= 0) return robot::link_name(body);
  if (body == kFloor) return "floor";
  return "box " + std::to_string(-2 - body);
}

namespace {

constexpr int kBaseDofs = 6;  // the waist's free joint

Eigen::Isometry3d isometry(const robot::Pose& p) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = p.R;
  T.translation() = p.p;
  return T;
}
robot::Pose pose(const Eigen::Isometry3d& T) { return {T.linear(), T.translation()}; }
Eigen::Isometry3d translation(const Eigen::Vector3d& v) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = v;
  return T;
}

// The robot as DART builds it, with the shape -> body map the contacts are read through.
struct RobotModel {
  dd::SkeletonPtr skeleton;
  std::array<dd::BodyNode*, robot::kLinks> link{};
  std::unordered_map<const dd::ShapeFrame*, int> body_of;  // collision shape -> robot::Link / kFloor / box
};

// A body and the joint to its parent, the body named and given its mass properties at creation.
template <class JointType>
dd::BodyNode* add_body(dd::Skeleton& skeleton, dd::BodyNode* parent, const typename JointType::Properties& joint,
                       const std::string& name, double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& moments) {
  return skeleton
      .createJointAndBodyNodePair<JointType>(
          parent, joint, dd::BodyNode::AspectProperties(name, dd::Inertia(mass, com, moments.asDiagonal())))
      .second;
}

// A link's collision shape: the robot file's box or capsule (robot::link_geometry_offset places it).
// DART 6.12 passes no capsule to FCL (it would put a 0.1 m ball in its place): the capsule is a
// cylinder with a ball at each end. DART's own detector has no cylinder-box test either: there the
// capsule is a row of balls of its radius along the segment, at most one radius apart (their union
// lies inside the capsule, its surface at most 0.14 radius in).
void add_link_shape(RobotModel& m, const robot::Robot& robot, int link, Detector detector, double friction,
                    bool rigid_soles, double sole_layer) {
  const robot::Pose offset = robot::link_geometry_offset(robot, link);
  auto attach = [&](const dd::ShapePtr& shape, const Eigen::Isometry3d& T) {
    dd::ShapeNode* node = m.link[link]->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(shape);
    node->setRelativeTransform(T);
    node->getDynamicsAspect()->setFrictionCoeff(friction);
    m.body_of[node] = link;
  };
  if (link == robot::waist) {
    attach(std::make_shared<dd::BoxShape>(robot.waist_box.size), isometry(offset));
    return;
  }
  if (link == robot::right_foot || link == robot::left_foot) {
    // With compliant soles the bottom `thickness` of the box is the rubber layer (compliant_sole.hpp):
    // the rigid box above it meets the floor only when the layer has bottomed out.
    const robot::Box& b = robot.foot_box;
    const double layer = rigid_soles ? 0 : sole_layer;
    attach(std::make_shared<dd::BoxShape>(Eigen::Vector3d(b.size.x(), b.size.y(), b.size.z() - layer)),
           isometry(offset) * translation({0, 0, layer / 2}));
    return;
  }
  const robot::Capsule& c =
      link == robot::right_thigh || link == robot::left_thigh ? robot.thigh_capsule : robot.shin_capsule;
  const double length = c.to - c.from;
  if (detector != Detector::dart) {  // exactly the capsule: a cylinder and a ball at each end
    attach(std::make_shared<dd::CylinderShape>(c.radius, length), isometry(offset));
    for (double z : {-length / 2, length / 2})
      attach(std::make_shared<dd::SphereShape>(c.radius), isometry(offset) * translation({0, 0, z}));
    return;
  }
  const int n = static_cast<int>(std::ceil(length / c.radius)) + 1;
  for (int i = 0; i < n; ++i) {
    const double z = -length / 2 + length * i / (n - 1);
    attach(std::make_shared<dd::SphereShape>(c.radius), isometry(offset) * translation({0, 0, z}));
  }
}

RobotModel build_robot(const robot::Robot& robot, const SimulationModel& model, Detector detector, double friction,
                       bool rigid_soles) {
  RobotModel m;
  m.skeleton = dd::Skeleton::create("robot");
  // Masses and centres of mass exactly as the robot file gives them: its point masses
  // (robot::mass_points) in a reference configuration, brought back into each link's frame.
  const robot::BodyFrames frames = robot::body_frames(robot, robot::Pose{}, robot::JointVector{});
  const robot::MassPoints masses = robot::mass_points(robot, frames);
  std::array<Eigen::Vector3d, robot::kLinks> com;
  for (int link = 0; link < robot::kLinks; ++link)
    com[link] = frames.link[link].R.transpose() * (masses.position[link] - frames.link[link].p);
  auto add_link = [&]<class JointType>(std::type_identity<JointType>, dd::BodyNode* parent,
                                       const typename JointType::Properties& joint, int link) {
    m.link[link] = add_body<JointType>(*m.skeleton, parent, joint, robot::link_name(link), masses.mass[link],
                                       com[link], model.inertia[link]);
  };
  dd::FreeJoint::Properties base;
  base.mName = "waist_free";
  add_link(std::type_identity<dd::FreeJoint>{}, nullptr, base, robot::waist);

  // Right leg first: the DOFs after the base are then q0..q11 in the robot file's order.
  for (Side side : {Side::right, Side::left}) {
    const std::string s = robot::to_string(side) + "_";
    const int thigh = side == Side::right ? robot::right_thigh : robot::left_thigh;
    dd::BodyNode* waist = m.link[robot::waist];
    // hip yaw (z), then hip roll (x) and pitch (y): thigh frame = waist Rz(q0) Rx(q1) Ry(q2).
    dd::RevoluteJoint::Properties yaw;
    yaw.mName = s + "hip_yaw";
    yaw.mAxis = Eigen::Vector3d::UnitZ();
    yaw.mT_ParentBodyToJoint = translation(robot::hip_position(robot, side, robot::Pose{}));
    dd::BodyNode* hip = add_body<dd::RevoluteJoint>(*m.skeleton, waist, yaw, s + "hip_link", model.hip_link_mass,
                                                    Eigen::Vector3d::Zero(), model.hip_link_inertia);
    dd::UniversalJoint::Properties roll_pitch;
    roll_pitch.mName = s + "hip_roll_pitch";
    roll_pitch.mAxis = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY()};
    add_link(std::type_identity<dd::UniversalJoint>{}, hip, roll_pitch, thigh);
    // knee (y) at thigh_length down the thigh: shin frame = thigh Ry(q3).
    dd::RevoluteJoint::Properties knee;
    knee.mName = s + "knee";
    knee.mAxis = Eigen::Vector3d::UnitY();
    knee.mT_ParentBodyToJoint = translation({0, 0, -robot.legs.thigh_length});
    add_link(std::type_identity<dd::RevoluteJoint>{}, m.link[thigh], knee, thigh + 1);
    // ankle pitch (y) then roll (x) at shin_length down the shin; the foot frame at the sole,
    // ankle_height below the ankle: foot = shin Ry(q4) Rx(q5) translated by (0, 0, -ankle_height).
    dd::UniversalJoint::Properties ankle;
    ankle.mName = s + "ankle";
    ankle.mAxis = {Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
    ankle.mT_ParentBodyToJoint = translation({0, 0, -robot.legs.shin_length});
    ankle.mT_ChildBodyToJoint = translation({0, 0, robot.legs.ankle_height});
    add_link(std::type_identity<dd::UniversalJoint>{}, m.link[thigh + 1], ankle, thigh + 2);
  }
  for (int link = 0; link < robot::kLinks; ++link)
    add_link_shape(m, robot, link, detector, friction, rigid_soles, model.sole.thickness);
  // Position-controlled joints (docs/simulation.md, "The controller"): each a velocity servo that
  // DART's constraint solver holds together with the contacts, within the joint's torque limit.
  for (std::size_t i = 1; i < m.skeleton->getNumJoints(); ++i) m.skeleton->getJoint(i)->setActuatorType(dd::Joint::SERVO);
  for (int j = 0; j < robot::kJoints; ++j) {
    const double limit = model.torque_limit[j % robot::kLegJoints];
    m.skeleton->setForceLowerLimit(kBaseDofs + j, -limit);
    m.skeleton->setForceUpperLimit(kBaseDofs + j, limit);
  }
  return m;
}

void set_configuration(dd::Skeleton& skeleton, const robot::Pose& waist, const robot::JointVector& q) {
  Eigen::VectorXd x(kBaseDofs + robot::kJoints);
  x.head<kBaseDofs>() = dd::FreeJoint::convertToPositions(isometry(waist));
  for (int j = 0; j < robot::kJoints; ++j) x[kBaseDofs + j] = q[j];
  skeleton.setPositions(x);
  skeleton.setVelocities(Eigen::VectorXd::Zero(x.size()));
}

// A static body: a box welded to the world.
void add_static_box(dart::simulation::World& world, RobotModel& m, const std::string& name, const Eigen::Vector3d& size,
                    const Eigen::Isometry3d& T, int body, double friction) {
  dd::SkeletonPtr skeleton = dd::Skeleton::create(name);
  dd::WeldJoint::Properties weld;
  weld.mT_ParentBodyToJoint = T;
  dd::BodyNode* node =
      skeleton->createJointAndBodyNodePair<dd::WeldJoint>(nullptr, weld, dd::BodyNode::AspectProperties(name)).second;
  dd::ShapeNode* shape = node->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(std::make_shared<dd::BoxShape>(size));
  shape->getDynamicsAspect()->setFrictionCoeff(friction);
  skeleton->setMobile(false);
  m.body_of[shape] = body;
  world.addSkeleton(skeleton);
}

std::shared_ptr<dart::collision::CollisionDetector> make_detector(Detector d) {
  if (d == Detector::dart) return dart::collision::DARTCollisionDetector::create();
  auto fcl = dart::collision::FCLCollisionDetector::create();
  if (d == Detector::fcl_mesh) {
    fcl->setPrimitiveShapeType(dart::collision::FCLCollisionDetector::MESH);
    return fcl;
  }
  // DART's default FCL detector turns boxes, cylinders and balls into meshes; FCL's own primitives
  // are exact and faster (bench/planners/simulation measures both and DART's detector). DART warns
  // on std::cerr that FCL's primitives were incomplete before FCL 0.4 (Debian 12 has 0.7): that
  // one warning is not printed.
  std::streambuf* cerr = std::cerr.rdbuf();
  std::ostringstream warning;
  std::cerr.rdbuf(warning.rdbuf());
  fcl->setPrimitiveShapeType(dart::collision::FCLCollisionDetector::PRIMITIVE);
  std::cerr.rdbuf(cerr);
  return fcl;
}

// The reference at time t: the planned angles and the stabilizer's desired ZMP interpolated
// linearly, the angles' velocity the slope; a foot supports when the plan has it on the floor at
// both ends of the interval.
struct Reference {
  robot::JointVector q{}, dq{};
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();
  std::array<bool, 2> support{};
};
Reference reference_at(const PlannedMotion& motion, const StabilizerReference& stab, std::size_t& k, double t) {
  const auto& s = motion.samples;
  Reference r;
  if (t <= s.front().t || t >= s.back().t) {
    const std::size_t end = t <= s.front().t ? 0 : s.size() - 1;
    r.q = s[end].q, r.zmp = stab.zmp[end], r.support = stab.support[end];
    return r;
  }
  while (k + 1 < s.size() && s[k + 1].t <= t) ++k;
  const double h = s[k + 1].t - s[k].t, a = (t - s[k].t) / h;
  for (int j = 0; j < robot::kJoints; ++j) {
    r.q[j] = s[k].q[j] + a * (s[k + 1].q[j] - s[k].q[j]);
    r.dq[j] = (s[k + 1].q[j] - s[k].q[j]) / h;
  }
  r.zmp = stab.zmp[k] + a * (stab.zmp[k + 1] - stab.zmp[k]);
  for (int side = 0; side < 2; ++side) r.support[side] = stab.support[k][side] && stab.support[k + 1][side];
  return r;
}

// The servos' commands: the planned velocity and the position error brought back at the servos'
// bandwidth, dq_cmd = dq_ref + servo_bandwidth (q_ref - q). The constraint solver reaches dq_cmd
// within the step unless the torque limit clamps, so the position error obeys
// d(q_ref - q)/dt = -servo_bandwidth (q_ref - q): first order, no overshoot, at any link inertia.
// (An explicit PD at 1 kHz is bounded by the lightest subtree, a swing foot: docs/simulation.md.)
void command_servos(dd::Skeleton& skeleton, const SimulationModel& model, const Reference& ref) {
  const Eigen::VectorXd q = skeleton.getPositions();
  Eigen::VectorXd command = Eigen::VectorXd::Zero(q.size());
  for (int j = 0; j < robot::kJoints; ++j) {
    const int i = kBaseDofs + j;
    command[i] = ref.dq[j] + model.servo_bandwidth * (ref.q[j] - q[i]);
  }
  skeleton.setCommands(command);
}

// What the contacts of the last step say: per foot the floor's force and CoP, the ZMP of all the
// floor's forces, and the contacts that are not a sole on the floor.
struct ContactState {
  std::array<FootRecord, 2> foot;
  std::optional<Eigen::Vector2d> zmp;
  std::vector<std::pair<int, int>> others;  // (link, other body)
};
// With compliant soles, `soles` holds the rubber layers' forces of the step; DART's contacts of a
// foot's box with the floor (a layer that has bottomed out) add to them.
ContactState read_contacts(const dart::collision::CollisionResult& result, const RobotModel& m,
                           const std::array<SoleForces, 2>* soles) {
  ContactState c;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  double normal = 0;
  std::array<Eigen::Vector2d, 2> foot_moment{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  if (soles) {
    for (int side = 0; side < 2; ++side) {
      const SoleForces& f = (*soles)[side];
      c.foot[side].force = f.force;
      c.foot[side].contacts = f.contacts;
      c.foot[side].yaw_moment = f.torque.z();
      c.foot[side].yaw_moment_limit = f.yaw_limit;
      // The layer presses on the floor's plane z = 0: the forces' horizontal parts have no moment there.
      moment += f.force.z() * f.cop;
      normal += f.force.z();
      foot_moment[side] = f.force.z() * f.cop;
    }
  }
  for (const dart::collision::Contact& contact : result.getContacts()) {
    const auto a = m.body_of.find(contact.collisionObject1->getShapeFrame());
    const auto b = m.body_of.find(contact.collisionObject2->getShapeFrame());
    if (a == m.body_of.end() || b == m.body_of.end()) throw InternalError("simulation: a contact with an unknown body");
    // The force on the robot's body (contact.force acts on body 1).
    const bool robot_first = a->second >= 0;
    const int link = robot_first ? a->second : b->second, other = robot_first ? b->second : a->second;
    if (link < 0) continue;  // two static bodies
    const Eigen::Vector3d f = robot_first ? contact.force : Eigen::Vector3d(-contact.force);
    const Eigen::Vector3d& p = contact.point;
    if (other == kFloor) {
      // ZMP on the floor plane z = 0: the point about which the forces' horizontal moment vanishes.
      moment += Eigen::Vector2d(p.x() * f.z() - p.z() * f.x(), p.y() * f.z() - p.z() * f.y());
      normal += f.z();
    }
    if (other == kFloor && (link == robot::right_foot || link == robot::left_foot)) {
      const int side = static_cast<int>(link == robot::left_foot ? Side::left : Side::right);
      c.foot[side].force += f;
      foot_moment[side] += f.z() * Eigen::Vector2d(p.x(), p.y());
      ++c.foot[side].contacts;
    } else {
      c.others.emplace_back(link, other);
    }
  }
  for (int side = 0; side < 2; ++side)
    if (c.foot[side].force.z() > 0) c.foot[side].cop = foot_moment[side] / c.foot[side].force.z();
  if (normal > 0) c.zmp = moment / normal;
  return c;
}

struct World {
  dart::simulation::WorldPtr world;
  RobotModel robot;
};

World build_world(const robot::Robot& robot, const SimulationModel& model, const PlannedMotion& motion,
                  const std::vector<scene::Box>& boxes, const SimulationOptions& options) {
  World w;
  w.world = dart::simulation::World::create("footlab");
  w.world->setGravity(Eigen::Vector3d(0, 0, -robot.gait.g));
  w.world->setTimeStep(model.control_dt());
  w.world->getConstraintSolver()->setCollisionDetector(make_detector(options.detector));
  w.robot = build_robot(robot, model, options.detector, options.friction, options.rigid_soles);
  w.world->addSkeleton(w.robot.skeleton);
  // The floor: the plane z = 0 as the top of a 0.2 m thick box reaching 3 m beyond the waist's
  // path on every side (holes are not modelled).
  Eigen::Vector2d lo = motion.samples.front().waist.p.head<2>(), hi = lo;
  for (const PlannedSample& s : motion.samples) lo = lo.cwiseMin(s.waist.p.head<2>()), hi = hi.cwiseMax(s.waist.p.head<2>());
  const Eigen::Vector2d centre = (lo + hi) / 2, size = hi - lo + Eigen::Vector2d(6, 6);
  add_static_box(*w.world, w.robot, "floor", {size.x(), size.y(), 0.2}, translation({centre.x(), centre.y(), -0.1}),
                 kFloor, options.friction);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    Eigen::Isometry3d T = isometry(robot::yaw_pose(boxes[i].centre.x(), boxes[i].centre.y(), boxes[i].centre.z(),
                                                   boxes[i].yaw_deg * M_PI / 180));
    add_static_box(*w.world, w.robot, "box" + std::to_string(i), boxes[i].size, T, box_body(i), options.friction);
  }
  return w;
}

}  // namespace

SimulationTrace simulate(const robot::Robot& robot, const SimulationModel& model, const PlannedMotion& motion,
                         const std::vector<scene::Box>& boxes, const SimulationOptions& options) {
  if (motion.samples.size() < 2) throw InternalError("simulate: a motion needs 2 samples");
  World w = build_world(robot, model, motion, boxes, options);
  dd::Skeleton& skeleton = *w.robot.skeleton;
  const PlannedSample& first = motion.samples.front();
  set_configuration(skeleton, first.waist, first.q);

  SimulationTrace trace;
  trace.total_mass = skeleton.getMass();
  const double dt = model.control_dt(), t0 = first.t, t_end = motion.samples.back().t;
  const double hold_dt = robot.gait.sample_dt;
  const double t_stop = t_end + model.hold_time;
  std::size_t k = 0, next_sample = 0;
  double next_hold = t_end + hold_dt;
  std::vector<std::pair<int, int>> touching;  // other contacts at the previous step
  const SoleGrid grid = sole_grid(robot.foot_box, model.sole);
  std::array<SoleContactState, 2> sole_state;
  std::array<SoleForces, 2> sole_forces_now;
  // The stabilizer reads the feet's forces of the last step (a 1 ms old measurement) and corrects
  // the servos' references before this one.
  AnkleStabilizer stabilizer(robot, model.stabilizer);
  const StabilizerReference stab_ref = stabilizer_reference(robot, motion, model.stabilizer.desired_zmp);
  std::array<FootRecord, 2> measured{};
  // Steps are counted from t0 - settle_time, so that the physics time is exact in steps.
  const long settle_steps = std::lround(model.settle_time / dt);
  for (long step = -settle_steps;; ++step) {
    const double t = t0 + static_cast<double>(step) * dt;  // time before this step
    if (t > t_stop + 1e-9) break;
    Reference ref = reference_at(motion, stab_ref, k, t);
    if (!options.open_loop) {
      std::array<FootMeasurement, 2> feet;
      for (int side = 0; side < 2; ++side) {
        const int foot = side == static_cast<int>(Side::left) ? robot::left_foot : robot::right_foot;
        feet[side] = {measured[side].force.z(), measured[side].cop, pose(w.robot.link[foot]->getWorldTransform())};
      }
      stabilizer.step(feet, ref.zmp, ref.support, dt);
      stabilizer.correct(ref.q, ref.dq);
    }
    command_servos(skeleton, model, ref);
    if (!options.rigid_soles) {
      skeleton.clearExternalForces();
      for (int foot : {robot::right_foot, robot::left_foot}) {
        dd::BodyNode* body = w.robot.link[foot];
        const int side = static_cast<int>(foot == robot::left_foot ? Side::left : Side::right);
        SoleForces& f = sole_forces_now[side];
        f = sole_forces(grid, model.sole, options.friction, pose(body->getWorldTransform()), body->getLinearVelocity(),
                        body->getAngularVelocity(), sole_state[side]);
        for (const SoleForces::Point& p : f.points) body->addExtForce(p.force, p.local, false, true);
        body->addExtTorque(f.torque, false);
      }
    }
    w.world->step();
    ++trace.steps;
    const double t_after = t + dt;
    const ContactState c =
        read_contacts(w.world->getLastCollisionResult(), w.robot, options.rigid_soles ? nullptr : &sole_forces_now);
    measured = c.foot;
    std::vector<std::pair<int, int>> now = c.others;
    std::sort(now.begin(), now.end());
    now.erase(std::unique(now.begin(), now.end()), now.end());
    for (const auto& pair : now)
      if (t_after >= t0 && !std::binary_search(touching.begin(), touching.end(), pair))
        trace.obstacle_contacts.push_back({t_after, pair.first, pair.second});
    touching = std::move(now);

    // Record at the planned samples' times (and every sample_dt of the held posture).
    const bool planned = next_sample < motion.samples.size() && t_after >= motion.samples[next_sample].t - 1e-9;
    const bool held = next_sample >= motion.samples.size() && t_after >= next_hold - 1e-9;
    if (!planned && !held) continue;
    SimulatedSample s;
    s.t = planned ? motion.samples[next_sample].t : next_hold;
    s.waist = pose(w.robot.link[robot::waist]->getWorldTransform());
    const Eigen::VectorXd q = skeleton.getPositions();
    for (int j = 0; j < robot::kJoints; ++j) s.q[j] = q[kBaseDofs + j];
    Reference tracked = reference_at(motion, stab_ref, k, t_after);
    if (!options.open_loop) {
      stabilizer.correct(tracked.q, tracked.dq);
      s.ankle_correction = stabilizer.correction();
    }
    s.q_ref = tracked.q;
    s.foot = c.foot;
    s.foot[static_cast<int>(Side::right)].sole = pose(w.robot.link[robot::right_foot]->getWorldTransform());
    s.foot[static_cast<int>(Side::left)].sole = pose(w.robot.link[robot::left_foot]->getWorldTransform());
    s.zmp = c.zmp;
    if (planned) s.planned_zmp = motion.samples[next_sample].zmp;
    s.other_contacts = static_cast<int>(c.others.size());
    trace.samples.push_back(s);
    if (planned) ++next_sample;
    else next_hold += hold_dt;
    if (options.stop_at_fall && has_fallen(s.waist)) break;
  }
  trace.simulated_seconds = static_cast<double>(trace.steps) * dt;
  return trace;
}

std::array<robot::Pose, robot::kLinks> model_link_frames(const robot::Robot& robot, const SimulationModel& model,
                                                         const robot::Pose& waist, const robot::JointVector& q) {
  RobotModel m = build_robot(robot, model, Detector::fcl, 0.7, false);
  set_configuration(*m.skeleton, waist, q);
  std::array<robot::Pose, robot::kLinks> frames;
  for (int link = 0; link < robot::kLinks; ++link) frames[link] = pose(m.link[link]->getWorldTransform());
  return frames;
}

}  // namespace footlab::planners::simulation
