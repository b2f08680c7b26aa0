// Flag parsing: every shared flag, the chapter's own flags, and each way a command line is bad.
#include "error.hpp"
#include "options.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace {

const vkt::ChapterInfo kRender{
    .name = "test",
    .summary = "test chapter",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags,
    .extraFlags = {{"--msaa", "N", "samples"}, {"--demo", "", "a switch"}},
};
const vkt::ChapterInfo kBare{.name = "bare", .summary = "no shared groups"};

vkt::Options parse(const vkt::ChapterInfo& c, std::vector<std::string> args) {
    return vkt::parseOptions(c, args);
}

TEST(Options, Defaults) {
    const vkt::Options o = parse(kRender, {});
    EXPECT_EQ(o.validation, vkt::ValidationMode::On);
    EXPECT_FALSE(o.headless);
    EXPECT_FALSE(o.frames);
    EXPECT_FALSE(o.size);
    EXPECT_FALSE(o.device);
    EXPECT_TRUE(o.output.empty());
    EXPECT_TRUE(o.extra.empty());
}

TEST(Options, EverySharedRenderFlag) {
    const vkt::Options o =
        parse(kRender, {"--headless", "--frames", "5", "--size", "640x480", "--output", "a.png", "--output-float=b.pfm",
                        "--timings", "t.json", "--dt", "0.016", "--device", "1", "--validation", "strict"});
    EXPECT_TRUE(o.headless);
    EXPECT_EQ(*o.frames, 5u);
    EXPECT_EQ(o.size->width, 640u);
    EXPECT_EQ(o.size->height, 480u);
    EXPECT_EQ(o.output, "a.png");
    EXPECT_EQ(o.outputFloat, "b.pfm");
    EXPECT_EQ(o.timings, "t.json");
    EXPECT_DOUBLE_EQ(*o.dt, 0.016);
    EXPECT_EQ(*o.device, 1u);
    EXPECT_EQ(o.validation, vkt::ValidationMode::Strict);
}

TEST(Options, ExtraFlags) {
    const vkt::Options o = parse(kRender, {"--msaa=4", "--demo"});
    EXPECT_TRUE(o.has("--demo"));
    EXPECT_EQ(o.value("--msaa", "1"), "4");
    EXPECT_EQ(o.uintValue("--msaa", 1, 1, 64), 4u);
    EXPECT_EQ(parse(kRender, {}).uintValue("--msaa", 1, 1, 64), 1u);
    EXPECT_THROW(parse(kRender, {"--msaa", "x"}).uintValue("--msaa", 1, 1, 64), vkt::UsageError);
    EXPECT_THROW(parse(kRender, {"--msaa", "128"}).uintValue("--msaa", 1, 1, 64), vkt::UsageError);
}

TEST(Options, ValidationModes) {
    EXPECT_EQ(parse(kBare, {"--validation", "off"}).validation, vkt::ValidationMode::Off);
    EXPECT_EQ(parse(kBare, {"--validation=on"}).validation, vkt::ValidationMode::On);
    EXPECT_THROW(parse(kBare, {"--validation", "loud"}), vkt::UsageError);
}

TEST(Options, BadCommandLines) {
    const std::vector<std::vector<std::string>> bad = {
        {"--nope"},              // unknown
        {"--frames"},            // missing value
        {"--frames", "0"},       // out of range
        {"--frames", "-3"},      // negative
        {"--frames", "3x"},      // trailing garbage
        {"--size", "640"},       // no 'x'
        {"--size", "0x480"},     // zero
        {"--size", "640x480x2"}, // garbage
        {"--size", "99999x10"},  // too large
        {"--dt", "fast"},        // not a number
        {"--dt", "-1"},          // negative
        {"--dt", "nan"},         // not finite
        {"--output="},           // empty value
        {"--headless=yes"},      // switch with a value
        {"--device", "one"},     // not a number
        {"--demo=1"},            // extra switch with a value
        {"frames"},              // not a flag
    };
    for (const auto& args : bad) {
        EXPECT_THROW(parse(kRender, args), vkt::UsageError) << args[0];
    }
}

TEST(Options, GroupsLimitWhatAChapterTakes) {
    EXPECT_THROW(parse(kBare, {"--headless"}), vkt::UsageError);
    EXPECT_THROW(parse(kBare, {"--device", "0"}), vkt::UsageError);
    EXPECT_THROW(parse(kRender, {"--scene", "x.json"}), vkt::UsageError);
    EXPECT_TRUE(parse(kBare, {"--help"}).help);
}

TEST(Options, UsageListsOnlyAcceptedFlags) {
    const std::string text = vkt::usage(kRender);
    EXPECT_NE(text.find("--msaa N"), std::string::npos);
    EXPECT_NE(text.find("--frames N"), std::string::npos);
    EXPECT_EQ(text.find("--scene"), std::string::npos);
    EXPECT_EQ(vkt::usage(kBare).find("--device"), std::string::npos);
}

TEST(Options, StrictNumbers) {
    EXPECT_EQ(*vkt::parseUnsigned("42"), 42u);
    EXPECT_FALSE(vkt::parseUnsigned(""));
    EXPECT_FALSE(vkt::parseUnsigned(" 4"));
    EXPECT_FALSE(vkt::parseUnsigned("4.0"));
    EXPECT_DOUBLE_EQ(*vkt::parseDouble("0.5"), 0.5);
    EXPECT_FALSE(vkt::parseDouble("inf"));
    EXPECT_FALSE(vkt::parseDouble("1e"));
}

} // namespace

namespace {
// Two outputs naming one file: only the one written last would survive, so the command line is
// refused, however the two names are spelled.
TEST(Options, TwoOutputsCannotNameOneFile) {
    const vkt::ChapterInfo c{.name = "t",
                             .summary = "t",
                             .groups = vkt::kRenderFlags,
                             .extraFlags = {{"--dump", "FILE.json", "a chapter's own output", true}}};
    EXPECT_THROW(parse(c, {"--dump", "x.json", "--timings", "x.json"}), vkt::UsageError);
    EXPECT_THROW(parse(c, {"--dump", "a/../x.json", "--timings", "./x.json"}), vkt::UsageError);
    EXPECT_NO_THROW(parse(c, {"--dump", "x.json", "--timings", "y.json"}));
    EXPECT_NO_THROW(parse(c, {"--output", "x.png", "--output-float", "x.pfm"}));
    // A folder named through a symbolic link is the same folder, though neither file exists yet.
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vkt_options_link";
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir / "out");
    std::filesystem::create_directory_symlink(dir / "out", dir / "link");
    EXPECT_THROW(parse(c, {"--dump", (dir / "out/x.json").string(), "--timings", (dir / "link/x.json").string()}),
                 vkt::UsageError);
    std::filesystem::remove_all(dir);
}
} // namespace
