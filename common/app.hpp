// The one entry point of every chapter: parse the flags, run the chapter, map errors to exit codes.
//
//   0 success, 1 runtime error (one line naming what failed), 2 bad command line (with the usage),
//   3 validation messages were reported under --validation strict.
//
// support: safe to skip on a first read.
#pragma once

#include "options.hpp"

#include <atomic>
#include <cstdint>
#include <functional>

namespace vkt {

// Validation messages seen so far, by severity. The debug messenger (instance.cpp) counts here;
// runChapter reads the counts after the chapter has torn everything down, so messages raised
// while destroying objects count too.
struct ValidationCounters {
    std::atomic<uint32_t> errors{0};
    std::atomic<uint32_t> warnings{0};
    std::atomic<uint32_t> infos{0};
};
ValidationCounters& validationCounters();

// <build>/ for an executable in <build>/bin: where the build put shaders/ and assets/.
std::string buildDirectory();

// True once SIGINT, SIGTERM or SIGHUP arrived. The frame loop then begins no new frame and ends once
// the frames already submitted have finished, teardown runs as usual (validation still judges it),
// the outputs asked for are written from the last frame, and runChapter exits with 128 + the
// signal's number (130 for SIGINT, 143 for SIGTERM).
bool stopRequested();

// What the frame loop did after a stop signal, for the run's last line: each frame it begins and
// each swapchain recreation is noted here, and the signal's handler keeps the counts it found.
enum class LoopEvent { FrameBegun, Recreation };
void noteLoopEvent(LoopEvent event);

// Thrown by throwIfStopRequested() from long loops outside the frame loop (loading files,
// precomputing the environment light), so that a signal is honoured within a fraction of a
// second there too: runChapter lets every owner release its objects on the way out, then exits
// with 128 + the signal's number, as after the frame loop.
class StopRequested : public std::exception {
  public:
    const char* what() const noexcept override { return "stopped by a signal"; }
};
void throwIfStopRequested();

// A warning about the user's input or the machine: "warning: TEXT" on stderr, one line (TEXT made
// printable; the names in it are quoted by the caller). A run prints at most kMaxWarnings; the
// rest are counted, and runChapter says how many at the end. Each looks for a stop first, so a
// file with thousands of problems cannot keep a signal waiting. stdout keeps what a run did.
inline constexpr uint32_t kMaxWarnings = 20;
void warn(const std::string& text);

int runChapter(int argc, char** argv, const ChapterInfo& chapter, const std::function<void(const Options&)>& body);

} // namespace vkt
