# The test harness: what the chapters need to be run and checked headless (GPU pass times, the
# read-back of a frame, the outputs a run writes), apart from the lessons. Its files are tagged
# "harness: safe to skip on a first read"; the frame loop reaches it through frame_harness.hpp.
# It builds on chapter 03's images, memory and barriers, and chapter 03's frame loop builds on it.
vkt_add_module(harness CHAPTER 03 SOURCES pass_timer.cpp frame_harness.cpp offscreen.cpp DEPS swapchain)
