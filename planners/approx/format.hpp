#pragma once
// The binary file of a compiled approximation (docs/formats-approx.md): a sealed file of
// support/binary.hpp (magic, version, size, little-endian fields, FNV-1a 64 checksum).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "planners/approx/compiled.hpp"

namespace footlab::planners::approx {

inline constexpr char kFileMagic[8] = {'F', 'O', 'O', 'T', 'A', 'P', 'X', '\n'};
inline constexpr std::uint32_t kFormatVersion = 1;
// Version 2 adds T (u32, after the exponents): leaves of T coefficient blocks whose minimum is
// the value. Written only when T > 1, so that T = 1 files are those of version 1; both read.
inline constexpr std::uint32_t kFormatVersionComponents = 2;
// Version 3: version 2 with leaves of 1..T blocks (the fits that can be a negative minimum in
// the leaf, LeafFunction::drop_positive_blocks): a u64 count and one u8 a leaf (its blocks)
// before the leaves' doubles. Written only when some leaf has fewer than T blocks.
inline constexpr std::uint32_t kFormatVersionLeafBlocks = 3;

std::string serialise(const CompiledApproximation& approximation);
// InputError(where, one line) for a foreign, truncated, corrupted or malformed file.
CompiledApproximation deserialise(std::string_view bytes, const std::string& where);

void save(const CompiledApproximation& approximation, const std::filesystem::path& path);  // atomic
CompiledApproximation load(const std::filesystem::path& path);

}  // namespace footlab::planners::approx
