#include "planners/discrete/swept_format.hpp"

#include <bit>
#include <cstring>
#include <unistd.h>

#include "planners/approx/format.hpp"
#include "support/binary.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::discrete {

static_assert(std::endian::native == std::endian::little, "the swept-volume format is written little-endian");

namespace {

using Writer = support::BinaryWriter;
using Reader = support::BinaryReader;

void put_vector(Writer& w, const Eigen::Vector3d& v) {
  for (int k = 0; k < 3; ++k) w.put(v[k]);
}
Eigen::Vector3d get_vector(Reader& r, const char* field) {
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = r.get<double>(field);
  return v;
}

void put_header(Writer& w, const SweptVolumes& v) {
  w.put_bytes(v.robot_summary().dump());
  w.put(v.margin());
  w.put(v.trajectory_dt());
  w.put<std::uint64_t>(v.seed());
  w.put<std::uint64_t>(v.samples_per_volume());
}

}  // namespace

std::string serialise_volume(const SweptVolume& v) {
  Writer w;
  w.put(v.step.x);
  w.put(v.step.y);
  w.put(v.step.yaw);
  put_vector(w, v.box.lo);
  put_vector(w, v.box.hi);
  w.put(v.outside_value);
  w.put<std::uint64_t>(v.samples);
  w.put(v.build_seconds);
  w.put_bytes(approx::serialise(v.approximation));
  w.put<std::uint64_t>(v.mesh.vertices.size());
  for (const auto& p : v.mesh.vertices)
    for (double c : p) w.put(c);
  w.put<std::uint64_t>(v.mesh.triangles.size());
  for (const auto& t : v.mesh.triangles)
    for (int c : t) w.put<std::int32_t>(c);
  w.put(v.heights.down);
  w.put(v.heights.up);
  return w.out;
}

SweptVolume deserialise_volume(std::string_view bytes, const std::string& where) {
  Reader r(bytes, where);
  wpg::Placement step;
  step.x = r.get<double>("step");
  step.y = r.get<double>("step");
  step.yaw = r.get<double>("step");
  Box3 box{get_vector(r, "box"), get_vector(r, "box")};
  if (!((box.lo.array() < box.hi.array()).all())) r.fail("empty volume box");
  const double outside = r.get<double>("outside value");
  if (!(outside > 0)) r.fail("the value outside the box must be positive");
  const auto samples = r.get<std::uint64_t>("samples");
  const double seconds = r.get<double>("build time");
  approx::CompiledApproximation a = approx::deserialise(r.get_bytes("approximation"), where);
  if (a.dimension() != 3) r.fail("the approximation is not 3-dimensional");
  for (int k = 0; k < 3; ++k)
    if (a.data().box.lo[k] != box.lo[k] || a.data().box.hi[k] != box.hi[k])
      r.fail("the approximation's box differs from the volume's");
  approx::Mesh mesh;
  const auto nv = r.get<std::uint64_t>("mesh vertex count");
  if (nv > r.remaining() / 24) r.fail("truncated in mesh vertices");
  mesh.vertices.resize(nv);
  for (auto& p : mesh.vertices)
    for (double& c : p) c = r.get<double>("mesh vertices");
  const auto nt = r.get<std::uint64_t>("mesh triangle count");
  if (nt > r.remaining() / 12) r.fail("truncated in mesh triangles");
  mesh.triangles.resize(nt);
  for (auto& t : mesh.triangles)
    for (int& c : t) {
      c = r.get<std::int32_t>("mesh triangles");
      if (c < 0 || static_cast<std::uint64_t>(c) >= nv) r.fail("mesh vertex index out of range");
    }
  SwingHeights heights;
  heights.down = r.get<double>("swing heights");
  heights.up = r.get<double>("swing heights");
  if (!(heights.down >= 0 && heights.up >= 0)) r.fail("negative swing height");
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " unexpected bytes after a volume");
  return SweptVolume{step, box, outside, std::move(a), std::move(mesh), samples, seconds, heights};
}

std::string serialise(const SweptVolumes& v) {
  Writer w;
  w.begin_sealed(kSweptMagic, kSweptFormatVersion);
  put_header(w, v);
  w.put<std::uint64_t>(v.size());
  for (const SweptVolume& volume : v.volumes_) w.put_bytes(serialise_volume(volume));
  return w.seal();
}

