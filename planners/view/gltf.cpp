#include "planners/view/gltf.hpp"

#include <cstring>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::view {

namespace {

// Buffer views and accessors into the model's one buffer (the GLB's binary chunk).
class Writer {
 public:
  explicit Writer(tinygltf::Model& model) : model_(model) { model_.buffers.resize(1); }

  int accessor(const std::vector<float>& values, int type, int components, std::size_t count, int target,
               bool bounds) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(float), target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = type;
    a.count = count;
    if (bounds && count > 0) {
      a.minValues.assign(components, std::numeric_limits<double>::infinity());
      a.maxValues.assign(components, -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < components; ++c) {
          const double v = values[i * components + c];
          a.minValues[c] = std::min(a.minValues[c], v), a.maxValues[c] = std::max(a.maxValues[c], v);
        }
    }
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }
  int indices(const std::vector<std::uint32_t>& values) {
    tinygltf::Accessor a;
    a.bufferView = view(values.data(), values.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.type = TINYGLTF_TYPE_SCALAR;
    a.count = values.size();
    model_.accessors.push_back(a);
    return static_cast<int>(model_.accessors.size() - 1);
  }
  int material(const std::string& name, const Rgba& c, bool double_sided) {
    tinygltf::Material m;
    m.name = name;
    m.pbrMetallicRoughness.baseColorFactor = {c.r, c.g, c.b, c.a};
    m.pbrMetallicRoughness.metallicFactor = 0;
    m.pbrMetallicRoughness.roughnessFactor = 0.85;
    m.doubleSided = double_sided;
    if (c.a < 1) m.alphaMode = "BLEND";
    model_.materials.push_back(m);
    return static_cast<int>(model_.materials.size() - 1);
  }

 private:
  int view(const void* bytes, std::size_t size, int target) {
    std::vector<unsigned char>& data = model_.buffers[0].data;
    while (data.size() % 4) data.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data.size();
    v.byteLength = size;
    v.target = target;
    data.resize(data.size() + size);
    std::memcpy(data.data() + v.byteOffset, bytes, size);
    model_.bufferViews.push_back(v);
    return static_cast<int>(model_.bufferViews.size() - 1);
  }
  tinygltf::Model& model_;
};

std::vector<float> flat(const std::vector<Eigen::Vector3f>& v) {
  std::vector<float> out;
  out.reserve(3 * v.size());
  for (const auto& p : v) out.insert(out.end(), {p.x(), p.y(), p.z()});
  return out;
}

// A mesh of one primitive: `points` (POSITION), coloured, drawn in `mode`.
tinygltf::Primitive primitive(Writer& w, const std::vector<Eigen::Vector3f>& points, const std::string& name,
                              const Rgba& color, bool double_sided, int mode) {
  tinygltf::Primitive p;
  p.attributes["POSITION"] = w.accessor(flat(points), TINYGLTF_TYPE_VEC3, 3, points.size(), TINYGLTF_TARGET_ARRAY_BUFFER, true);
  p.material = w.material(name, color, double_sided);
  p.mode = mode;
  return p;
}

int add_mesh(tinygltf::Model& model, const std::string& name, const tinygltf::Primitive& p) {
  tinygltf::Mesh m;
  m.name = name;
  m.primitives.push_back(p);
  model.meshes.push_back(m);
  return static_cast<int>(model.meshes.size() - 1);
}

int add_mesh(tinygltf::Model& model, Writer& w, const Mesh& mesh, bool double_sided) {
  tinygltf::Primitive p = primitive(w, mesh.positions, mesh.name, mesh.color, double_sided, TINYGLTF_MODE_TRIANGLES);
  p.attributes["NORMAL"] = w.accessor(flat(mesh.normals), TINYGLTF_TYPE_VEC3, 3, mesh.normals.size(),
                                      TINYGLTF_TARGET_ARRAY_BUFFER, false);
  p.indices = w.indices(mesh.triangles);
  return add_mesh(model, mesh.name, p);
}

int add_line(tinygltf::Model& model, Writer& w, const Polyline& line) {
  return add_mesh(model, line.name, primitive(w, line.points, line.name, line.color, false, TINYGLTF_MODE_LINE_STRIP));
}

// A node under `parent` (0: the root "world").
int add_node(tinygltf::Model& model, const std::string& name, int mesh, int parent = 0) {
  tinygltf::Node n;
  n.name = name;
  n.mesh = mesh;
  model.nodes.push_back(n);
  model.nodes[parent].children.push_back(static_cast<int>(model.nodes.size() - 1));
  return static_cast<int>(model.nodes.size() - 1);
}

// A group shown from g.from to g.to: its scale steps between 1 and a millionth (glTF has no
// visibility; a zero scale would make its matrix singular).
void add_timed_group(tinygltf::Model& model, Writer& w, tinygltf::Animation& animation, const TimedGroup& g,
                     double t0, double t1) {
  if (g.to <= t0 || g.from > t1) return;  // never shown while the robot moves
  constexpr float kHidden = 1e-6f;
  std::vector<float> times, scales;
  auto key = [&](double t, float scale) {
    times.push_back(static_cast<float>(t));
    scales.insert(scales.end(), {scale, scale, scale});
  };
  if (g.from > t0) key(t0, kHidden), key(g.from, 1);
  else key(t0, 1);
  if (g.to <= t1) key(g.to, kHidden);
  const int node = add_node(model, g.name, -1);
  model.nodes[node].scale = {scales[0], scales[1], scales[2]};
  for (const Mesh& m : g.meshes) add_node(model, m.name, add_mesh(model, w, m, true), node);
  tinygltf::AnimationSampler sampler;
  sampler.input = w.accessor(times, TINYGLTF_TYPE_SCALAR, 1, times.size(), -1, true);
  sampler.output = w.accessor(scales, TINYGLTF_TYPE_VEC3, 3, times.size(), -1, false);
  sampler.interpolation = "STEP";
  animation.samplers.push_back(sampler);
  tinygltf::AnimationChannel channel;
  channel.sampler = static_cast<int>(animation.samplers.size() - 1);
  channel.target_node = node;
  channel.target_path = "scale";
  animation.channels.push_back(channel);
}

}  // namespace

