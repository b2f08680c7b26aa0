// support: safe to skip on a first read. The command line of the chapter contract (options.hpp).
#include "options.hpp"

#include "error.hpp"
#include "outputs.hpp"
#include "untrusted.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace vkt {

namespace {

struct SharedFlag {
    const char* name;
    const char* valueName; // nullptr: a switch
    unsigned group;        // 0: every chapter
    const char* help;
};

constexpr SharedFlag kSharedFlags[] = {
    {"--help", nullptr, 0, "print this text and exit"},
    {"--validation", "off|on|strict", 0,
     "Khronos validation with synchronization validation (default on); strict: any message exits 3"},
    {"--device", "INDEX", kDeviceFlags, "use physical device INDEX (default: the best score)"},
    {"--headless", nullptr, kRenderFlags, "render offscreen, no window (default without a display)"},
    {"--frames", "N", kRenderFlags, "render N frames, then exit (windowed: until closed; headless: 1)"},
    {"--size", "WxH", kRenderFlags | kImageFlags, "framebuffer size in pixels"},
    {"--output", "FILE.png", kRenderFlags | kImageFlags, "write the last frame as 8-bit sRGB PNG"},
    {"--output-float", "FILE.pfm", kRenderFlags, "write the last frame's linear colour as float32 PFM"},
    {"--timings", "FILE.json", kRenderFlags, "write GPU pass times and CPU frame times"},
    {"--dt", "SECONDS", kRenderFlags, "fixed time step per frame (deterministic animation)"},
    {"--warmup", "N", kRenderFlags, "leave the first N frames out of --timings (caches, clocks, first-use costs)"},
    {"--present-mode", "fifo|mailbox|immediate", kRenderFlags,
     "how a window's frames reach the screen (default fifo: every device has it, and it never tears)"},
    {"--scene", "FILE.json", kSceneFlags, "scene file to render"},
    {"--print-plan", nullptr, kSceneFlags, "print which effects are compiled in and why"},
};

const SharedFlag* findShared(const ChapterInfo& chapter, const std::string& name) {
    for (const SharedFlag& flag : kSharedFlags)
        if (name == flag.name && (flag.group == 0 || (chapter.groups & flag.group) != 0)) return &flag;
    return nullptr;
}

const ExtraFlag* findExtra(const ChapterInfo& chapter, const std::string& name) {
    for (const ExtraFlag& flag : chapter.extraFlags)
        if (flag.name == name) return &flag;
    return nullptr;
}

uint32_t parseCount(const std::string& flag, const std::string& text, uint32_t minValue, uint32_t maxValue) {
    const auto v = parseUnsigned(text);
    if (!v || *v < minValue || *v > maxValue)
        throw UsageError(flag + " expects an integer in [" + std::to_string(minValue) + ", " +
                         std::to_string(maxValue) + "], got " + quote(text, 120, '\''));
    return static_cast<uint32_t>(*v);
}

// The file's name says what it holds: PNG bytes under a .jpg name would mislead every viewer.
std::string checkExtension(const std::string& flag, const std::string& path, const std::string& extension) {
    std::string tail = path.size() >= extension.size() ? path.substr(path.size() - extension.size()) : "";
    for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (tail != extension) throw UsageError(flag + " writes " + extension + " files; got " + quote(path, 300, '\''));
    return path;
}

Extent2D parseSize(const std::string& text) {
    const auto x = text.find('x');
    if (x != std::string::npos) {
        const auto w = parseUnsigned(text.substr(0, x));
        const auto h = parseUnsigned(text.substr(x + 1));
        constexpr uint64_t kMax = 16384;
        if (w && h && *w >= 1 && *h >= 1 && *w <= kMax && *h <= kMax)
            return {static_cast<uint32_t>(*w), static_cast<uint32_t>(*h)};
    }
    throw UsageError("--size expects WxH with 1 <= W, H <= 16384 (for example 800x600), got " + quote(text, 120, '\''));
}

} // namespace

std::optional<uint64_t> parseUnsigned(const std::string& text) {
    uint64_t value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end) return std::nullopt;
    return value;
}

std::optional<double> parseDouble(const std::string& text) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::string Options::value(const std::string& flag, const std::string& fallback) const {
    const auto it = extra.find(flag);
    return it == extra.end() ? fallback : it->second;
}

uint32_t Options::uintValue(const std::string& flag, uint32_t fallback, uint32_t minValue, uint32_t maxValue) const {
    const auto it = extra.find(flag);
    return it == extra.end() ? fallback : parseCount(flag, it->second, minValue, maxValue);
}

