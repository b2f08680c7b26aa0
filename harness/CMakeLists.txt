# The test harness: what the chapters need to be run and checked headless (GPU pass times, the
# read-back of a frame, the outputs a run writes), apart from the lessons. Its files are tagged
# "harness: safe to skip on a first read"; the frame loop reaches it through frame_harness.hpp.
# It builds on chapter 03's images, memory and barriers, and chapter 03's frame loop builds on it.
# VKT_LESSON_ONLY replaces it with no-ops (frame_harness_none.cpp): no timing, no read-back, no
# offscreen images, and a run that ends when its window is closed or a signal arrives.
if(VKT_LESSON_ONLY)
  vkt_add_module(harness CHAPTER 03 SOURCES pass_timer.cpp frame_harness_none.cpp DEPS swapchain)
else()
  vkt_add_module(harness CHAPTER 03 SOURCES pass_timer.cpp frame_harness.cpp offscreen.cpp DEPS swapchain)
endif()
