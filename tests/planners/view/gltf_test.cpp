// The glTF of `footlab view` read back by tinygltf: its nodes, its animation channels at the CSV's
// times, each link's pose at sampled times against the collision checker's forward kinematics
// (robot::body_frames of wpg::waist_pose, then scene::to_world), and each link's mesh against the
// link's FCL shape.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>

#include <Eigen/Geometry>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>

#include "planners/robot/link_geometry.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/view/gltf.hpp"
#include "planners/wpg/trajectory_io.hpp"
#include "support/error.hpp"

namespace footlab::planners::view {
namespace {

namespace fs = std::filesystem;
const robot::Robot& R() { return robot::default_robot(); }

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_view_test";
  fs::create_directories(dir);
  return dir / name;
}

std::vector<wpg::Sample> walk_samples() {
  const wpg::Sequence seq = wpg::make_walk(R(), Side::left, {{0.2, -0.19, 0}, {0.2, 0.19, 10 * std::numbers::pi / 180}});
  return wpg::sample(R(), seq, R().gait.sample_dt);
}

// The t column of a CSV, read as text (a second reader, simpler than the one under test).
std::vector<double> csv_times(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("t,", 0), 0u);
  std::vector<double> t;
  while (std::getline(in, line)) t.push_back(std::stod(line.substr(0, line.find(','))));
  return t;
}

template <class T>
std::vector<T> accessor_values(const tinygltf::Model& m, int index) {
  const tinygltf::Accessor& a = m.accessors[index];
  const tinygltf::BufferView& v = m.bufferViews[a.bufferView];
  const int components = tinygltf::GetNumComponentsInType(a.type);
  std::vector<T> out(a.count * components);
  std::memcpy(out.data(), m.buffers[v.buffer].data.data() + v.byteOffset + a.byteOffset, out.size() * sizeof(T));
  return out;
}

tinygltf::Model read_back(const std::string& glb) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(glb.data()),
                                              static_cast<unsigned>(glb.size()));
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(err.empty()) << err;
  return model;
}

int node_named(const tinygltf::Model& m, const std::string& name) {
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return static_cast<int>(i);
  return -1;
}

TEST(Gltf, ReadsBackWithOneAnimatedNodePerLinkAtTheCsvTimes) {
  const std::vector<wpg::Sample> samples = walk_samples();
  const fs::path csv = scratch("walk.csv");
  wpg::write_trajectory_csv(csv, R(), samples);
  const Motion motion = read_trajectory_csv(R(), csv);
  const scene::Scene scene = scene::read_scene(scene::example_path("bar-5cm.json"));
  const SceneModel model = scene_model(R(), &scene, {}, motion);
  const tinygltf::Model g = read_back(glb_bytes(walk_gltf(R(), motion, model)));

  // world + 7 links + floor + 1 box + CoM and ZMP traces.
  EXPECT_EQ(g.nodes.size(), 1u + robot::kLinks + 2 + 2);
  ASSERT_EQ(g.scenes.size(), 1u);
  EXPECT_EQ(g.nodes[g.scenes[0].nodes[0]].children.size(), g.nodes.size() - 1);
  ASSERT_EQ(g.animations.size(), 1u);
  const tinygltf::Animation& a = g.animations[0];
  ASSERT_EQ(a.channels.size(), 2u * robot::kLinks);
  const std::vector<double> t = csv_times(csv);
  ASSERT_EQ(t.size(), samples.size());
  for (int link = 0; link < robot::kLinks; ++link) {
    const int node = node_named(g, robot::link_name(link));
    ASSERT_GE(node, 0) << robot::link_name(link);
    int paths = 0;
    for (const auto& c : a.channels) {
      if (c.target_node != node) continue;
      ++paths;
      EXPECT_TRUE(c.target_path == "translation" || c.target_path == "rotation");
      const tinygltf::AnimationSampler& s = a.samplers[c.sampler];
      EXPECT_EQ(s.interpolation, "LINEAR");
      const std::vector<float> times = accessor_values<float>(g, s.input);
      ASSERT_EQ(times.size(), t.size());
      for (std::size_t i = 0; i < t.size(); ++i) ASSERT_EQ(times[i], static_cast<float>(t[i])) << i;
      EXPECT_EQ(g.accessors[s.output].count, t.size());
    }
    EXPECT_EQ(paths, 2) << robot::link_name(link);
  }
}

// The pose of `link` at sample i from the file's channels.
robot::Pose channel_pose(const tinygltf::Model& g, int node, std::size_t i) {
  robot::Pose p;
  for (const auto& c : g.animations[0].channels) {
    if (c.target_node != node) continue;
    const std::vector<float> v = accessor_values<float>(g, g.animations[0].samplers[c.sampler].output);
    if (c.target_path == "translation") p.p = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    else p.R = Eigen::Quaterniond(v[4 * i + 3], v[4 * i], v[4 * i + 1], v[4 * i + 2]).normalized().toRotationMatrix();
  }
  return p;
}

