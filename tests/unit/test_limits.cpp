// Every reader with a line or size limit, at the limit and one past it: at the limit the input is
// taken (or refused for another reason, later), one past it refused, naming the limit. A limit
// off by one either way, or a reader that cuts at its limit and goes on (the Radiance header's
// 4,096-byte line once gave "no FORMAT=32-bit_rle_rgbe line"), fails here. The limits too large
// to reach in a unit test (a 512 MiB file, 2^24 glTF elements) share readFileBytes' check or are
// stated with hostile cases one past them (docs/reliability.md).
#include "emitters.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "model.hpp"
#include "scene.hpp"
#include "scene_json.hpp"
#include "untrusted.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <vector>

namespace {

// The message `f` throws, or "" when it throws nothing.
std::string thrown(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

std::string tempFile(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / ("vkt_limits_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

std::vector<uint8_t> bytesOf(const std::string& text) {
    return {text.begin(), text.end()};
}

// A Radiance header with one comment line of `length` bytes, then `w` x `h` flat pixels (or none).
std::string hdr(size_t length, long w, long h, bool pixels) {
    std::string s = "#?RADIANCE\n#" + std::string(length - 1, 'c') + "\nFORMAT=32-bit_rle_rgbe\n\n-Y " +
                    std::to_string(h) + " +X " + std::to_string(w) + "\n";
    if (pixels) s += std::string(size_t(w) * size_t(h) * 4, '\x80');
    return s;
}

TEST(Limits, RadianceHeaderLineOf4096Bytes) {
    EXPECT_EQ(thrown([] { vkt::decodeRadianceHdr("e.hdr", bytesOf(hdr(4096, 2, 2, true))); }), "");
    EXPECT_EQ(thrown([] { vkt::decodeRadianceHdr("e.hdr", bytesOf(hdr(4097, 2, 2, true))); }),
              "environment e.hdr: header line 2 is longer than the 4096 bytes read here");
}

namespace {
// What decoding a header of w x h pixels with none of them throws.
std::string radianceError(long w, long h) {
    return thrown([&] { vkt::decodeRadianceHdr("e.hdr", bytesOf(hdr(8, w, h, false))); });
}
} // namespace

TEST(Limits, RadianceSideAndPixels) {
    // At the limits the size is taken, and the file's missing pixels are what is refused.
    EXPECT_NE(radianceError(16384, 1).find("truncated"), std::string::npos);
    EXPECT_NE(radianceError(16385, 1).find("16385x1 is not a size from 1 to 16384 on a side"), std::string::npos);
    EXPECT_NE(radianceError(8192, 4096).find("truncated"), std::string::npos);
    EXPECT_NE(radianceError(8192, 4097).find("8192x4097 is more than the 32 Mpixel read here"), std::string::npos);
}

// A 24-bit BMP header declaring w x h pixels and holding none of them.
std::vector<uint8_t> bmpHeader(int32_t w, int32_t h) {
    std::vector<uint8_t> b{'B', 'M'};
    auto put = [&](uint32_t v, int n) {
        for (int i = 0; i < n; ++i) b.push_back(uint8_t(v >> (8 * i)));
    };
    put(54, 4), put(0, 4), put(54, 4), put(40, 4), put(uint32_t(w), 4), put(uint32_t(h), 4), put(1, 2), put(24, 2);
    put(0, 4), put(0, 4), put(0, 4), put(0, 4), put(0, 4), put(0, 4);
    return b;
}

TEST(Limits, ImageSideAndPixels) {
    auto decode = [](int32_t w, int32_t h) { return thrown([&] { vkt::decodeImage("i.bmp", bmpHeader(w, h)); }); };
    EXPECT_NE(decode(16384, 1).find("truncated"), std::string::npos) << decode(16384, 1);
    EXPECT_NE(decode(16385, 1).find("more than the chapters load"), std::string::npos) << decode(16385, 1);
    EXPECT_NE(decode(8192, 8192).find("truncated"), std::string::npos) << decode(8192, 8192); // 64 Mpixel
    EXPECT_NE(decode(8193, 8192).find("more than the chapters load"), std::string::npos) << decode(8193, 8192);
}

// readFileBytes' size limit is every file reader's (scene 64 MiB, models and buffers 512 MiB, HDR
// 512 MiB, images 1 GiB, SPIR-V 64 MiB): taken at the limit, refused one byte past it.
TEST(Limits, FileOfTheLimitAndOneByteMore) {
    const std::string at = tempFile("at", std::string(1000, 'x')), past = tempFile("past", std::string(1001, 'x'));
    EXPECT_EQ(vkt::readFileBytes(at, "file", 1000).size(), 1000u);
    EXPECT_NE(thrown([&] { vkt::readFileBytes(past, "file", 1000); }).find("the file is 1001 bytes, more than"),
              std::string::npos);
}

TEST(Limits, JsonNestingOf128Levels) {
    const std::string at = std::string(128, '[') + std::string(128, ']');
    const std::string past = std::string(129, '[') + std::string(129, ']');
    EXPECT_EQ(thrown([&] { vkt::parseJson("scene", "s.json", bytesOf(at)); }), "");
    EXPECT_EQ(thrown([&] { vkt::parseJson("scene", "s.json", bytesOf(past)); }),
              "scene s.json: its JSON nests more than 128 levels deep");
}

// A convex polygon of n corners (a circle's), which triangulates without trouble.
std::string polygon(size_t n) {
    std::string text, face = "f";
    for (size_t k = 0; k < n; ++k) {
        const double a = 6.283185307179586 * double(k) / double(n);
        text += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " 0\n";
        face += " " + std::to_string(k + 1);
    }
    return text + face + "\n";
}

TEST(Limits, ObjFaceOf4096Corners) {
    const std::string at = tempFile("at.obj", polygon(4096)), past = tempFile("past.obj", polygon(4097));
    EXPECT_EQ(vkt::loadObj(at).faceCorners, 3u * 4094u);
    EXPECT_NE(thrown([&] { vkt::loadObj(past); }).find("a face with 4097 corners; at most 4096 are triangulated"),
              std::string::npos);
}

std::string sceneWith(const std::string& lights, const std::string& extra = "") {
    return R"({"objects": [{"shape": "sphere"}], "lights": [)" + lights + "]" + extra + "}";
}

std::string lights(size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i)
        s += std::string(i ? "," : "") + R"({"type": "directional", "direction": [0, 0, -1]})";
    return s;
}

TEST(Limits, SceneOf1024Lights) {
    const std::string at = tempFile("at.json", sceneWith(lights(vkt::kMaxLights)));
    const std::string past = tempFile("past.json", sceneWith(lights(vkt::kMaxLights + 1)));
    EXPECT_EQ(vkt::loadScene(at).lights.size(), vkt::kMaxLights);
    EXPECT_NE(thrown([&] { vkt::loadScene(past); }).find("lights: 1025 lights; at most 1024 are supported"),
              std::string::npos);
}

TEST(Limits, ParticleCountOf2To28) {
    auto count = [](uint64_t n) {
        vkt::ParticleScene particles;
        const vkt::SceneExtension extension = vkt::particleExtension(particles);
        const std::string path =
            tempFile("p" + std::to_string(n) + ".json",
                     sceneWith("", R"(, "particles": {"count": )" + std::to_string(n) + R"(, "emitters": [{}]})"));
        const std::string problem = thrown([&] { vkt::loadScene(path, &extension); });
        return problem.empty() ? std::to_string(particles.count) : problem;
    };
    EXPECT_EQ(count(vkt::kMaxParticles), std::to_string(vkt::kMaxParticles));
    EXPECT_NE(count(uint64_t(vkt::kMaxParticles) + 1).find("must be in [0, 268435456], got 268435457"),
              std::string::npos);
}

TEST(Limits, PrintedNameOfItsLength) {
    EXPECT_EQ(vkt::printable(std::string(120, 'x')), std::string(120, 'x'));
    EXPECT_EQ(vkt::printable(std::string(121, 'x')), std::string(120, 'x') + "... (1 more bytes)");
}

} // namespace
