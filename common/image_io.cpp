// support: safe to skip on a first read. Image files read and written, all or nothing (image_io.hpp).
#include "image_io.hpp"

#include "app.hpp"
#include "error.hpp"
#include "image_size.hpp"
#include "outputs.hpp"
#include "untrusted.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace vkt {

namespace {

std::string reason(int error) {
    return std::strerror(error);
}

// Refuses a target that exists and is not a regular file: renaming over it would replace a device
// node, a FIFO, a link or a folder with a regular file.
void checkTarget(const std::string& path) {
    struct stat st {};
    if (lstat(path.c_str(), &st) != 0) {
        if (errno == ENOENT) return; // a new file
        throw Error("cannot write " + printable(path, 300) + ": " + reason(errno));
    }
    if (S_ISREG(st.st_mode)) return;
    const char* kind = S_ISLNK(st.st_mode)                            ? "a symbolic link"
                       : S_ISDIR(st.st_mode)                          ? "a folder"
                       : S_ISFIFO(st.st_mode)                         ? "a FIFO"
                       : (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) ? "a device"
                                                                      : "not a regular file";
    throw Error("refusing to write " + printable(path, 300) + ": it is " + kind + ", not a regular file");
}

// Writes `bytes` to a new unique temporary beside `path` and flushes it to the disk; returns its name.
std::string writeTemporary(const std::string& path, const std::vector<uint8_t>& bytes) {
    std::string tmp = temporaryName(path); // NAME.XXXXXX, cut to fit the folder
    const int fd = mkstemp(tmp.data());
    if (fd < 0) throw Error("cannot write " + printable(path, 300) + ": " + reason(errno));
    size_t done = 0;
    int error = 0;
    while (done < bytes.size() && error == 0) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n > 0)
            done += size_t(n);
        else if (n < 0 && errno != EINTR)
            error = errno;
    }
    // mkstemp makes the file private (0600); give it the permissions a new file would get.
    const mode_t mask = umask(0);
    umask(mask);
    if (error == 0 && fchmod(fd, 0666 & ~mask) != 0) error = errno;
    if (error == 0 && fsync(fd) != 0) error = errno;
    if (::close(fd) != 0 && error == 0) error = errno;
    if (error != 0) {
        ::unlink(tmp.c_str());
        throw Error("cannot write " + printable(path, 300) + ": " + reason(error)); // the reason saved before unlink
    }
    return tmp;
}

} // namespace

std::vector<uint8_t> encodePng(const Image8& image) {
    std::vector<uint8_t> out;
    auto append = [](void* context, void* data, int size) {
        auto* v = static_cast<std::vector<uint8_t>*>(context);
        v->insert(v->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
    };
    if (stbi_write_png_to_func(append, &out, static_cast<int>(image.width), static_cast<int>(image.height), 4,
                               image.rgba.data(), static_cast<int>(image.width * 4)) == 0)
        throw Error("cannot encode a " + std::to_string(image.width) + "x" + std::to_string(image.height) + " PNG");
    return out;
}

std::vector<uint8_t> encodePfm(uint32_t width, uint32_t height, const std::vector<float>& rgb) {
    const std::string header = "PF\n" + std::to_string(width) + " " + std::to_string(height) + "\n-1.0\n";
    std::vector<uint8_t> out(header.begin(), header.end());
    const size_t row = size_t(width) * 3 * sizeof(float);
    for (uint32_t y = height; y-- > 0;) { // PFM stores the bottom row first
        const auto* p = reinterpret_cast<const uint8_t*>(rgb.data() + size_t(y) * width * 3);
        out.insert(out.end(), p, p + row);
    }
    return out;
}

std::vector<uint8_t> readFileBytes(const std::string& path, const std::string& what, uint64_t maxBytes) {
    const std::string name = what + " " + printable(path, 300);
    if (const std::string problem = fileProblem(path); !problem.empty()) throw Error(name + ": " + problem);
    // O_NONBLOCK: should the path become a FIFO after the check, opening it does not wait for a writer.
    const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) throw Error(name + ": cannot open it: " + reason(errno));
    struct Closer {
        int fd;
        ~Closer() { ::close(fd); }
    } closer{fd};
    struct stat st {};
    if (fstat(fd, &st) != 0) throw Error(name + ": cannot read its size: " + reason(errno));
    if (!S_ISREG(st.st_mode)) throw Error(name + ": it is not a regular file");
    noteInput(path);
    const uint64_t bytes = uint64_t(st.st_size);
    if (bytes == 0)
        throw Error(name + ": the file is empty (or a virtual file, such as those in /proc, that states no size)");
    if (bytes > maxBytes)
        throw Error(name + ": the file is " + std::to_string(bytes) + " bytes, more than the " +
                    std::to_string(maxBytes >> 20) + " MiB read here");
    std::vector<uint8_t> data;
    data.reserve(bytes);
    size_t done = 0;
    while (done < bytes) {
        // In pieces of 16 MiB, with a look for a signal between them: a large file takes a while.
        throwIfStopRequested();
        data.resize(std::min<size_t>(bytes, done + (size_t(16) << 20)));
        const ssize_t n = ::read(fd, data.data() + done, data.size() - done);
        if (n > 0)
            done += size_t(n);
        else if (n == 0)
            throw Error(name + ": the file shrank while it was read");
        else if (errno != EINTR)
            throw Error(name + ": cannot read it: " + reason(errno));
    }
    return data;
}

