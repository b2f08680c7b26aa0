# Chapter 04: the concept's library target (this folder's files) and the chapter program.
vkt_add_module(render_pass CHAPTER 04 SOURCES render_pass.cpp pass_target.cpp DEPS frames)
vkt_add_chapter(04_render_pass MODULES render_pass)
