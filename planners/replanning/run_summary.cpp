#include "planners/replanning/run_summary.hpp"

namespace footlab::planners::replanning {

// Every count and the measured time, as named fields.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Work, transition_checks, search_checks, point_tests, motion_samples, setups, wall_s)

namespace {

support::Json optional_number(const std::optional<double>& v) { return v ? support::Json(*v) : support::Json(nullptr); }
std::optional<double> read_optional(const support::Json& j) {
  return j.is_null() ? std::nullopt : std::optional<double>(j.get<double>());
}

support::Json event_json(const EventRecord& r) {
  return {{"t", r.t},
          {"kind", static_cast<int>(r.kind)},
          {"detected_t", optional_number(r.detected_t)},
          {"ready_t", optional_number(r.ready_t)},
          {"steps_after_current", r.steps_after_current ? support::Json(*r.steps_after_current) : support::Json(nullptr)},
          {"repair", r.repair},
          {"first_step", r.first_step},
          {"replaced_steps", r.replaced_steps},
          {"new_steps", r.new_steps},
          {"splice_t", r.splice_t},
          {"work", r.work}};
}

EventRecord event_from_json(const support::Json& j) {
  EventRecord r;
  r.t = j.at("t").get<double>();
  r.kind = static_cast<Event::Kind>(j.at("kind").get<int>());
  r.detected_t = read_optional(j.at("detected_t"));
  r.ready_t = read_optional(j.at("ready_t"));
  if (const support::Json& k = j.at("steps_after_current"); !k.is_null()) r.steps_after_current = k.get<std::size_t>();
  r.repair = j.at("repair").get<std::string>();
  r.first_step = j.at("first_step").get<std::size_t>();
  r.replaced_steps = j.at("replaced_steps").get<std::size_t>();
  r.new_steps = j.at("new_steps").get<std::size_t>();
  r.splice_t = j.at("splice_t").get<double>();
  r.work = j.at("work").get<Work>();
  return r;
}

}  // namespace

RunSummary summarize(const Run& run, std::size_t collisions) {
  return {run.planned, run.reached_goal, run.final_motion.steps.size(), run.duration_s, run.events, collisions};
}

void to_json(support::Json& json, const RunSummary& s) {
  support::Json events = support::Json::array();
  for (const EventRecord& r : s.events) events.push_back(event_json(r));
  json = {{"planned", s.planned}, {"reached_goal", s.reached_goal}, {"steps", s.steps},
          {"duration_s", s.duration_s}, {"events", events}, {"collisions", s.collisions}};
}

void from_json(const support::Json& json, RunSummary& s) {
  s.planned = json.at("planned").get<bool>();
  s.reached_goal = json.at("reached_goal").get<bool>();
  s.steps = json.at("steps").get<std::size_t>();
  s.duration_s = json.at("duration_s").get<double>();
  s.events.clear();
  for (const support::Json& e : json.at("events")) s.events.push_back(event_from_json(e));
  s.collisions = json.at("collisions").get<std::size_t>();
}

}  // namespace footlab::planners::replanning