TEST(Gltf, LinkPosesAreTheCollisionCheckersFrames) {
  // A walk in the frame of the start's support foot, placed on a start away from the origin
  // (as `plan discrete --traj` with its PLAN.json).
  const std::vector<wpg::Sample> samples = walk_samples();
  const fs::path csv = scratch("placed.csv");
  wpg::write_trajectory_csv(csv, R(), samples);
  Motion motion = read_trajectory_csv(R(), csv);
  const scene::Footprint start{Side::left, 1.3, -0.4, 35};
  place_on_start(motion, start, "test");
  ASSERT_TRUE(motion.start.has_value());
  const tinygltf::Model g = read_back(glb_bytes(walk_gltf(R(), motion, scene_model(R(), nullptr, {}, motion))));
  double worst_p = 0, worst_R = 0;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < samples.size(); i += 37) {
    const robot::BodyFrames expected =
        scene::to_world(start, robot::body_frames(R(), wpg::waist_pose(R(), samples[i].state), samples[i].q));
    for (int link = 0; link < robot::kLinks; ++link) {
      const robot::Pose got = channel_pose(g, node_named(g, robot::link_name(link)), i);
      worst_p = std::max(worst_p, (got.p - expected.link[link].p).norm());
      worst_R = std::max(worst_R, (got.R - expected.link[link].R).norm());
      ++checked;
    }
  }
  EXPECT_GT(checked, 7u * 20);
  EXPECT_LT(worst_p, 1e-5);  // float32 of coordinates of a few metres
  EXPECT_LT(worst_R, 1e-5);
  // The feet of the first sample stand on the start: the left sole at (1.3, -0.4), 35 degrees.
  const robot::Pose left = channel_pose(g, node_named(g, "left_foot"), 0);
  EXPECT_NEAR(left.p.x(), 1.3, 1e-6);
  EXPECT_NEAR(left.p.y(), -0.4, 1e-6);
  EXPECT_NEAR(std::atan2(left.R(1, 0), left.R(0, 0)) * 180 / std::numbers::pi, 35, 1e-4);
}

TEST(Gltf, EachLinkMeshIsItsCollisionShape) {
  const Motion motion = motion_of(R(), walk_samples());
  const tinygltf::Model g = read_back(glb_bytes(walk_gltf(R(), motion, {})));
  for (int link = 0; link < robot::kLinks; ++link) {
    const tinygltf::Node& n = g.nodes[node_named(g, robot::link_name(link))];
    const tinygltf::Accessor& pos = g.accessors[g.meshes[n.mesh].primitives[0].attributes.at("POSITION")];
    const auto shape = robot::link_geometry(R(), link);
    const Eigen::Vector3d c = robot::link_geometry_offset(R(), link).p;
    Eigen::Vector3d half;
    if (const auto* box = dynamic_cast<const fcl::Boxd*>(shape.get())) half = box->side / 2;
    else {
      const auto* cap = dynamic_cast<const fcl::Capsuled*>(shape.get());
      ASSERT_NE(cap, nullptr);
      half = {cap->radius, cap->radius, cap->lz / 2 + cap->radius};
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(pos.minValues[k], c[k] - half[k], 1e-6) << robot::link_name(link) << " axis " << k;
      EXPECT_NEAR(pos.maxValues[k], c[k] + half[k], 1e-6) << robot::link_name(link) << " axis " << k;
    }
  }
}

TEST(Motion, WaistColumnsWhenPresentElseTheSamplingsWaist) {
  const std::vector<wpg::Sample> samples = walk_samples();
  const fs::path csv = scratch("plain.csv"), with_waist = scratch("waist.csv");
  wpg::write_trajectory_csv(csv, R(), samples);
  const Motion plain = read_trajectory_csv(R(), csv);
  for (std::size_t i : {std::size_t{0}, samples.size() / 2, samples.size() - 1}) {
    const robot::Pose w = wpg::waist_pose(R(), samples[i].state);
    EXPECT_LT((plain.waist[i].p - w.p).norm(), 1e-12);
    EXPECT_LT((plain.waist[i].R - w.R).norm(), 1e-12);
  }
  // The same file with waist_x, waist_y, waist_z appended: 3 cm behind the CoM, 1 cm lower.
  std::ifstream in(csv);
  std::ofstream out(with_waist);
  std::string line;
  std::getline(in, line);
  out << line << ",waist_x,waist_y,waist_z\n";
  for (std::size_t i = 0; std::getline(in, line); ++i)
    out << line << "," << samples[i].state.com.x() - 0.03 << "," << samples[i].state.com.y() << ","
        << R().gait.waist_height - 0.01 << "\n";
  out.close();
  const Motion moved = read_trajectory_csv(R(), with_waist);
  EXPECT_NEAR(moved.waist[5].p.x(), samples[5].state.com.x() - 0.03, 1e-9);
  EXPECT_NEAR(moved.waist[5].p.z(), R().gait.waist_height - 0.01, 1e-9);
}

TEST(Motion, PlacedOnTheStartOnlyWhenItStartsAtTheOrigin) {
  Motion m = motion_of(R(), walk_samples());
  const scene::Footprint origin{Side::left, 0, 0, 0}, away{Side::left, 2, 1, 90};
  place_on_start(m, origin, "x");
  EXPECT_FALSE(m.start.has_value());  // already on its start
  place_on_start(m, away, "x");
  ASSERT_TRUE(m.start.has_value());   // the frame of the start's support foot
  EXPECT_EQ(m.start->x, 2);
  // A motion that starts elsewhere than both: an error that names the files.
  Motion shifted = motion_of(R(), walk_samples());
  shifted.first_feet[static_cast<int>(Side::left)][0] = 0.5;
  EXPECT_THROW(place_on_start(shifted, away, "x"), InputError);
}

TEST(Motion, BadCsvIsAnInputErrorNamingTheFile) {
  const fs::path bad = scratch("bad.csv");
  std::ofstream(bad) << "t,com_x\n0,1\n";
  try {
    read_trajectory_csv(R(), bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no column com_y"), std::string::npos) << e.what();
  }
  const fs::path csv = scratch("nan.csv");
  wpg::write_trajectory_csv(csv, R(), walk_samples());
  std::ifstream in(csv);
  std::string header, row;
  std::getline(in, header), std::getline(in, row);
  std::ofstream(bad) << header << "\n" << row << "\n" << "x" << row.substr(row.find(',')) << "\n";
  EXPECT_THROW(read_trajectory_csv(R(), bad), InputError);
}

}  // namespace
}  // namespace footlab::planners::view
