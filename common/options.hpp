// The chapter contract's command line (design.md), parsed once for every chapter.
//
// A chapter says which groups of the shared flags it accepts and adds its own flags; anything
// else, a missing value or a malformed one, is a vkt::UsageError (exit code 2, with the usage).
//
// support: safe to skip on a first read.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace vkt {

enum class ValidationMode { Off, On, Strict };

struct Extent2D {
    uint32_t width = 0;
    uint32_t height = 0;
};

// Which of the shared flags a chapter takes. Every chapter takes --help and --validation.
enum FlagGroup : unsigned {
    kDeviceFlags = 1u << 0, // --device
    kRenderFlags = 1u << 1, // --headless --frames --size --output --output-float --timings --dt --warmup --present-mode
    kSceneFlags = 1u << 2,  // --scene --print-plan
    kImageFlags = 1u << 3,  // --size --output only: a chapter that writes one image without a frame loop
};

// A flag of a chapter's own, such as chapter 10's "--msaa".
struct ExtraFlag {
    std::string name;      // with the leading "--"
    std::string valueName; // empty for a switch that takes no value
    std::string help;
    // Its value is a file the chapter writes: no two outputs may name one file, and no output an
    // input. (A flag whose value is a FILE it does not write is an input.)
    bool writesFile = false;
    // For a flag that writes into a folder (its value a DIR): the names of the files it writes
    // there, "*" standing for a number ("mip*.png").
    std::string folderFiles = "";
};

struct ChapterInfo {
    std::string name;    // "02_device"
    std::string summary; // one line for --help
    unsigned groups = 0;
    std::vector<ExtraFlag> extraFlags;
};

struct Options {
    ValidationMode validation = ValidationMode::On;
    std::optional<uint32_t> device;
    bool headless = false; // forced by --headless; windowed chapters also fall back without a display
    std::optional<uint32_t> frames;
    uint32_t warmup = 0; // frames left out of --timings
    std::optional<Extent2D> size;
    std::string output;
    std::string outputFloat;
    std::string timings;
    std::optional<double> dt;
    std::string presentMode = "fifo";
    std::string scene;
    bool printPlan = false;
    bool liveTimings = false; // pass times every frame for a live display (chapter 10's overlay), no file
    bool help = false;
    // The chapter's own flags: name -> value ("" for a switch that was given).
    std::map<std::string, std::string> extra;

    bool has(const std::string& flag) const { return extra.count(flag) != 0; }
    // The value of an extra flag, or fallback when it was not given.
    std::string value(const std::string& flag, const std::string& fallback) const;
    // An extra flag's value as an unsigned integer in [minValue, maxValue]; UsageError otherwise.
    uint32_t uintValue(const std::string& flag, uint32_t fallback, uint32_t minValue, uint32_t maxValue) const;
};

// Parses argv[1..argc). Throws UsageError with a message naming the offending flag.
Options parseOptions(const ChapterInfo& chapter, const std::vector<std::string>& args);

// The usage text of a chapter: its summary and every flag it accepts.
std::string usage(const ChapterInfo& chapter);

// Strict number parsing, shared by the flag parser and chapters ("12x" and "" are errors).
std::optional<uint64_t> parseUnsigned(const std::string& text);
std::optional<double> parseDouble(const std::string& text);

} // namespace vkt
