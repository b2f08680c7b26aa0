# The test harness: what the chapters need to be run and checked headless (the offscreen images,
# GPU pass times, the read-back of a frame, the outputs a run writes), apart from the lessons. Its
# files are tagged "harness: safe to skip on a first read". Chapter 03's frame loop reaches it
# through frame_harness.hpp alone (the module's HOOK), and every program from chapter 03 on links
# it. It builds on chapter 05's memory, which makes its images and buffers.
# VKT_LESSON_ONLY replaces it with no-ops (frame_harness_none.cpp): no timing, no read-back, no
# offscreen images, and a run that ends when its window is closed or a signal arrives.
if(VKT_LESSON_ONLY)
  vkt_add_module(harness CHAPTER 05 SOURCES pass_timer.cpp harness_config.cpp frame_harness_none.cpp DEPS swapchain)
else()
  vkt_add_module(harness CHAPTER 05 SOURCES pass_timer.cpp harness_config.cpp frame_harness.cpp DEPS memory)
endif()
