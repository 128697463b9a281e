#include "planners/approx/format.hpp"

#include <cstring>

#include "support/binary.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::approx {

namespace {
using Writer = support::BinaryWriter;
using Reader = support::BinaryReader;
}  // namespace

std::string serialise(const CompiledApproximation& approximation) {
  const ApproximationData& d = approximation.data();
  const std::size_t m = d.box.dimension();
  Writer w;
  const bool components = d.components > 1, leaf_blocks = !d.leaf_blocks.empty();
  w.begin_sealed(kFileMagic, leaf_blocks ? kFormatVersionLeafBlocks : components ? kFormatVersionComponents : kFormatVersion);
  w.put<std::uint32_t>(static_cast<std::uint32_t>(m));
  for (std::size_t i = 0; i < m; ++i) {
    w.put(d.box.lo[i]);
    w.put(d.box.hi[i]);
  }
  w.put<std::uint32_t>(static_cast<std::uint32_t>(d.basis.size()));
  for (const auto& row : d.basis.exponents())
    for (auto e : row) w.put<std::uint8_t>(e);
  if (components) w.put<std::uint32_t>(static_cast<std::uint32_t>(d.components));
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
  if (leaf_blocks) {
    w.put<std::uint64_t>(d.leaf_blocks.size());
    for (std::uint8_t b : d.leaf_blocks) w.put<std::uint8_t>(b);
  }
  w.put_doubles(d.leaves);
  w.put_doubles(d.sample_points);
  w.put_doubles(d.sample_values);
  return w.seal();
}

CompiledApproximation deserialise(std::string_view bytes, const std::string& where) {
  // The version decides the layout; open_sealed checks it (and reports any other) with the rest.
  std::uint32_t version = kFormatVersion;
  if (bytes.size() >= 12 && bytes.substr(0, 8) == std::string_view(kFileMagic, 8)) {
    std::memcpy(&version, bytes.data() + 8, 4);
    if (version != kFormatVersionComponents && version != kFormatVersionLeafBlocks) version = kFormatVersion;
  }
  Reader r(support::open_sealed(bytes, kFileMagic, version, where, "approximation file"), where);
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
  if (version == kFormatVersionComponents || version == kFormatVersionLeafBlocks) {
    const auto T = r.get<std::uint32_t>("components");
    if (T < 2 || T > 64) r.fail("components " + std::to_string(T) + " outside 2..64");
    d.components = T;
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
  if (version == kFormatVersionLeafBlocks) {
    const auto leaves = r.get<std::uint64_t>("leaf blocks");
    if (leaves > r.remaining()) r.fail("truncated in leaf blocks");
    d.leaf_blocks.resize(leaves);
    for (auto& b : d.leaf_blocks) b = r.get<std::uint8_t>("leaf blocks");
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
