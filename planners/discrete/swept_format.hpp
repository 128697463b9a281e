#pragma once
// SWEPT.bin (docs/formats-swept.md): magic, version, size, the build's provenance, one record
// per volume, and an FNV-1a 64 checksum of everything before it. Each record holds the
// transition, its box, and the approximation in the format of planners/approx (its training
// samples left out) and the zero-level mesh.
//
// The build journal (SWEPT.bin.journal) holds the records of the volumes finished so far, each
// with its own checksum, after a digest of the build's inputs: a build killed and started again
// with the same inputs reads the intact records and builds only the others.
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planners/discrete/swept_volume.hpp"

namespace footlab::planners::discrete {

inline constexpr char kSweptMagic[8] = {'F', 'O', 'O', 'T', 'S', 'W', 'P', '\n'};
inline constexpr char kJournalMagic[8] = {'F', 'O', 'O', 'T', 'S', 'W', 'J', '\n'};
// Version 2: every volume ends with the via-point heights of its transition's swings.
inline constexpr std::uint32_t kSweptFormatVersion = 2;

std::string serialise_volume(const SweptVolume& volume);
SweptVolume deserialise_volume(std::string_view bytes, const std::string& where);

std::string serialise(const SweptVolumes& volumes);
SweptVolumes deserialise_volumes(std::string_view bytes, const std::string& where);

// A digest of everything a build's result depends on: robot, transitions, options (not jobs).
std::uint64_t build_digest(const robot::Robot& robot, const TransitionModel& model, const SweptBuildOptions& options);

class BuildJournal {
 public:
  // Opens `path`: keeps its intact records if its digest is `digest`, else starts it afresh.
  BuildJournal(std::filesystem::path path, std::uint64_t digest);
  ~BuildJournal();
  BuildJournal(const BuildJournal&) = delete;
  BuildJournal& operator=(const BuildJournal&) = delete;

  const std::vector<std::pair<std::size_t, std::string>>& finished() const { return finished_; }
  void append(std::size_t index, const std::string& record);  // flushed to disk before returning
  void remove();                                              // closes and deletes the file

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::vector<std::pair<std::size_t, std::string>> finished_;
};

}  // namespace footlab::planners::discrete
