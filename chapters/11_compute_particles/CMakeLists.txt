# Chapter 11: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(particles CHAPTER 11 SOURCES emitters.cpp particles.cpp particle_frames.cpp knobs.cpp DEPS pbr LIBS glfw)
vkt_add_chapter(11_compute_particles MODULES particles)
add_dependencies(11_compute_particles spirv assets)
