// The summary of a replanning run crosses between the ranks of `footlab reproduce` as CBOR: every
// field comes back as it left, doubles bit for bit, absent times as absent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "planners/replanning/run_summary.hpp"

namespace footlab::planners::replanning {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

RunSummary roundtrip(const RunSummary& s) {
  const std::vector<std::uint8_t> bytes = support::Json::to_cbor(support::Json(s));
  return support::Json::from_cbor(bytes).get<RunSummary>();
}

TEST(RunSummary, CrossesAsCborUnchanged) {
  RunSummary s;
  s.planned = true;
  s.reached_goal = false;
  s.steps = 23;
  s.duration_s = 0.1 + 0.2;  // not a short decimal
  EventRecord repaired;
  repaired.t = 2.5000000000000004;
  repaired.kind = Event::Kind::add_box;
  repaired.detected_t = std::nextafter(2.51, 3.0);
  repaired.ready_t = 2.6;
  repaired.steps_after_current = 1;
  repaired.repair = "goal";
  repaired.first_step = 4, repaired.replaced_steps = 9, repaired.new_steps = 7;
  repaired.splice_t = 3.1234567890123457;
  repaired.work = {11243, 5, (std::uint64_t{1} << 63) + 1, 25715, 1, std::numeric_limits<double>::denorm_min()};
  EventRecord untouched;  // an event that did not touch the motion: no times, no repair
  untouched.t = 7;
  untouched.kind = Event::Kind::move_goal;
  s.events = {repaired, untouched};
  s.collisions = 0;

  const RunSummary back = roundtrip(s);
  EXPECT_EQ(back.planned, s.planned);
  EXPECT_EQ(back.reached_goal, s.reached_goal);
  EXPECT_EQ(back.steps, s.steps);
  EXPECT_TRUE(same_bits(back.duration_s, s.duration_s));
  EXPECT_EQ(back.collisions, s.collisions);
  ASSERT_EQ(back.events.size(), 2u);
  const EventRecord& r = back.events[0];
  EXPECT_TRUE(same_bits(r.t, repaired.t));
  EXPECT_EQ(r.kind, Event::Kind::add_box);
  ASSERT_TRUE(r.detected_t && r.ready_t && r.steps_after_current);
  EXPECT_TRUE(same_bits(*r.detected_t, *repaired.detected_t));
  EXPECT_TRUE(same_bits(*r.ready_t, 2.6));
  EXPECT_EQ(*r.steps_after_current, 1u);
  EXPECT_EQ(r.repair, "goal");
  EXPECT_EQ(r.first_step, 4u);
  EXPECT_EQ(r.replaced_steps, 9u);
  EXPECT_EQ(r.new_steps, 7u);
  EXPECT_TRUE(same_bits(r.splice_t, repaired.splice_t));
  EXPECT_EQ(r.work.transition_checks, 11243u);
  EXPECT_EQ(r.work.search_checks, 5u);
  EXPECT_EQ(r.work.point_tests, (std::uint64_t{1} << 63) + 1);
  EXPECT_EQ(r.work.motion_samples, 25715u);
  EXPECT_EQ(r.work.setups, 1u);
  EXPECT_TRUE(same_bits(r.work.wall_s, std::numeric_limits<double>::denorm_min()));
  const EventRecord& u = back.events[1];
  EXPECT_EQ(u.kind, Event::Kind::move_goal);
  EXPECT_FALSE(u.detected_t || u.ready_t || u.steps_after_current);
  EXPECT_EQ(u.repair, "");
}

}  // namespace
}  // namespace footlab::planners::replanning
