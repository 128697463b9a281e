#include "planners/view/walk_view.hpp"

#include "planners/view/gltf.hpp"
#include "planners/view/page.hpp"
#include "planners/view/still.hpp"
#include "support/files.hpp"

namespace footlab::planners::view {

namespace {

std::string default_caption(const Motion& motion, const WalkView& view) {
  char text[160];
  std::snprintf(text, sizeof text, "%zu samples over %.2f s. ", motion.size(), motion.t.back() - motion.t.front());
  std::string caption = text;
  caption += "Links: the robot file's collision shapes posed by the collision checker's forward kinematics "
             "(left leg blue, right red). CoM trace green, ZMP orange";
  if (!view.footprints.empty()) caption += ", the plan's footprints left blue and right red";
  if (view.scene) caption += ", boxes the darker the higher, holes dark grey";
  return caption + ". Drag to orbit, wheel to zoom.";
}

void write_files(const std::filesystem::path& html, const std::filesystem::path& glb, const std::filesystem::path& still,
                 const robot::Robot& robot, const Motion& motion, const SceneModel& model, const WalkView& view) {
  const std::string bytes = glb_bytes(walk_gltf(robot, motion, model));
  const std::string caption = view.caption.empty() ? default_caption(motion, view) : view.caption;
  const std::string page = html.empty() ? std::string() : viewer_page(bytes, view.title, caption);
  if (!still.empty()) render_still(still, robot, motion, model, highest_swing_sample(robot, motion), view.title);
  if (!glb.empty()) support::write_file_atomic(glb, bytes);
  if (!html.empty()) support::write_file_atomic(html, page);
}

}  // namespace

void write_walk_view(const std::filesystem::path& html, const std::filesystem::path& glb, const robot::Robot& robot,
                     const Motion& motion, const WalkView& view, const std::filesystem::path& still) {
  write_files(html, glb, still, robot, motion, scene_model(robot, view.scene, view.footprints, motion, view.epochs), view);
}

std::vector<std::string> walk_view_artifacts(const support::ClaimContext& ctx, const std::string& stem,
                                             const robot::Robot& robot, const Motion& motion, const WalkView& view) {
  write_walk_view(ctx.artifact(stem + ".html"), {}, robot, thinned(motion, 0.02), view, ctx.artifact(stem + ".png"));
  return {stem + ".png", stem + ".html"};
}

}  // namespace footlab::planners::view
