// support: safe to skip on a first read. The checks on every file a user hands a chapter (untrusted.hpp).
#include "untrusted.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace vkt {

std::string fileProblem(const std::string& path) {
    if (path.empty()) return "the name is empty";
    if (path.find('\0') != std::string::npos) return "the name contains a NUL character";
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
        switch (errno) {
        case ENOENT: return "no such file";
        case ENOTDIR: return "a folder in its path is not a folder";
        case ELOOP: return "its path is a loop of symbolic links";
        case ENAMETOOLONG: return "the name is too long for the file system";
        case EACCES: return "permission denied on a folder in its path";
        default: return std::strerror(errno);
        }
    }
    if (S_ISREG(st.st_mode)) return "";
    if (S_ISDIR(st.st_mode)) return "it is a folder, not a file";
    if (S_ISFIFO(st.st_mode)) return "it is a FIFO, not a regular file";
    if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) return "it is a device, not a regular file";
    if (S_ISSOCK(st.st_mode)) return "it is a socket, not a regular file";
    return "it is not a regular file";
}

uint32_t jsonDepth(std::span<const uint8_t> text, uint32_t limit) {
    uint32_t depth = 0, deepest = 0;
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const uint8_t c = text[i];
        if (inString) {
            if (c == '\\')
                ++i; // the escaped character, whatever it is, cannot end the string
            else if (c == '"')
                inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '[' || c == '{') {
            if (++depth > deepest && (deepest = depth) > limit) return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

namespace {
// The length of the UTF-8 character that `s` starts with, or 0 when it is not a valid one or
// is a C1 control character (U+0080 to U+009F, which some terminals obey).
size_t utf8Length(std::string_view s) {
    const auto b = [&](size_t i) { return static_cast<unsigned char>(s[i]); };
    const unsigned char c = b(0);
    const size_t n = c >= 0xf5 ? 0 : c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
    if (n == 0 || s.size() < n) return 0;
    uint32_t code = c & (0x7f >> n);
    for (size_t i = 1; i < n; ++i) {
        if ((b(i) & 0xc0) != 0x80) return 0;
        code = code << 6 | (b(i) & 0x3f);
    }
    const uint32_t least[5] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < least[n] || code > 0x10ffff || (code >= 0xd800 && code < 0xe000) || code < 0xa0) return 0;
    // The bidirectional controls reorder what a terminal shows: a name could hide what follows it.
    if ((code >= 0x202a && code <= 0x202e) || (code >= 0x2066 && code <= 0x2069)) return 0;
    return n;
}
} // namespace

std::string printable(std::string_view text, size_t maxChars, bool escapeBackslashes) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
        if (out.size() >= maxChars) {
            out += "... (" + std::to_string(text.size() - i) + " more bytes)";
            break;
        }
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c == '\\' && escapeBackslashes) // so that every escape in the output stands for one byte
            out += "\\\\";
        else if (c == '\n')
            out += "\\n";
        else if (c == '\t')
            out += "\\t";
        else if (c == '\r')
            out += "\\r";
        else if (const size_t n = c >= 0x80 ? utf8Length(text.substr(i)) : 0; n > 0) {
            out.append(text.substr(i, n)); // a whole UTF-8 character: names may be in any script
            i += n - 1;
        } else if (c < 0x20 || c >= 0x7f) { // control characters, and bytes a terminal may act on
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", c);
            out += hex;
        } else {
            out += char(c);
        }
    }
    return out;
}

std::string outOfRange(const std::string& name, double value, ValueRange range) {
    if (value >= range.lo && value <= range.hi) return ""; // false for a NaN
    if (std::isnan(value)) return name + " is not a number";
    return name + " " + shortestDecimal(value) + " is outside [" + shortestDecimal(range.lo) + ", " +
           shortestDecimal(range.hi) + "]";
}

std::string shortestDecimal(double d) {
    char text[32];
    for (int digits = 6; digits <= 17; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, d);
        if (std::strtod(text, nullptr) == d) break;
    }
    return text;
}

std::string firstOutOfRange(const std::vector<NamedValues>& values) {
    for (const NamedValues& v : values)
        for (size_t i = 0; i < v.values.size(); ++i)
            if (std::string problem = outOfRange(v.values.size() > 1 ? v.name + "[" + std::to_string(i) + "]" : v.name,
                                                 v.values[i], v.range);
                !problem.empty())
                return problem;
    return "";
}

std::string quote(std::string_view text, size_t maxChars, char mark) {
    std::string out(1, mark);
    for (char c : printable(text, maxChars)) out += c == mark ? std::string{'\\', mark} : std::string(1, c);
    return out + mark;
}

std::string printableLines(std::string_view text, size_t maxChars) {
    std::string out;
    for (size_t start = 0; start < text.size();) {
        const size_t nl = std::min(text.find('\n', start), text.size());
        out += printable(text.substr(start, nl - start), maxChars, false);
        if (nl < text.size()) out += '\n';
        start = nl + 1;
    }
    return out;
}

} // namespace vkt
