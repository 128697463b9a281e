#pragma once
// WALK.html: one self-contained page (no network) that plays a walk's glTF with three.js r111
// (Debian's libjs-three, inlined with its GLTFLoader and OrbitControls): play/pause, a time
// slider, the speed, an orbit camera, and an inset side view that follows the swing foot
// (docs/viewer.md). The page's address may hold `#t=SECONDS` (start paused there) and `side=0`
// (no inset), e.g. WALK.html#t=12.5&side=0.
#include <filesystem>
#include <string>

namespace footlab::planners::view {

// The page around the GLB bytes; `title` heads it, `caption` says what is shown.
std::string viewer_page(const std::string& glb, const std::string& title, const std::string& caption);
void write_viewer_page(const std::filesystem::path& path, const std::string& glb, const std::string& title,
                       const std::string& caption);  // atomic

}  // namespace footlab::planners::view
