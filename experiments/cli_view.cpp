// footlab view: the 3D view of a motion (planners/view, docs/viewer.md): an animated glTF of the
// robot's links and the scene, and a self-contained page that plays it.
#include "experiments/commands.hpp"
#include "planners/scene/plan_on_scene.hpp"
#include "planners/view/walk_view.hpp"
#include "support/error.hpp"

namespace footlab::experiments {

void add_view_commands(CLI::App& root) {
  auto* cmd = root.add_subcommand("view", "3D view of a motion: WALK.html (three.js, self-contained) and/or WALK.glb");
  struct Options {
    std::string traj, env, plan, html, glb, still, robot = planners::robot::default_robot_path().string();
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("traj", o->traj, "TRAJ.csv (or RUN.csv): t, CoM, ZMP, feet, waist_theta, q0..q11")->required();
  cmd->add_option("--env", o->env, "ENV.json: the floor, holes and boxes");
  cmd->add_option("--plan", o->plan, "PLAN.json: its footprints; footprints[0] places a motion written in the "
                                     "frame of the start's support foot");
  cmd->add_option("-o,--output", o->html, "WALK.html to write");
  cmd->add_option("--gltf", o->glb, "WALK.glb to write (glTF 2.0 binary)");
  cmd->add_option("--still", o->still, "STILL.png or .svg: the robot at its highest swing, drawn with Cairo");
  cmd->add_option("--robot", o->robot, "Robot and gait file (YAML): link shapes, kinematics")->capture_default_str();
  cmd->callback([o] {
    namespace pl = planners;
    if (o->html.empty() && o->glb.empty() && o->still.empty())
      throw InputError("--output", "give -o WALK.html, --gltf WALK.glb or --still STILL.png");
    const std::string still_ext = std::filesystem::path(o->still).extension().string();
    if (!o->still.empty() && still_ext != ".png" && still_ext != ".svg") throw InputError("--still", "expected a .png or .svg file");
    if (!o->html.empty() && std::filesystem::path(o->html).extension() != ".html")
      throw InputError("--output", "expected an .html file");
    if (!o->glb.empty() && std::filesystem::path(o->glb).extension() != ".glb")
      throw InputError("--gltf", "expected a .glb file");
    const pl::robot::Robot robot = pl::robot::load_robot(o->robot);
    pl::view::Motion motion = pl::view::read_trajectory_csv(robot, o->traj);
    std::optional<pl::scene::Scene> scene;
    std::optional<pl::scene::Plan> plan;
    if (!o->env.empty()) scene = pl::scene::read_scene(o->env, robot);
    if (!o->plan.empty()) {
      plan = pl::scene::read_plan(o->plan);
      if (scene) pl::scene::check_plan_on_scene(*plan, *scene, o->plan);
    }
    // The start the motion is placed on: the plan's first footprint, else the scene's start.
    if (plan) pl::view::place_on_start(motion, plan->footprints[0], o->traj + " with " + o->plan);
    else if (scene) pl::view::place_on_start(motion, scene->start, o->traj + " with " + o->env);
    pl::view::WalkView view;
    view.scene = scene ? &*scene : nullptr;
    if (plan) view.footprints = plan->footprints;
    view.title = "footlab view: " + std::filesystem::path(o->traj).filename().string();
    pl::view::write_walk_view(o->html, o->glb, robot, motion, view, o->still);
  });
}

}  // namespace footlab::experiments
