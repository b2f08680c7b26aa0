// support: safe to skip on a first read. The entry point every chapter shares: flags parsed,
// errors mapped to exit codes (app.hpp).
#include "app.hpp"

#include "address_space.hpp"
#include "error.hpp"
#include "untrusted.hpp"

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>
#include <string>
#include <string_view>
#include <vector>

namespace vkt {

std::string buildDirectory() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw Error("cannot locate the executable (/proc/self/exe) to find its data files");
    return exe.parent_path().parent_path().string();
}

namespace {
volatile std::sig_atomic_t stopSignal = 0;
// Lock-free, so that the handler may read and write them.
std::atomic<uint64_t> framesBegun{0}, recreations{0}, framesAtStop{0}, recreationsAtStop{0};
static_assert(std::atomic<uint64_t>::is_always_lock_free);
extern "C" void onStopSignal(int signal) {
    if (stopSignal == 0) { // the first signal: where the loop stood
        framesAtStop = framesBegun.load();
        recreationsAtStop = recreations.load();
    }
    stopSignal = signal;
}

void installStopHandlers() {
    struct sigaction action = {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) sigaction(signal, &action, nullptr);
    // Past a file-size limit (ulimit -f) a write fails with EFBIG instead of killing the process,
    // so the output's usual error path runs and removes its temporary. Likewise a closed pipe
    // (`| head -1`): a write to it fails with EPIPE, and the run goes on to its clean end instead
    // of dying mid-load by SIGPIPE.
    signal(SIGXFSZ, SIG_IGN);
    signal(SIGPIPE, SIG_IGN);
}

std::atomic<uint32_t> warningCount{0};

// The warnings past kMaxWarnings, counted: said once, before the run's last line.
void sayWarningsNotShown() {
    if (const uint32_t n = warningCount.exchange(0); n > kMaxWarnings)
        std::fprintf(stderr, "warning: %u more warning(s) not shown\n", n - kMaxWarnings);
}

// An error message as one printable line: every control character is escaped, the line break too
// (a name from a file cannot split the message, nor reach the terminal as an escape sequence), and
// a message longer than a screen is cut. Its backslashes are kept: the names in it are quoted
// already.
std::string printableMessage(const char* text) {
    return printable(text, 4000, false);
}
} // namespace

void warn(const std::string& text) {
    throwIfStopRequested();
    if (++warningCount <= kMaxWarnings) std::fprintf(stderr, "warning: %s\n", printableMessage(text.c_str()).c_str());
}

bool stopRequested() {
    return stopSignal != 0;
}

void noteLoopEvent(LoopEvent event) {
    ++(event == LoopEvent::FrameBegun ? framesBegun : recreations);
}

void throwIfStopRequested() {
    if (stopSignal != 0) throw StopRequested();
}

ValidationCounters& validationCounters() {
    static ValidationCounters counters;
    return counters;
}

//> run-chapter
int runChapter(int argc, char** argv, const ChapterInfo& chapter, const std::function<void(const Options&)>& body) {
    Options options;
    try {
        options = parseOptions(chapter, std::vector<std::string>(argv + 1, argv + argc));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: error: %s\n\n%s", chapter.name.c_str(), printableMessage(e.what()).c_str(),
                     usage(chapter).c_str());
        return 2;
    }
    if (options.help) {
        std::fputs(usage(chapter).c_str(), stdout);
        return 0;
    }
    if (const std::string problem = addressSpaceProblem(); !problem.empty()) {
        std::fprintf(stderr, "%s: error: %s\n", chapter.name.c_str(), problem.c_str());
        return 1;
    }
    installStopHandlers();
    try {
        // Whichever way the body ends, the count of warnings it did not show comes first.
        try {
            body(options);
        } catch (...) {
            sayWarningsNotShown();
            throw;
        }
        sayWarningsNotShown();
    } catch (const UsageError& e) { // a chapter flag whose value the chapter itself rejected
        std::fprintf(stderr, "%s: error: %s\n\n%s", chapter.name.c_str(), printableMessage(e.what()).c_str(),
                     usage(chapter).c_str());
        return 2;
    } catch (const StopRequested&) { // a signal during loading: the owners have released everything
        std::fflush(stdout);
        std::fprintf(stderr, "%s: stopped by signal %d before the first frame, after a clean teardown\n",
                     chapter.name.c_str(), int(stopSignal));
        return 128 + int(stopSignal);
    } catch (const std::bad_alloc&) { // the loaders name their file; this is the last resort
        std::fflush(stdout);
        std::fprintf(stderr, "%s: error: out of memory\n", chapter.name.c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fflush(stdout);
        std::fprintf(stderr, "%s: error: %s\n", chapter.name.c_str(), printableMessage(e.what()).c_str());
        return 1;
    } catch (...) { // not ours nor the standard library's: a library's own type, never a crash
        std::fflush(stdout);
        std::fprintf(stderr, "%s: error: an exception of an unknown type\n", chapter.name.c_str());
        return 1;
    }
    const ValidationCounters& counts = validationCounters();
    const uint32_t messages = counts.errors + counts.warnings;
    if (options.validation == ValidationMode::Strict && messages > 0) {
        std::fprintf(stderr, "%s: error: validation reported %u error(s) and %u warning(s) under --validation strict\n",
                     chapter.name.c_str(), counts.errors.load(), counts.warnings.load());
        return 3;
    }
    if (stopSignal != 0) {
        std::fprintf(stderr,
                     "%s: stopped by signal %d after a clean teardown; after the signal %llu frame(s) began and %llu "
                     "swapchain recreation(s) ran\n",
                     chapter.name.c_str(), int(stopSignal),
                     static_cast<unsigned long long>(framesBegun.load() - framesAtStop.load()),
                     static_cast<unsigned long long>(recreations.load() - recreationsAtStop.load()));
        return 128 + int(stopSignal);
    }
    return 0;
}
//< run-chapter

} // namespace vkt
