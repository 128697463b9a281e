#include "planners/replanning/run_files.hpp"

#include <cmath>
#include <numbers>

#include "planners/scene/render.hpp"
#include "planners/view/walk_view.hpp"
#include "planners/wpg/trajectory_io.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"

namespace footlab::planners::replanning {

Eigen::Vector2d to_world(const scene::Footprint& start, const Eigen::Vector2d& p) {
  const double a = start.theta_deg * std::numbers::pi / 180, c = std::cos(a), s = std::sin(a);
  return {start.x + c * p.x() - s * p.y(), start.y + s * p.x() + c * p.y()};
}

namespace {

support::Json footprint_json(const scene::Footprint& f) {
  return {{"foot", robot::to_string(f.foot)}, {"x", f.x}, {"y", f.y}, {"theta_deg", f.theta_deg}};
}

support::Json optional_number(const std::optional<double>& v) { return v ? support::Json(*v) : support::Json(nullptr); }

support::Json work_json(const Work& w, const CostModel& cost) {
  return {{"transition_checks", w.transition_checks}, {"search_checks", w.search_checks},
          {"point_tests", w.point_tests}, {"motion_samples", w.motion_samples}, {"setups", w.setups},
          {"charged_s", cost.seconds(w)}, {"wall_s", w.wall_s}};
}

}  // namespace

support::Json run_json(const Run& run, const Scenario& scenario, const RunOptions& options) {
  support::Json events = support::Json::array();
  for (const EventRecord& r : run.events) {
    support::Json replaced = support::Json::array();
    if (!r.repair.empty() && r.repair != "too late")
      for (std::size_t k = r.first_step; k < r.first_step + r.replaced_steps; ++k) replaced.push_back(k);
    events.push_back({{"t", r.t},
                      {"kind", to_string(r.kind)},
                      {"detected_t", optional_number(r.detected_t)},
                      {"ready_t", optional_number(r.ready_t)},
                      {"steps_after_current", r.steps_after_current ? support::Json(*r.steps_after_current) : support::Json(nullptr)},
                      {"repair", r.repair.empty() ? support::Json(nullptr) : support::Json(r.repair)},
                      {"splice_t", r.repair.empty() || r.repair == "too late" ? support::Json(nullptr) : support::Json(r.splice_t)},
                      {"steps_replaced", replaced},
                      {"new_steps", r.new_steps},
                      {"work", work_json(r.work, options.cost)}});
  }
  support::Json fps = support::Json::array();
  for (const auto& f : run.final_motion.footprints) fps.push_back(footprint_json(f));
  support::Json splices = support::Json::array();
  for (const Splice& s : run.splices) splices.push_back({{"t", s.t}, {"ready_t", s.ready_t}, {"kind", s.kind}});
  const scene::Plan plan = to_plan(run.final_motion, world_after(scenario, scenario.events.size()).goal);
  support::Json steps = support::Json::array();
  for (const auto& s : plan.steps) steps.push_back({s.x, s.y, s.theta_deg});
  return {{"scenario", scenario.scene.name},
          {"clock", options.realtime ? "realtime" : "simulated"},
          {"seed", options.seed},
          {"planned", run.planned},
          {"reached_goal", run.reached_goal},
          {"duration_s", run.duration_s},
          {"samples", run.executed.size()},
          {"first_support", robot::to_string(plan.first_support)},
          {"steps", steps},
          {"footprints", fps},
          {"events", events},
          {"splices", splices},
          {"initial_plan", work_json(run.initial_work, options.cost)},
          {"idle", work_json(run.idle_work, options.cost)},
          {"cost_model", {{"per_check_s", options.cost.per_check_s}, {"per_search_check_s", options.cost.per_search_check_s},
                          {"per_point_test_s", options.cost.per_point_test_s}, {"per_sample_s", options.cost.per_sample_s},
                          {"per_setup_s", options.cost.per_setup_s}}}};
}

void write_run_csv(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                   const Scenario& scenario) {
  // The run is in the frame of the start's support foot (to_world); the file in the scene's.
  const scene::Footprint& start = scenario.scene.start;
  wpg::write_trajectory_csv(path, robot, run.executed, {start.x, start.y, start.theta_deg * std::numbers::pi / 180});
}

void write_run_svg(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                   const Scenario& scenario) {
  const scene::Scene end = scene_of(scenario, world_after(scenario, scenario.events.size()));
  support::Scene figure;
  char title[200];
  std::snprintf(title, sizeof title, "%s - %zu steps executed, %s, %.1f s",
                scenario.scene.name.empty() ? "replanning" : scenario.scene.name.c_str(),
                run.final_motion.steps.size(), run.reached_goal ? "goal reached" : "goal not reached", run.duration_s);
  figure.set_title(title);
  scene::draw_scene(figure, end, robot);
  // The boxes as they were before they moved, dashed grey; then the scene at the end.
  const scene::Scene at_start = scene_of(scenario, world_after(scenario, 0));
  support::Style ghost;
  ghost.stroke = support::Color{0.5, 0.5, 0.5, 1};
  ghost.dashed = true;
  for (const scene::Box& b : at_start.boxes) {
    const auto o = b.outline();
    figure.polygon({{o[0].x(), o[0].y()}, {o[1].x(), o[1].y()}, {o[2].x(), o[2].y()}, {o[3].x(), o[3].y()}}, ghost);
  }
  scene::draw_footprints(figure, run.final_motion.footprints, robot, true);
  std::vector<support::Point2> com;
  for (std::size_t i = 0; i < run.executed.size(); i += 4) {
    const Eigen::Vector2d p = to_world(scenario.scene.start, run.executed[i].state.com);
    com.push_back({p.x(), p.y()});
  }
  support::Style line;
  line.stroke = support::Color{0.1, 0.6, 0.1, 1};
  line.line_width = 1.5;
  figure.polyline(com, line);
  figure.set_view({end.bounds.xmin, end.bounds.ymin}, {end.bounds.xmax, end.bounds.ymax});
  figure.save(path, 900);
}

void write_run_html(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                    const Scenario& scenario, const std::string& view_link) {
  support::Json epochs = support::Json::array();  // boxes and goal after 0, 1, ... events
  for (std::size_t k = 0; k <= scenario.events.size(); ++k) {
    const scene::Scene s = scene_of(scenario, world_after(scenario, k));
    support::Json boxes = support::Json::array();
    for (const scene::Box& b : s.boxes) {
      support::Json outline = support::Json::array();
      for (const auto& p : b.outline()) outline.push_back({p.x(), p.y()});
      boxes.push_back({{"outline", outline}, {"bottom", b.bottom()}, {"top", b.top()}});
    }
    epochs.push_back({{"boxes", boxes}, {"goal", {s.goal.x, s.goal.y, s.goal.radius}}});
  }
  support::Json frames = support::Json::array();
  const scene::Footprint& start = scenario.scene.start;
  auto rounded = [](double v) { return std::round(v * 1e4) / 1e4; };
  for (std::size_t i = 0; i < run.executed.size(); i += 4) {  // every 20 ms
    const wpg::State& s = run.executed[i].state;
    support::Json j{{"t", rounded(run.executed[i].t)}, {"e", run.events_applied[i]}};
    const Eigen::Vector2d c = to_world(start, s.com);
    j["com"] = {rounded(c.x()), rounded(c.y())};
    for (int side = 0; side < 2; ++side) {
      const Eigen::Vector2d p = to_world(start, s.foot[side].head<2>());
      j[side == static_cast<int>(Side::left) ? "lf" : "rf"] = {rounded(p.x()), rounded(p.y()), rounded(s.foot[side].z()),
                                    rounded(s.foot[side].w() + start.theta_deg * std::numbers::pi / 180)};
    }
    frames.push_back(j);
  }
  support::Json holes = support::Json::array();
  for (const auto& h : scenario.scene.holes) {
    support::Json vs = support::Json::array();
    for (const auto& p : h.vertices) vs.push_back({p.x(), p.y()});
    holes.push_back(vs);
  }
  support::Json fps = support::Json::array();
  for (const auto& f : run.final_motion.footprints) fps.push_back({f.x, f.y, f.theta_deg, robot::to_string(f.foot)});
  support::Json events = support::Json::array();
  for (const auto& r : run.events) events.push_back({{"t", r.t}, {"kind", to_string(r.kind)}, {"repair", r.repair}});
  const scene::Bounds& b = scenario.scene.bounds;
  const support::Json data{{"bounds", {b.xmin, b.xmax, b.ymin, b.ymax}},
                           {"holes", holes},
                           {"epochs", epochs},
                           {"frames", frames},
                           {"footprints", fps},
                           {"events", events},
                           {"sole", support::Json::array({robot.legs.foot_length, robot.legs.foot_width})},
                           {"reached", run.reached_goal}};
  std::string html = R"(<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>footlab replan</title>
<style>body{font-family:sans-serif;margin:1em;max-width:960px}svg{border:1px solid #999;background:#fafaf5;width:100%;height:auto}
#bar{width:100%}.hole{fill:#555;fill-opacity:.5}.box{fill:#c84;fill-opacity:.6;stroke:#642;stroke-width:.005}.bar{fill:#c84;fill-opacity:.3;stroke:#642;stroke-width:.005;stroke-dasharray:.03 .015}
.fp{fill:none;stroke-width:.006}.left{stroke:#36c}.right{stroke:#c33}.swing{fill-opacity:.35}.com{fill:#2a2}.path{fill:none;stroke:#2a2;stroke-width:.006}</style></head>
<body><h2>footlab replan: replay seen from above</h2>
)" + (view_link.empty() ? std::string() : "<p><a href=\"" + view_link + "\">3D view of the executed motion</a> (the robot's links, the boxes as they change)</p>\n") + R"(<p>Footprints executed (left blue, right red), the boxes as they are at the time shown (bars above the floor dashed),
the goal (circle), the feet (filled: in the air, with their height), the CoM (green) and its path so far.</p>
<input id="bar" type="range" min="0" value="0"><p id="info"></p>
<svg id="view" xmlns="http://www.w3.org/2000/svg"></svg>
<script>
const D = )" + data.dump() + R"(;
const svg = document.getElementById('view'), bar = document.getElementById('bar'), info = document.getElementById('info');
const [x0, x1, y0, y1] = D.bounds, NS = 'http://www.w3.org/2000/svg';
svg.setAttribute('viewBox', x0 + ' ' + (-y1) + ' ' + (x1 - x0) + ' ' + (y1 - y0));
bar.max = D.frames.length - 1;
function el(name, attrs, parent) { const e = document.createElementNS(NS, name); for (const k in attrs) e.setAttribute(k, attrs[k]); (parent || svg).appendChild(e); return e; }
function pts(p) { return p.map(q => q[0] + ',' + (-q[1])).join(' '); }
function sole(x, y, yaw, cls) {
  const [L, W] = D.sole, c = Math.cos(yaw), s = Math.sin(yaw), p = [];
  for (const [u, v] of [[L/2, W/2], [-L/2, W/2], [-L/2, -W/2], [L/2, -W/2]]) p.push([x + c*u - s*v, y + s*u + c*v]);
  return el('polygon', {points: pts(p), class: cls});
}
function draw(i) {
  while (svg.firstChild) svg.removeChild(svg.firstChild);
  const f = D.frames[i], epoch = D.epochs[f.e];
  el('rect', {x: x0, y: -y1, width: x1 - x0, height: y1 - y0, fill: '#fff', stroke: '#999', 'stroke-width': .005});
  for (const h of D.holes) el('polygon', {points: pts(h), class: 'hole'});
  for (const b of epoch.boxes) el('polygon', {points: pts(b.outline), class: b.bottom > 0.001 ? 'bar' : 'box'});
  const g = epoch.goal; el('circle', {cx: g[0], cy: -g[1], r: g[2], fill: 'none', stroke: '#080', 'stroke-width': .01});
  for (const p of D.footprints) sole(p[0], p[1], p[2] * Math.PI / 180, 'fp ' + p[3]);
  const path = []; for (let k = 0; k <= i; ++k) path.push(D.frames[k].com);
  el('polyline', {points: pts(path), class: 'path'});
  for (const [key, cls] of [['lf', 'left'], ['rf', 'right']]) {
    const q = f[key], s = sole(q[0], q[1], q[3], 'fp ' + cls + (q[2] > 0.001 ? ' swing' : ''));
    if (q[2] > 0.001) s.style.fill = cls == 'left' ? '#36c' : '#c33';
  }
  el('circle', {cx: f.com[0], cy: -f.com[1], r: .02, class: 'com'});
  const z = Math.max(f.lf[2], f.rf[2]);
  let text = 't = ' + f.t.toFixed(2) + ' s, events applied: ' + f.e + ', swing foot height: ' + (100 * z).toFixed(1) + ' cm';
  const past = D.events.filter(e => e.t <= f.t).map(e => e.kind + ' at ' + e.t + ' s' + (e.repair ? ' (' + e.repair + ')' : ''));
  if (past.length) text += '; ' + past.join(', ');
  if (i == D.frames.length - 1) text += D.reached ? '; goal reached' : '; goal not reached';
  info.textContent = text;
}
bar.addEventListener('input', () => draw(+bar.value));
draw(0);
</script></body></html>
)";
  support::write_file_atomic(path, html);
}

std::filesystem::path run_view_path(const std::filesystem::path& html) {
  std::filesystem::path p = html;
  p.replace_extension(".3d.html");
  return p;
}

view::WalkView run_walk_view(const Run& run, const Scenario& scenario) {
  view::WalkView v;
  v.scene = &scenario.scene;
  // The boxes after k events from the first executed sample that has them applied.
  for (std::size_t i = 0; i < run.executed.size(); ++i)
    if (i == 0 || run.events_applied[i] != run.events_applied[i - 1])
      v.epochs.push_back({run.executed[i].t, scene_of(scenario, world_after(scenario, run.events_applied[i]))});
  v.footprints = run.final_motion.footprints;
  v.title = "footlab replan: " + scenario.scene.name;
  return v;
}

void write_run_view(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                    const Scenario& scenario) {
  view::write_walk_view(path, {}, robot, view::motion_of(robot, run.executed, scenario.scene.start),
                        run_walk_view(run, scenario));
}

}  // namespace footlab::planners::replanning
