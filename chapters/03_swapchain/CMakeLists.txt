# Chapter 03: the concept's library targets (this folder's files) and the chapter program. The
# window, swapchain and barriers come first; the frame loop builds on them, and reaches the test
# harness (harness/) through its hook header only: the programs link the harness.
vkt_add_module(swapchain CHAPTER 03 SOURCES window.cpp swapchain.cpp barriers.cpp DEPS device window)
vkt_add_module(frames CHAPTER 03 SOURCES frames.cpp setup.cpp render_app.cpp DEPS swapchain HOOK)
vkt_add_chapter(03_swapchain MODULES frames)
