#include "reductions/jumpgrid_instance.hpp"

#include <algorithm>
#include <limits>

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

std::int64_t read_coordinate(const support::JsonField& field) {
  if (field.json().is_number_float())
    field.fail("expected a 64-bit integer coordinate, found a non-integer or out-of-range number");
  const std::int64_t v = field.as_int64();
  if (v <= -kCoordinateLimit || v >= kCoordinateLimit)
    field.fail("coordinate " + std::to_string(v) + " is outside (-(2^63 - 1), 2^63 - 1): the solver needs one unit of margin");
  return v;
}

LatticePoint read_point(const support::JsonField& field) {
  if (field.expect_array(2) != 2) field.fail("expected a point [x, y]");
  return {read_coordinate(field[0]), read_coordinate(field[1])};
}

support::Json point_json(const LatticePoint& p) { return support::Json::array({p.x, p.y}); }

std::string polygon_where(const std::string& where, std::size_t i) {
  return where + ": polygons[" + std::to_string(i) + "]";
}

}  // namespace

JumpInstance parse_jump_instance(const support::Json& document, const std::string& where) {
  const support::JsonField root(document, where);
  root.expect_keys({"start", "goal", "polygons", "ref", "construction"});
  JumpInstance instance;
  instance.start = read_point(root["start"]);
  instance.goal = read_point(root["goal"]);
  const support::JsonField polygons = root["polygons"];
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    const support::JsonField polygon = polygons[i];
    LatticePolygon vertices;
    for (std::size_t j = 0; j < polygon.expect_array(3); ++j) vertices.push_back(read_point(polygon[j]));
    instance.polygons.push_back(std::move(vertices));
  }
  if (auto ref = root.find("ref")) {
    instance.ref = ref->as_int64();
    if (*instance.ref < 0) ref->fail("ref must be a non-negative jump count");
  }
  if (auto construction = root.find("construction")) instance.construction = construction->json();
  validate_instance(instance, where);
  return instance;
}

JumpInstance read_jump_instance(const std::filesystem::path& path) {
  return parse_jump_instance(support::read_json_file(path), path.string());
}

std::vector<LatticePoint> read_jump_path(const std::filesystem::path& file) {
  const support::Json doc = support::read_json_file(file);
  const support::JsonField path = support::JsonField(doc, file.string())["path"];
  std::vector<LatticePoint> points;
  for (std::size_t i = 0; i < path.expect_array(); ++i) {
    const support::JsonField p = path[i];
    if (p.expect_array(2) != 2) p.fail("expected a point [x, y]");
    points.push_back({p[0].as_int64(), p[1].as_int64()});
  }
  return points;
}

support::Json jump_instance_to_json(const JumpInstance& instance) {
  support::Json polygons = support::Json::array();
  for (const auto& polygon : instance.polygons) {
    support::Json vertices = support::Json::array();
    for (const auto& v : polygon) vertices.push_back(point_json(v));
    polygons.push_back(std::move(vertices));
  }
  support::Json out = {{"start", point_json(instance.start)}, {"goal", point_json(instance.goal)}, {"polygons", polygons}};
  if (instance.ref) out["ref"] = *instance.ref;
  if (!instance.construction.is_null()) out["construction"] = instance.construction;
  return out;
}

void validate_instance(const JumpInstance& instance, const std::string& where) {
  for (std::size_t i = 0; i < instance.polygons.size(); ++i)
    if (!is_simple_polygon(instance.polygons[i]))
      throw InputError(polygon_where(where, i),
                       "not a simple polygon (fewer than 3 distinct vertices, zero area, or edges that touch)");
  const auto pairs = intersecting_polygon_pairs(instance.polygons, 1);
  if (!pairs.empty())
    throw InputError(polygon_where(where, pairs[0].second),
                     "shares a point with polygons[" + std::to_string(pairs[0].first) +
                         "]; obstacles must be pairwise disjoint, touching included");
  for (std::size_t i = 0; i < instance.polygons.size(); ++i) {
    if (in_closed_polygon(instance.start, instance.polygons[i]))
      throw InputError(where + ": start", "lies inside or on polygons[" + std::to_string(i) + "]");
    if (in_closed_polygon(instance.goal, instance.polygons[i]))
      throw InputError(where + ": goal", "lies inside or on polygons[" + std::to_string(i) + "]");
  }
}

bool is_blocked(const JumpInstance& instance, const LatticePoint& p) {
  return std::any_of(instance.polygons.begin(), instance.polygons.end(),
                     [&](const LatticePolygon& polygon) { return in_closed_polygon(p, polygon); });
}

ObstacleIndex::ObstacleIndex(const JumpInstance& instance) : instance_(&instance) {
  const std::size_t n = instance.polygons.size();
  std::vector<std::pair<std::int64_t, std::int64_t>> range(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto [lo, hi] = std::minmax_element(instance.polygons[i].begin(), instance.polygons[i].end(),
                                        [](const LatticePoint& a, const LatticePoint& b) { return a.x < b.x; });
    range[i] = {lo->x, hi->x};
  }
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[i] = i;
  std::sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) { return range[a].first < range[b].first; });
  std::int64_t running = std::numeric_limits<std::int64_t>::min();
  for (std::size_t i : order_) {
    xlo_.push_back(range[i].first);
    running = std::max(running, range[i].second);
    max_xhi_.push_back(running);
  }
}

bool ObstacleIndex::blocked(const LatticePoint& p) const {
  // Positions [0, end) have xlo <= p.x; walking down, stop once no earlier polygon reaches p.x.
  std::size_t end = std::size_t(std::upper_bound(xlo_.begin(), xlo_.end(), p.x) - xlo_.begin());
  while (end > 0 && max_xhi_[end - 1] >= p.x) {
    --end;
    if (in_closed_polygon(p, instance_->polygons[order_[end]])) return true;
  }
  return false;
}

LatticeBox instance_box(const JumpInstance& instance) {
  LatticeBox b{std::min(instance.start.x, instance.goal.x), std::min(instance.start.y, instance.goal.y),
               std::max(instance.start.x, instance.goal.x), std::max(instance.start.y, instance.goal.y)};
  for (const auto& polygon : instance.polygons)
    for (const auto& v : polygon) {
      b.xlo = std::min(b.xlo, v.x), b.xhi = std::max(b.xhi, v.x);
      b.ylo = std::min(b.ylo, v.y), b.yhi = std::max(b.yhi, v.y);
    }
  return b;
}

std::size_t vertex_count(const JumpInstance& instance) {
  std::size_t n = 0;
  for (const auto& polygon : instance.polygons) n += polygon.size();
  return n;
}

}  // namespace footlab::reductions