void writeFiles(const std::vector<OutputFile>& files) {
    checkOutputFiles(files); // never over an input, never one file twice (outputs.hpp)
    for (const OutputFile& f : files) checkTarget(f.path);
    std::vector<std::string> temporaries;
    try {
        for (const OutputFile& f : files) temporaries.push_back(writeTemporary(f.path, f.bytes));
    } catch (...) {
        for (const std::string& t : temporaries) ::unlink(t.c_str());
        throw;
    }
    // Everything is on disk: now replace the targets. rename() within one folder is atomic.
    for (size_t i = 0; i < files.size(); ++i) {
        if (std::rename(temporaries[i].c_str(), files[i].path.c_str()) != 0) {
            const int error = errno;
            for (size_t j = 0; j < files.size(); ++j) ::unlink((j < i ? files[j].path : temporaries[j]).c_str());
            throw Error("cannot write " + printable(files[i].path, 300) + ": " + reason(error));
        }
    }
}

void writeFileAtomically(const std::string& path, const std::string& text) {
    writeFiles({{path, {text.begin(), text.end()}}});
}

void writePng(const std::string& path, const Image8& image) {
    writeFiles({{path, encodePng(image)}});
}

std::vector<float> decodeToLinear(const Image8& image) {
    std::vector<float> rgb;
    rgb.reserve(size_t(image.width) * image.height * 3);
    for (size_t i = 0; i < image.rgba.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) rgb.push_back(static_cast<float>(srgbToLinear(image.rgba[i + c] / 255.0)));
    return rgb;
}

