#include "planners/approx/format.hpp"

#include <bit>
#include <cstring>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::approx {

static_assert(std::endian::native == std::endian::little, "the approximation format is written little-endian");

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {

class Writer {
 public:
  template <class T>
  void put(T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
    out += s;
  }
  void put_doubles(const std::vector<double>& v) {
    put<std::uint64_t>(v.size());
    for (double d : v) put(d);
  }
  std::string out;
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
  std::string get_string(const char* field) {
    const auto n = get<std::uint32_t>(field);
    need(n, field);
    std::string s(bytes_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  std::vector<double> get_doubles(const char* field) {
    const auto n = get<std::uint64_t>(field);
    if (n > (bytes_.size() - pos_) / sizeof(double)) fail(std::string("truncated in ") + field);
    std::vector<double> v(n);
    for (auto& d : v) d = get<double>(field);
    return v;
  }
  std::size_t remaining() const { return bytes_.size() - pos_; }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_, what); }

 private:
  void need(std::size_t n, const char* field) const {
    if (n > bytes_.size() - pos_) fail(std::string("truncated in ") + field);
  }
  std::string_view bytes_;
  std::size_t pos_ = 0;
  std::string where_;
};

}  // namespace

std::string serialise(const CompiledApproximation& approximation) {
  const ApproximationData& d = approximation.data();
  const std::size_t m = d.box.dimension();
  Writer w;
  w.out.append(kFileMagic, sizeof kFileMagic);
  w.put<std::uint32_t>(kFormatVersion);
  const std::size_t size_at = w.out.size();
  w.put<std::uint64_t>(0);  // the file's total size, patched below
  w.put<std::uint32_t>(static_cast<std::uint32_t>(m));
  for (std::size_t i = 0; i < m; ++i) {
    w.put(d.box.lo[i]);
    w.put(d.box.hi[i]);
  }
  w.put<std::uint32_t>(static_cast<std::uint32_t>(d.basis.size()));
  for (const auto& row : d.basis.exponents())
    for (auto e : row) w.put<std::uint8_t>(e);
  const Provenance& p = d.provenance;
  w.put<std::uint64_t>(p.seed);
  w.put_string(p.function);
  w.put_string(p.variant);
  w.put<std::uint64_t>(p.samples_per_visit);
  w.put<std::uint64_t>(p.max_samples_per_fit);
  w.put(p.frontier_probability);
  w.put(p.positive_probability);
  w.put<std::uint64_t>(p.iterations);
  w.put<std::uint64_t>(d.nodes.size());
  for (const FlatNode& n : d.nodes) {
    w.put(n.split);
    w.put(n.dim);
    w.put(n.child);
  }
  w.put_doubles(d.leaves);
  w.put_doubles(d.sample_points);
  w.put_doubles(d.sample_values);
  const std::uint64_t total = w.out.size() + 8;
  std::memcpy(w.out.data() + size_at, &total, 8);
  w.put<std::uint64_t>(fnv1a64(w.out));
  return w.out;
}

CompiledApproximation deserialise(std::string_view bytes, const std::string& where) {
  if (bytes.size() < sizeof kFileMagic || std::memcmp(bytes.data(), kFileMagic, sizeof kFileMagic) != 0)
    throw InputError(where, "not a footlab approximation file (bad magic number)");
  Reader header(bytes.substr(sizeof kFileMagic), where);
  const auto version = header.get<std::uint32_t>("version");
  if (version != kFormatVersion)
    throw InputError(where, "format version " + std::to_string(version) + " is not supported (this footlab reads version " +
                                std::to_string(kFormatVersion) + ")");
  const auto declared = header.get<std::uint64_t>("file size");
  if (bytes.size() < declared)
    throw InputError(where, "truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(declared) + " bytes");
  if (bytes.size() > declared)
    throw InputError(where, std::to_string(bytes.size() - declared) + " bytes of unexpected data after the end");
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body.size(), 8);
  if (fnv1a64(body) != stored) throw InputError(where, "checksum mismatch: the file is truncated or corrupted");

  Reader r(body.substr(sizeof kFileMagic + 4 + 8), where);
  ApproximationData d;
  const auto m = r.get<std::uint32_t>("dimension");
  if (m < 1 || m > 32) r.fail("dimension " + std::to_string(m) + " outside 1..32");
  for (std::uint32_t i = 0; i < m; ++i) {
    d.box.lo.push_back(r.get<double>("box"));
    d.box.hi.push_back(r.get<double>("box"));
  }
  const auto K = r.get<std::uint32_t>("basis size");
  if (K < 1 || K > 1024) r.fail("basis size " + std::to_string(K) + " outside 1..1024");
  std::vector<std::vector<std::uint8_t>> exps(K, std::vector<std::uint8_t>(m));
  for (auto& row : exps)
    for (auto& e : row) e = r.get<std::uint8_t>("basis");
  try {
    d.basis = Basis(m, std::move(exps));
  } catch (const InputError& e) {
    r.fail(e.what());
  }
  Provenance& p = d.provenance;
  p.seed = r.get<std::uint64_t>("seed");
  p.function = r.get_string("function");
  p.variant = r.get_string("variant");
  p.samples_per_visit = r.get<std::uint64_t>("N");
  p.max_samples_per_fit = r.get<std::uint64_t>("N_max");
  p.frontier_probability = r.get<double>("frontier probability");
  p.positive_probability = r.get<double>("positive probability");
  p.iterations = r.get<std::uint64_t>("iterations");
  const auto count = r.get<std::uint64_t>("node count");
  if (count > r.remaining() / 16) r.fail("truncated in nodes");
  d.nodes.resize(count);
  for (auto& n : d.nodes) {
    n.split = r.get<double>("nodes");
    n.dim = r.get<std::int32_t>("nodes");
    n.child = r.get<std::int32_t>("nodes");
  }
  d.leaves = r.get_doubles("leaves");
  d.sample_points = r.get_doubles("sample points");
  d.sample_values = r.get_doubles("sample values");
  if (r.remaining() != 0) r.fail(std::to_string(r.remaining()) + " unexpected bytes before the checksum");
  return CompiledApproximation(std::move(d), where);
}

void save(const CompiledApproximation& approximation, const std::filesystem::path& path) {
  support::write_file_atomic(path, serialise(approximation));
}

CompiledApproximation load(const std::filesystem::path& path) {
  return deserialise(support::read_file(path), path.string());
}

}  // namespace footlab::planners::approx
