#pragma once
// Instances of the 2D discrete jump shortest path problem (§2.4, Fig. 2.8): a point robot on
// Z^2 jumps 1..4 along +x, -x, +y or -y; a jump is allowed iff its start and landing points
// are free (the points in between may be blocked); a lattice point is blocked iff it lies
// inside or on the boundary of one of the polygons. Format: docs/formats-jumpgrid.md.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "reductions/jumpgrid_geometry.hpp"
#include "support/json.hpp"

namespace footlab::reductions {

struct JumpInstance {
  LatticePoint start, goal;
  std::vector<LatticePolygon> polygons;
  std::optional<std::int64_t> ref;              // the reduction's reference jump count (App. D)
  support::Json construction = support::Json(); // how a generator built it (null if none)
};

// Parses and validates (validate_instance) a JSON instance; `where` names its origin.
JumpInstance parse_jump_instance(const support::Json& document, const std::string& where);
JumpInstance read_jump_instance(const std::filesystem::path& path);
// The "path" of a file written by `jumpgrid solve --path` (or any {"path": [[x, y], ...]}).
std::vector<LatticePoint> read_jump_path(const std::filesystem::path& path);

support::Json jump_instance_to_json(const JumpInstance& instance);

// Exact checks, InputError naming the offending field: every polygon simple, polygons pairwise
// disjoint (no shared point), start and goal free.
void validate_instance(const JumpInstance& instance, const std::string& where);

// The point is blocked (inside or on a polygon). Linear in the number of vertices.
bool is_blocked(const JumpInstance& instance, const LatticePoint& p);

// Exact blocked-point queries for many points: polygons sorted by their lowest x, with the
// running maximum of their highest x, so a query tests only polygons whose x-range can hold it.
class ObstacleIndex {
 public:
  explicit ObstacleIndex(const JumpInstance& instance);
  bool blocked(const LatticePoint& p) const;

 private:
  const JumpInstance* instance_;
  std::vector<std::size_t> order_;            // polygon indices by lowest x
  std::vector<std::int64_t> xlo_, max_xhi_;   // per position in order_
};

// The bounding box of start, goal and every vertex.
struct LatticeBox {
  std::int64_t xlo, ylo, xhi, yhi;
};
LatticeBox instance_box(const JumpInstance& instance);

std::size_t vertex_count(const JumpInstance& instance);

}  // namespace footlab::reductions
