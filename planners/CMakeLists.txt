# The planners of Ch. 3-6, one library per sub-folder.
add_subdirectory(robot)
add_subdirectory(wpg)
add_subdirectory(approx)
add_subdirectory(preview)
add_subdirectory(feasibility)
add_subdirectory(scene)
add_subdirectory(discrete)
add_subdirectory(continuous)
