#include "planners/discrete/swept_format.hpp"

#include <bit>
#include <cstring>
#include <unistd.h>

#include "planners/approx/format.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::discrete {

static_assert(std::endian::native == std::endian::little, "the swept-volume format is written little-endian");

namespace {

struct Writer {
  std::string out;
  template <class T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
  }
  void put_bytes(std::string_view s) {
    put<std::uint64_t>(s.size());
    out += s;
  }
  void put_vector(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) put(v[k]);
  }
};

class Reader {
 public:
  Reader(std::string_view bytes, std::string where) : bytes_(bytes), where_(std::move(where)) {}
  template <class T>
  T get(const char* field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string_view get_bytes(const char* field) {
    const auto n = get<std::uint64_t>(field);
    need(n, field);
    const std::string_view s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  Eigen::Vector3d get_vector(const char* field) {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = get<double>(field);
    return v;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t position() const { return pos_; }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

 private:
  void need(std::uint64_t n, const char* field) const {
    if (n > bytes_.size() - pos_) fail(std::string("truncated in ") + field);
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string where_;
};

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
  w.put_vector(v.box.lo);
  w.put_vector(v.box.hi);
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
  return w.out;
}

SweptVolume deserialise_volume(std::string_view bytes, const std::string& where) {
  Reader r(bytes, where);
  wpg::Placement step;
  step.x = r.get<double>("step");
  step.y = r.get<double>("step");
  step.yaw = r.get<double>("step");
  Box3 box{r.get_vector("box"), r.get_vector("box")};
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
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " unexpected bytes after a volume");
  return SweptVolume{step, box, outside, std::move(a), std::move(mesh), samples, seconds};
}

std::string serialise(const SweptVolumes& v) {
  Writer w;
  w.out.append(kSweptMagic, sizeof kSweptMagic);
  w.put<std::uint32_t>(kSweptFormatVersion);
  const std::size_t size_at = w.out.size();
  w.put<std::uint64_t>(0);  // the file's total size, patched below
  put_header(w, v);
  w.put<std::uint64_t>(v.size());
  for (const SweptVolume& volume : v.volumes_) w.put_bytes(serialise_volume(volume));
  const std::uint64_t total = w.out.size() + 8;
  std::memcpy(w.out.data() + size_at, &total, 8);
  w.put<std::uint64_t>(approx::fnv1a64(w.out));
  return w.out;
}

SweptVolumes deserialise_volumes(std::string_view bytes, const std::string& where) {
  if (bytes.size() < sizeof kSweptMagic || std::memcmp(bytes.data(), kSweptMagic, sizeof kSweptMagic) != 0)
    throw InputError(where, "not a footlab swept-volume file (bad magic number)");
  Reader header(bytes.substr(sizeof kSweptMagic), where);
  const auto version = header.get<std::uint32_t>("version");
  if (version != kSweptFormatVersion)
    throw InputError(where, "format version " + std::to_string(version) + " is not supported (this footlab reads version " +
                                std::to_string(kSweptFormatVersion) + ")");
  const auto declared = header.get<std::uint64_t>("file size");
  if (bytes.size() < declared)
    throw InputError(where, "truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(declared) + " bytes");
  if (bytes.size() > declared)
    throw InputError(where, std::to_string(bytes.size() - declared) + " bytes of unexpected data after the end");
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body.size(), 8);
  if (approx::fnv1a64(body) != stored) throw InputError(where, "checksum mismatch: the file is truncated or corrupted");

  Reader r(body.substr(sizeof kSweptMagic + 4 + 8), where);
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

std::uint64_t build_digest(const robot::Robot& robot, const std::vector<wpg::Placement>& model,
                           const SweptBuildOptions& options) {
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
  for (const auto& s : model) {
    w.put(s.x);
    w.put(s.y);
    w.put(s.yaw);
  }
  return approx::fnv1a64(w.out);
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
        if (approx::fnv1a64(covered) != sum) break;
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
  w.put<std::uint64_t>(approx::fnv1a64(w.out));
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
