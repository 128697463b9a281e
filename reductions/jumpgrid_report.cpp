#include "reductions/jumpgrid_report.hpp"

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

support::Json points_json(const std::vector<LatticePoint>& path) {
  support::Json out = support::Json::array();
  for (const auto& p : path) out.push_back(support::Json::array({p.x, p.y}));
  return out;
}

}  // namespace

JumpSolver parse_jump_solver(const std::string& name) {
  if (name == "bitset") return JumpSolver::bitset;
  if (name == "queue") return JumpSolver::queue;
  throw InputError("--solver", "expected bitset or queue, found \"" + name + "\"");
}

support::Json solve_jump_report(const JumpInstance& instance, const std::string& solver, const std::string& where,
                                std::uint64_t max_cells) {
  const JumpSolution s = solve_instance(instance, parse_jump_solver(solver), where, max_cells);
  if (s.jumps) {
    const auto error = path_error(instance, s.path);
    ensure(!error && std::int64_t(s.path.size()) - 1 == *s.jumps,
           [&] { return "jumpgrid solve: path failed its check: " + error.value_or("wrong length"); });
  }
  const double seconds = s.stats.raster_seconds + s.stats.search_seconds;
  support::Json doc = {{"solver", solver},
                       {"jumps", s.jumps ? support::Json(*s.jumps) : support::Json()},
                       {"path", points_json(s.path)},
                       {"path_checked", s.jumps.has_value()},
                       {"stats",
                        {{"cells", s.stats.cells},
                         {"visited", s.stats.visited},
                         {"layers", s.stats.layers},
                         {"point_updates", s.stats.updates},
                         {"memory_bytes", s.stats.memory_bytes},
                         {"raster_seconds", s.stats.raster_seconds},
                         {"search_seconds", s.stats.search_seconds},
                         {"cells_per_second", seconds > 0 ? double(s.stats.cells) / seconds : 0.0}}}};
  if (instance.ref) doc["ref"] = *instance.ref;
  return doc;
}

support::Json jumpgrid_reduction_summary(const Cnf3& formula, const JumpInstance& instance) {
  const std::uint64_t cells = box_cells(instance);
  return {{"variables", formula.variables},
          {"clauses", formula.clauses.size()},
          {"polygons", instance.polygons.size()},
          {"vertices", vertex_count(instance)},
          {"ref", *instance.ref},
          {"box_cells", cells == UINT64_MAX ? support::Json(box_cells_text(instance)) : support::Json(cells)}};
}

}  // namespace footlab::reductions
