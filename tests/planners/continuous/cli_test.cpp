// footlab plan continuous: PLAN.json on the reconstructed room, found false in the closed room,
// one-line errors with exit 2 and no partial output on bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "support/json.hpp"
#include "planners/robot/robot_model.hpp"
#include "tests/cli_runner.hpp"
#include "tests/planners/motion_file.hpp"

namespace footlab::testing {
namespace {

const std::string kExamples = std::string(FOOTLAB_SOURCE_DIR) + "/examples/";

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("footlab-continuous-" + std::to_string(::getpid()) + "-" + name);
}

TEST(PlanContinuousCli, RoomPlanHasTheDiscretePlannersFieldsAndTheContinuousPath) {
  const auto plan = temp("room.json"), traj = temp("room.csv");
  const CliResult r = run_cli("plan continuous " + kExamples + "room.json --planner rrtconnect --time-limit 20 --seed 3 -o " +
                              plan.string() + " --traj " + traj.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json j = support::read_json_file(plan);
  EXPECT_TRUE(j.at("found").get<bool>()) << j.dump();
  for (const char* key : {"planner", "seed", "time_s", "steps", "footprints", "first_support", "continuous_path", "phase_times_s", "range"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.at("footprints").size(), j.at("steps").size() + 1);
  EXPECT_GE(j.at("continuous_path").size(), 2u);
  EXPECT_EQ(j.at("seed").get<std::uint64_t>(), 3u);
  // The motion in the scene's frame (the room's start is turned by 45 degrees, away from the
  // origin): the first sample's support foot on footprints[0]; the legs replay from the file.
  const MotionFile f = read_motion_file(traj);
  const support::Json& first = j.at("footprints").at(0);
  expect_first_support_at(f, first.at("foot") == "left" ? planners::robot::Side::left : planners::robot::Side::right,
                          first.at("x").get<double>(), first.at("y").get<double>(), first.at("theta_deg").get<double>());
  expect_legs_replay(f, planners::robot::default_robot());
  std::filesystem::remove(plan);
  std::filesystem::remove(traj);
}

TEST(PlanContinuousCli, ClosedRoomIsFoundFalse) {
  const CliResult r = run_cli("plan continuous " + kExamples + "room-closed.json --time-limit 1 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json j = support::parse_json(r.out, "stdout");
  EXPECT_FALSE(j.at("found").get<bool>());
  // Found false by the walls around the start, not by a start that holds no valid Φ.
  EXPECT_NE(j.at("ompl_status").get<std::string>(), "Invalid start");
}

TEST(PlanContinuousCli, BadInputIsOneLineAndExit2) {
  const auto out = temp("never.json");
  for (const std::string& args : std::vector<std::string>{"plan continuous " + kExamples + "room.json --planner dijkstra -o " + out.string(),
                                 "plan continuous " + kExamples + "room.json --time-limit -1 -o " + out.string(),
                                 "plan continuous " + kExamples + "room.json --range 0 -o " + out.string(),
                                 "plan continuous /nonexistent/ENV.json -o " + out.string(),
                                 "plan continuous " + kExamples + "walk.json -o " + out.string(),
                                 "plan continuous " + kExamples + "room.json --svg plan.pdf -o " + out.string()}) {
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(r.err.rfind("footlab: error: ", 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

}  // namespace
}  // namespace footlab::testing
