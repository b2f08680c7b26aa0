# Benchmark programs: built with the project, run by the scripts in this folder.
vkt_add_chapter(depth_sweep SOURCES depth_sweep.cpp MODULES depth)
add_dependencies(depth_sweep spirv)
