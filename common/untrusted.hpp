// What every file a user hands a chapter is checked against before it is trusted: what kind of
// path it is, how deeply its JSON nests, and how a value from it is echoed in a message.
//
// These are support, not a Vulkan lesson: each chapter that reads a file calls them in one line.
// docs/reliability.md lists every limit with its reason.
//
// support: safe to skip on a first read.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vkt {

// JSON nested deeper than this is refused before it is parsed. The chapters' scenes nest 5
// levels and glTF files rarely more than 10; JSON libraries (and tinygltf's conversion of
// "extras") recurse once per level, so without a bound a small file can overflow the stack.
inline constexpr uint32_t kMaxJsonDepth = 128;

// Why `path` cannot be read as a regular file ("no such file", "it is a FIFO", "a loop of
// symbolic links", ...), or "" when it is a regular file. Never opens the file, so a FIFO or a
// device cannot block it.
std::string fileProblem(const std::string& path);

// The deepest nesting of arrays and objects in JSON text (strings and their escapes skipped),
// stopping as soon as it passes `limit`.
uint32_t jsonDepth(std::span<const uint8_t> text, uint32_t limit = kMaxJsonDepth);

// `text` made safe to print on one line: control characters, bytes that are neither printable
// ASCII nor whole UTF-8 characters, and the bidirectional controls are written as \n, \t, \xHH,
// and a backslash as \\ (unless `escapeBackslashes` is false: text that holds escapes already);
// anything past `maxChars` is cut and the cut is said.
std::string printable(std::string_view text, size_t maxChars = 120, bool escapeBackslashes = true);

// A number from a file against the range its use allows: "NAME VALUE is outside [LO, HI]" (or "is
// not a number") when it is not in the range, else "". The one check of every material value.
struct ValueRange {
    double lo, hi;
};
std::string outOfRange(const std::string& name, double value, ValueRange range);
// The fewest digits (at least 6) that read back as `d`: 1.0000001 is not "1", and 268435457 stays
// 268435457.
std::string shortestDecimal(double d);
// The first of several values outside its range, each named NAME, or NAME[i] in a list of more
// than one ("Kd[0] -5 is outside [0, 1]"), or "".
struct NamedValues {
    std::string name;
    std::vector<double> values;
    ValueRange range;
};
std::string firstOutOfRange(const std::vector<NamedValues>& values);

// printable(text) between two `mark`s, a mark inside it escaped: how a name from a file (in double
// quotes) or a flag's value (in single quotes) appears in a message.
std::string quote(std::string_view text, size_t maxChars = 120, char mark = '"');

// Text of several lines (a report, a plan) made safe to print: each line made printable, its
// backslashes kept (the names in it are escaped already), the line breaks kept.
std::string printableLines(std::string_view text, size_t maxChars = 4000);

} // namespace vkt