double srgbToLinear(double c) {
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}
double linearToSrgb(double c) {
    return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

//> load-image
namespace {
// What the first bytes say the file is, for a failure stb_image gives no usable reason for.
std::string whatItLooksLike(std::span<const uint8_t> b) {
    auto starts = [&](std::initializer_list<uint8_t> magic) {
        return b.size() >= magic.size() && std::equal(magic.begin(), magic.end(), b.begin());
    };
    const char* kind = starts({0x89, 'P', 'N', 'G'}) ? "PNG"
                       : starts({0xff, 0xd8, 0xff})  ? "JPEG"
                       : starts({'B', 'M'})          ? "BMP"
                                                     : nullptr;
    return std::to_string(b.size()) + " bytes" + (kind ? std::string(" that start as a ") + kind + " file does" : "");
}

// stb_image's reasons are terse, and may be missing: say what they mean. For a PNG chunk it does
// not know, the reason is the chunk's type; in a truncated or damaged file that type is whatever
// bytes were there, which may be nothing at all or control characters.
std::string explainFailure(const char* stbReason, std::span<const uint8_t> bytes) {
    const std::string reason = stbReason ? stbReason : "";
    if (reason.size() < 4 || reason.find("PNG chunk not known") != std::string::npos)
        return "the file is truncated or corrupt: the decoder stopped at a chunk it cannot read" +
               (reason.size() < 4 ? std::string() : " (type " + quote(reason.substr(0, 4)) + ")") + "; it is " +
               whatItLooksLike(bytes);
    if (reason == "unknown image type") return "not an image in a format stb_image reads here (PNG, JPEG, BMP, TGA)";
    if (reason == "outofdata" || reason == "bad zlib header" || reason == "no IDAT" || reason == "bad huffman code")
        return "the file is truncated or corrupt (" + reason + ")";
    if (reason == "0-pixel image" || reason == "0-sized image") return "it has no pixels (" + reason + ")";
    if (reason == "too large") return "it is larger than 16384 pixels on a side";
    return "cannot decode it (" + reason + ")";
}
constexpr uint64_t kMaxPixels = uint64_t(1) << 26;    // 64 Mpixel: 256 MiB of RGBA8
constexpr uint64_t kMaxFileBytes = uint64_t(1) << 30; // no image format here needs more for 64 Mpixel
} // namespace

Image8 decodeImage(const std::string& file, std::span<const uint8_t> span) {
    const std::string name = printable(file, 300);
    const uint8_t* bytes = span.data();
    const size_t size = span.size();
    if (size == 0) throw Error("image " + name + ": the file is empty");
    if (size > size_t(INT32_MAX)) throw Error("image " + name + ": larger than 2 GiB");
    const int length = static_cast<int>(size);
    if (const std::string problem = jpegTableProblem(span); !problem.empty()) // before stb_image reads one
        throw Error("image " + name + ": the file is corrupt: " + problem);
    // The header first: a few bytes can declare billions of pixels, and decoding before checking
    // would spend minutes and gigabytes finding out.
    int w = 0, h = 0, channels = 0;
    if (!stbi_info_from_memory(bytes, length, &w, &h, &channels)) {
        // No decoder accepted the header. stbi_info then reports only "unknown image type"; the
        // decoder's own attempt (bounded by STBI_MAX_DIMENSIONS) gives the precise reason.
        stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &channels, STBI_rgb_alpha);
        stbi_image_free(data);
        throw Error("image " + name + ": " + explainFailure(data ? "unknown image type" : stbi_failure_reason(), span));
    }
    h = std::abs(h); // stb_image's header reader gives a BMP stored top row first a negative height
    if (w <= 0 || h <= 0)
        throw Error("image " + name + ": it has no pixels (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    if (w > 16384 || h > 16384 || uint64_t(w) * uint64_t(h) > kMaxPixels)
        throw Error("image " + name + ": " + std::to_string(w) + "x" + std::to_string(h) +
                    " pixels is more than the chapters load (at most 16384 on a side and 64 Mpixel)");
    if (const std::string cut = imageTruncation(span); !cut.empty())
        throw Error("image " + name + ": the file is truncated: " + cut); // stb_image would fill the rest with 0
    stbi_uc* data = stbi_load_from_memory(bytes, length, &w, &h, &channels, STBI_rgb_alpha); // always 4 channels
    if (!data)
        throw Error("image " + name + ": " + explainFailure(stbi_failure_reason(), span) + "; its header declares " +
                    std::to_string(w) + "x" + std::to_string(h) + " pixels");
    Image8 image{static_cast<uint32_t>(w), static_cast<uint32_t>(h), {}};
    image.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
    stbi_image_free(data);
    return image;
}

Image8 loadImageFile(const std::string& path) {
    return decodeImage(path, readFileBytes(path, "image", kMaxFileBytes));
}
//< load-image

//> radiance-hdr
namespace {
constexpr uint64_t kMaxHdrBytes = uint64_t(512) << 20;
constexpr uint32_t kMaxHdrSide = 16384;
// 8192x4096: the upload needs 16 bytes a texel (512 MiB of staging) and the mip chain a third more.
constexpr uint64_t kMaxHdrPixels = uint64_t(1) << 25;
constexpr size_t kMaxHdrLine = 4096; // a header line: Radiance's own are a few dozen bytes

// One RGBE pixel: a shared exponent scales three 8-bit mantissas (Ward's format).
void rgbeToFloat(const uint8_t* p, float* out) {
    if (p[3] == 0) {
        out[0] = out[1] = out[2] = 0.0f;
        return;
    }
    const float scale = std::ldexp(1.0f, int(p[3]) - (128 + 8));
    for (int c = 0; c < 3; ++c) out[c] = (float(p[c]) + 0.5f) * scale;
}
} // namespace

FloatImage decodeRadianceHdr(const std::string& file, const std::vector<uint8_t>& bytes) {
    const std::string name = printable(file, 300);
    auto fail = [&](const std::string& what) -> void { throw Error("environment " + name + ": " + what); };
    size_t pos = 0;
    uint32_t lines = 0;
    auto line = [&]() {
        std::string s;
        while (pos < bytes.size() && bytes[pos] != '\n' && s.size() < kMaxHdrLine) s += char(bytes[pos++]);
        if (pos >= bytes.size()) fail("the header never ends (no resolution line)");
        if (bytes[pos++] != '\n') // the limit reached: the line goes on
            fail("header line " + std::to_string(lines + 1) + " is longer than the " + std::to_string(kMaxHdrLine) +
                 " bytes read here");
        ++lines;
        if (s.find('\0') != std::string::npos)
            fail("header line " + std::to_string(lines) + " contains a NUL byte: " + quote(s, 60));
        return s;
    };
    const std::string magic = line();
    if (magic != "#?RADIANCE" && magic != "#?RGBE") fail("not a Radiance HDR file (it does not start with #?RADIANCE)");
    bool rgbe = false;
    for (std::string l = line(); !l.empty(); l = line())
        if (l.rfind("FORMAT=", 0) == 0) {
            if (l != "FORMAT=32-bit_rle_rgbe") fail("unsupported " + quote(l, 60) + " (only 32-bit_rle_rgbe)");
            rgbe = true;
        }
    if (!rgbe) fail("the header has no FORMAT=32-bit_rle_rgbe line");
    std::istringstream res(line());
    std::string ySign, xSign;
    long h = 0, w = 0;
    if (!(res >> ySign >> h >> xSign >> w) || ySign != "-Y" || xSign != "+X")
        fail("the resolution line is not \"-Y <height> +X <width>\" (other orientations are not read)");
    if (w <= 0 || h <= 0 || w > long(kMaxHdrSide) || h > long(kMaxHdrSide))
        fail(std::to_string(w) + "x" + std::to_string(h) + " is not a size from 1 to 16384 on a side");
    if (uint64_t(w) * uint64_t(h) > kMaxHdrPixels)
        fail(std::to_string(w) + "x" + std::to_string(h) + " is more than the " + std::to_string(kMaxHdrPixels >> 20) +
             " Mpixel read here");
    // Before allocating what the header asks for: even run-length encoded, a scanline takes at
    // least its 4-byte start and 2 bytes per 128 pixels in each of 4 channels.
    const uint64_t leastScanline = std::min<uint64_t>(4 * uint64_t(w), 4 + 8 * ((uint64_t(w) + 127) / 128));
    if (uint64_t(h) * leastScanline > bytes.size() - pos)
        fail("truncated: the header declares " + std::to_string(w) + "x" + std::to_string(h) +
             ", which needs at least " + std::to_string(uint64_t(h) * leastScanline) +
             " bytes of pixels, and the file has " + std::to_string(bytes.size() - pos));
    FloatImage image{uint32_t(w), uint32_t(h), {}};
    image.rgb.reserve(size_t(w) * size_t(h) * 3); // filled row by row: touching it all at once takes a while
    std::vector<uint8_t> scan(size_t(w) * 4);
    for (uint32_t y = 0; y < image.height; ++y) {
        if (y % 64 == 0) throwIfStopRequested();
        if (pos + 4 > bytes.size()) fail("truncated at scanline " + std::to_string(y));
        const uint8_t* p = &bytes[pos];
        const bool rle = w >= 8 && w < 32768 && p[0] == 2 && p[1] == 2 && (p[2] & 0x80) == 0;
        if (rle) { // each of the 4 channels run-length encoded separately
            if ((uint32_t(p[2]) << 8 | p[3]) != uint32_t(w))
                fail("scanline " + std::to_string(y) + " has the wrong width");
            pos += 4;
            for (int c = 0; c < 4; ++c)
                for (size_t x = 0; x < size_t(w);) {
                    if (pos >= bytes.size()) fail("truncated in scanline " + std::to_string(y));
                    uint32_t count = bytes[pos++];
                    const bool run = count > 128;
                    if (run) count -= 128;
                    if (count == 0 || x + count > size_t(w)) fail("a run overflows scanline " + std::to_string(y));
                    if (pos + (run ? 1 : count) > bytes.size()) fail("truncated in scanline " + std::to_string(y));
                    for (uint32_t k = 0; k < count; ++k, ++x) scan[x * 4 + size_t(c)] = bytes[run ? pos : pos + k];
                    pos += run ? 1 : count;
                }
        } else { // flat pixels (the old run-length scheme is not read)
            if (pos + scan.size() > bytes.size()) fail("truncated at scanline " + std::to_string(y));
            std::memcpy(scan.data(), &bytes[pos], scan.size());
            pos += scan.size();
        }
        image.rgb.resize((size_t(y) + 1) * size_t(w) * 3);
        for (size_t x = 0; x < size_t(w); ++x) rgbeToFloat(&scan[x * 4], &image.rgb[(size_t(y) * size_t(w) + x) * 3]);
    }
    return image;
}

FloatImage loadRadianceHdr(const std::string& path) {
    try {
        return decodeRadianceHdr(path, readFileBytes(path, "environment", kMaxHdrBytes));
    } catch (const std::bad_alloc&) {
        throw Error("environment " + printable(path, 300) + ": not enough memory to decode it");
    }
}
//< radiance-hdr

} // namespace vkt
