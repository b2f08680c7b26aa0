# Benchmark programs: built with the project, run by the scripts in this folder.
vkt_add_chapter(depth_sweep SOURCES depth_sweep.cpp MODULES depth)
add_dependencies(depth_sweep spirv)
vkt_add_chapter(bandwidth SOURCES bandwidth.cpp MODULES swapchain shaders particles)
add_dependencies(bandwidth spirv)
vkt_add_chapter(plan_scaling SOURCES plan_scaling.cpp MODULES pbr)
