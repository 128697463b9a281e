# One GoogleTest binary per module folder, mirroring the source layout.
footlab_test_suite(support DEPENDS footlab_support)
footlab_test_suite(experiments DEPENDS footlab_experiments PkgConfig::LIBXML2)
footlab_test_suite(bounds DEPENDS footlab_bounds)
footlab_test_suite(planners/approx DEPENDS footlab_planners_approx PkgConfig::IPOPT)
footlab_test_suite(automata DEPENDS footlab_automata)
footlab_test_suite(reductions DEPENDS footlab_reductions)
footlab_test_suite(geometry DEPENDS footlab_geometry)
footlab_test_suite(planners/robot DEPENDS footlab_planners_robot)
footlab_test_suite(planners/wpg DEPENDS footlab_planners_wpg)
# The frozen sampling and f_sigma of commit 068dd43 (bench/planners/wpg/baseline), the reference
# the current ones must equal.
target_sources(test_planners_wpg PRIVATE ${PROJECT_SOURCE_DIR}/bench/planners/wpg/baseline/wpg_baseline.cpp)
footlab_test_suite(planners/preview DEPENDS footlab_planners_preview)
footlab_test_suite(planners/feasibility DEPENDS footlab_planners_feasibility)
footlab_test_suite(planners/scene DEPENDS footlab_planners_scene)
footlab_test_suite(planners/discrete DEPENDS footlab_planners_discrete)
footlab_test_suite(planners/continuous DEPENDS footlab_planners_continuous)
footlab_test_suite(planners/replanning DEPENDS footlab_planners_replanning)
footlab_test_suite(planners/simulation DEPENDS footlab_planners_simulation)
footlab_test_suite(planners/view DEPENDS footlab_planners_view)
footlab_test_suite(planners/compare DEPENDS footlab_planners_compare PkgConfig::SQLITE3)

# Every command of the README's tour runs, with the binary where the README says it is
# (<build folder>/footlab).
add_test(NAME readme_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(readme_examples PROPERTIES TIMEOUT 600)

# The report in a real browser (headless Chromium): images, links, no overflow at 800 px.
add_test(NAME report_in_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_browser_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(report_in_browser PROPERTIES TIMEOUT 600)
# The 3D viewer page in a real browser with software WebGL: loads, draws, the slider moves the robot.
add_test(NAME viewer_in_browser COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_browser_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(viewer_in_browser PROPERTIES TIMEOUT 300)

# One fuzz target per input format; CTest replays each corpus (fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