tinygltf::Model walk_gltf(const robot::Robot& robot, const Motion& motion, const SceneModel& scene) {
  ensure(motion.size() > 0, "walk_gltf: a motion without samples");
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "footlab view";
  Writer w(model);
  tinygltf::Node world;
  world.name = "world";
  const double s = std::sqrt(0.5);
  world.rotation = {-s, 0, 0, s};  // -90 degrees about x: footlab's z up is glTF's y up
  model.nodes.push_back(world);

  // The links: each frame of every sample, the rotations' signs kept continuous (q and -q are
  // the same rotation; interpolation goes the short way either way).
  std::vector<float> times(motion.t.begin(), motion.t.end());
  const int time_accessor = w.accessor(times, TINYGLTF_TYPE_SCALAR, 1, times.size(), -1, true);
  std::array<std::vector<float>, robot::kLinks> translation, rotation;
  std::array<Eigen::Quaterniond, robot::kLinks> previous;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    const robot::BodyFrames frames = motion.frames(robot, i);
    for (int link = 0; link < robot::kLinks; ++link) {
      const robot::Pose& f = frames.link[link];
      Eigen::Quaterniond q(f.R);
      q.normalize();
      if (i > 0 && q.dot(previous[link]) < 0) q.coeffs() = -q.coeffs();
      previous[link] = q;
      for (int k = 0; k < 3; ++k) translation[link].push_back(static_cast<float>(f.p[k]));
      for (double c : {q.x(), q.y(), q.z(), q.w()}) rotation[link].push_back(static_cast<float>(c));
    }
  }
  tinygltf::Animation animation;
  animation.name = "walk";
  for (int link = 0; link < robot::kLinks; ++link) {
    const int node = add_node(model, robot::link_name(link), add_mesh(model, w, link_mesh(robot, link), false));
    model.nodes[node].translation.assign(translation[link].begin(), translation[link].begin() + 3);
    model.nodes[node].rotation.assign(rotation[link].begin(), rotation[link].begin() + 4);
    const std::pair<const char*, const std::vector<float>*> paths[] = {{"translation", &translation[link]},
                                                                        {"rotation", &rotation[link]}};
    for (const auto& [path, values] : paths) {
      tinygltf::AnimationSampler sampler;
      sampler.input = time_accessor;
      const bool vec3 = values == &translation[link];
      sampler.output = w.accessor(*values, vec3 ? TINYGLTF_TYPE_VEC3 : TINYGLTF_TYPE_VEC4, vec3 ? 3 : 4, motion.size(),
                                  -1, false);
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size() - 1);
      channel.target_node = node;
      channel.target_path = path;
      animation.channels.push_back(channel);
    }
  }

  for (const Mesh& m : scene.meshes) add_node(model, m.name, add_mesh(model, w, m, true));
  for (const TimedGroup& g : scene.timed) add_timed_group(model, w, animation, g, motion.t.front(), motion.t.back());
  for (const Polyline& l : scene.lines)
    if (l.points.size() >= 2) add_node(model, l.name + " trace", add_line(model, w, l));
  model.animations.push_back(animation);

  tinygltf::Scene root;
  root.name = "footlab";
  root.nodes = {0};
  model.scenes.push_back(root);
  model.defaultScene = 0;
  return model;
}

std::string glb_bytes(const tinygltf::Model& model) {
  std::ostringstream out;
  tinygltf::TinyGLTF gltf;
  if (!gltf.WriteGltfSceneToStream(&model, out, false, true)) throw InternalError("tinygltf could not write the glTF");
  return out.str();
}

void write_glb(const std::filesystem::path& path, const tinygltf::Model& model) {
  support::write_file_atomic(path, glb_bytes(model));
}

}  // namespace footlab::planners::view