//> parse-options
Options parseOptions(const ChapterInfo& chapter, const std::vector<std::string>& args) {
    Options o;
    for (size_t i = 0; i < args.size(); ++i) {
        std::string name = args[i];
        std::optional<std::string> inlineValue; // --flag=value
        if (const auto eq = name.find('='); name.rfind("--", 0) == 0 && eq != std::string::npos) {
            inlineValue = name.substr(eq + 1);
            name.resize(eq);
        }
        const SharedFlag* shared = findShared(chapter, name);
        const ExtraFlag* extra = shared ? nullptr : findExtra(chapter, name);
        if (!shared && !extra) throw UsageError("unknown option " + quote(args[i], 120, '\''));
        const bool takesValue = shared ? shared->valueName != nullptr : !extra->valueName.empty();

        std::string value;
        if (takesValue) {
            if (inlineValue)
                value = *inlineValue;
            else if (i + 1 < args.size())
                value = args[++i];
            else
                throw UsageError(name + " needs a value");
        } else if (inlineValue) {
            throw UsageError(name + " takes no value");
        }

        if (extra && extra->writesFile && extra->valueName.rfind("FILE.", 0) == 0) // FILE.json: a .json file
            o.extra[name] = checkExtension(name, value, extra->valueName.substr(4));
        else if (extra)
            o.extra[name] = value;
        else if (name == "--help")
            o.help = true;
        else if (name == "--validation") {
            if (value == "off")
                o.validation = ValidationMode::Off;
            else if (value == "on")
                o.validation = ValidationMode::On;
            else if (value == "strict")
                o.validation = ValidationMode::Strict;
            else
                throw UsageError("--validation expects off, on or strict, got " + quote(value, 120, '\''));
        } else if (name == "--device")
            o.device = parseCount(name, value, 0, 1023);
        else if (name == "--headless")
            o.headless = true;
        else if (name == "--frames")
            o.frames = parseCount(name, value, 1, 1000000);
        else if (name == "--warmup")
            o.warmup = parseCount(name, value, 0, 1000000);
        else if (name == "--size")
            o.size = parseSize(value);
        else if (name == "--output")
            o.output = checkExtension(name, value, ".png");
        else if (name == "--output-float")
            o.outputFloat = checkExtension(name, value, ".pfm");
        else if (name == "--timings")
            o.timings = checkExtension(name, value, ".json");
        else if (name == "--dt") {
            const auto dt = parseDouble(value);
            if (!dt || *dt < 0.0 || *dt > 10.0)
                throw UsageError("--dt expects seconds in [0, 10], got " + quote(value, 120, '\''));
            o.dt = dt;
        } else if (name == "--present-mode") {
            if (value != "fifo" && value != "mailbox" && value != "immediate")
                throw UsageError("--present-mode expects fifo, mailbox or immediate, got " + quote(value, 120, '\''));
            o.presentMode = value;
        } else if (name == "--scene")
            o.scene = value;
        else if (name == "--print-plan")
            o.printPlan = true;
        if (takesValue && value.empty()) throw UsageError(name + " needs a non-empty value");
    }
    // Warm-up frames are left out of the timings: as many as the run renders leave none to time.
    if (o.warmup > 0 && o.frames && o.warmup >= *o.frames)
        throw UsageError("--warmup " + std::to_string(o.warmup) +
                         " leaves no frame to time: it must be less than --frames " + std::to_string(*o.frames));
    checkOutputs(chapter, o); // two outputs naming one file, an output naming an input (outputs.hpp)
    return o;
}
//< parse-options

std::string usage(const ChapterInfo& chapter) {
    std::ostringstream out;
    out << "usage: " << chapter.name << " [options]\n" << chapter.summary << "\n\noptions:\n";
    auto line = [&](const std::string& name, const std::string& valueName, const std::string& help) {
        std::string left = "  " + name + (valueName.empty() ? "" : " " + valueName);
        if (left.size() < 28)
            left.resize(28, ' ');
        else
            left += "  ";
        out << left << help << "\n";
    };
    for (const SharedFlag& flag : kSharedFlags)
        if (flag.group == 0 || (chapter.groups & flag.group) != 0)
            line(flag.name, flag.valueName ? flag.valueName : "", flag.help);
    for (const ExtraFlag& flag : chapter.extraFlags) line(flag.name, flag.valueName, flag.help);
    out << "\nexit codes: 0 success, 1 runtime error, 2 bad command line, 3 validation messages under strict\n";
    return out.str();
}

} // namespace vkt
