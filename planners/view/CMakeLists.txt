# The 3D view of a motion (docs/viewer.md): an animated glTF 2.0 binary of the robot's links and
# its scene (written by tinygltf), and a self-contained page that plays it with three.js.
footlab_module(planners_view DEPENDS footlab_planners_scene footlab_planners_wpg footlab_planners_robot footlab_support
               TinyGLTF::TinyGLTF PkgConfig::FCL CGAL::CGAL)
# The viewer page inlines three.js and its glTF loader and orbit controls from Debian's libjs-three.
target_compile_definitions(footlab_planners_view PRIVATE FOOTLAB_THREEJS_DIR="${THREEJS_DIR}")