SweptVolumes deserialise_volumes(std::string_view bytes, const std::string& where) {
  Reader r(support::open_sealed(bytes, kSweptMagic, kSweptFormatVersion, where, "swept-volume file"), where);
  SweptVolumes out;
  const std::string_view robot = r.get_bytes("robot");
  try {
    out.robot_ = support::Json::parse(robot);
  } catch (const std::exception&) {
    r.fail("malformed robot summary");
  }
  out.margin_ = r.get<double>("margin");
  out.trajectory_dt_ = r.get<double>("trajectory dt");
  out.seed_ = r.get<std::uint64_t>("seed");
  out.samples_per_volume_ = r.get<std::uint64_t>("samples per volume");
  if (!(out.margin_ >= 0) || !(out.trajectory_dt_ > 0)) r.fail("margin or trajectory step out of range");
  const auto count = r.get<std::uint64_t>("volume count");
  if (count == 0 || count > r.remaining() / 8) r.fail("bad volume count " + std::to_string(count));
  for (std::uint64_t i = 0; i < count; ++i)
    out.volumes_.push_back(deserialise_volume(r.get_bytes("volume"), where + ": volume " + std::to_string(i)));
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " unexpected bytes before the checksum");
  return out;
}

void SweptVolumes::save(const std::filesystem::path& path) const { support::write_file_atomic(path, serialise(*this)); }

SweptVolumes SweptVolumes::load(const std::filesystem::path& path) {
  return deserialise_volumes(support::read_file(path), path.string());
}

std::uint64_t build_digest(const robot::Robot& robot, const TransitionModel& model, const SweptBuildOptions& options) {
  Writer w;
  w.put_bytes(robot.to_json().dump());
  w.put(options.margin);
  w.put(options.trajectory_dt > 0 ? options.trajectory_dt : robot.gait.sample_dt);
  w.put<std::uint64_t>(options.seed);
  w.put<std::uint64_t>(options.effective_samples());
  w.put(options.padding);
  w.put<std::uint8_t>(options.meshes);
  const MeshOptions& m = options.effective_mesh();
  for (double x : {m.facet_size, m.facet_distance, m.facet_angle_deg, m.seed_spacing}) w.put(x);
  for (std::size_t i = 0; i < model.size(); ++i) {
    w.put(model.left[i].x);
    w.put(model.left[i].y);
    w.put(model.left[i].yaw);
    w.put(model.swings[i].down);
    w.put(model.swings[i].up);
  }
  return support::fnv1a64(w.out);
}

// ---- the journal -------------------------------------------------------------------------

BuildJournal::BuildJournal(std::filesystem::path path, std::uint64_t digest) : path_(std::move(path)) {
  Writer head;
  head.out.append(kJournalMagic, sizeof kJournalMagic);
  head.put<std::uint32_t>(kSweptFormatVersion);
  head.put<std::uint64_t>(digest);
  std::string bytes;
  std::error_code ec;
  if (std::filesystem::exists(path_, ec)) bytes = support::read_file(path_);
  std::size_t keep = 0;  // bytes of the file that stay: its header and its intact records
  if (bytes.size() >= head.out.size() && bytes.compare(0, head.out.size(), head.out) == 0) {
    Reader r(std::string_view(bytes).substr(head.out.size()), path_.string());
    keep = head.out.size();
    try {
      while (r.remaining() > 0) {
        const std::size_t begin = r.position();
        const auto index = r.get<std::uint64_t>("index");
        const std::string_view record = r.get_bytes("record");
        const auto sum = r.get<std::uint64_t>("checksum");
        const std::string_view covered = std::string_view(bytes).substr(head.out.size() + begin, 16 + record.size());
        if (support::fnv1a64(covered) != sum) break;
        finished_.emplace_back(static_cast<std::size_t>(index), std::string(record));
        keep = head.out.size() + r.position();
      }
    } catch (const InputError&) {
      // A record cut by the kill: dropped.
    }
  }
  if (keep == 0) {
    support::write_file_atomic(path_, head.out);
  } else if (keep < bytes.size()) {
    std::filesystem::resize_file(path_, keep, ec);
    if (ec) throw InputError(path_.string(), "cannot truncate the journal: " + ec.message());
  }
  file_ = std::fopen(path_.string().c_str(), "ab");
  if (!file_) throw InputError(path_.string(), "cannot open the build journal for writing");
}

BuildJournal::~BuildJournal() {
  if (file_) std::fclose(file_);
}

void BuildJournal::append(std::size_t index, const std::string& record) {
  Writer w;
  w.put<std::uint64_t>(index);
  w.put_bytes(record);
  w.put<std::uint64_t>(support::fnv1a64(w.out));
  if (std::fwrite(w.out.data(), 1, w.out.size(), file_) != w.out.size() || std::fflush(file_) != 0 ||
      ::fsync(fileno(file_)) != 0)
    throw InputError(path_.string(), "cannot write the build journal");
}

void BuildJournal::remove() {
  if (file_) std::fclose(file_);
  file_ = nullptr;
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace footlab::planners::discrete
