// Chapter 09's orbit camera: whatever the input, the view stays a view (no pole, no zero distance,
// no NaN), and the orbit and the eye convert into each other.
#include "orbit_camera.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// Where a chapter's own camera is: the first move of a camera without a start begins there.
const glm::vec3 kOwnEye(0.0f, 1.0f, 5.0f);

glm::mat4 viewOf(const vkt::OrbitCamera& camera) {
    return glm::lookAt(*camera.eye(), camera.centre(), glm::vec3(0, 1, 0));
}

TEST(OrbitCamera, PitchStopsShortOfThePoles) {
    const vkt::Orbit start{10.0f, 0.0f, 5.0f};
    vkt::OrbitCamera camera(glm::vec3(1, 2, 3), start, 0.5f, 50.0f);
    for (double drag : {1e3, 1e9, -1e9, 1e30}) {
        camera.apply({.turnY = drag}, {320, 240}, kOwnEye);
        const glm::vec3 eye = *camera.eye();
        const glm::vec3 d = glm::normalize(eye - camera.centre());
        EXPECT_LE(std::abs(d.y), std::sin(glm::radians(vkt::kMaxPitch)) + 1e-6f) << drag;
        EXPECT_TRUE(finite(viewOf(camera))) << drag;
    }
}

TEST(OrbitCamera, DistanceStaysWithinItsRange) {
    const vkt::Orbit start{0.0f, 20.0f, 5.0f};
    vkt::OrbitCamera camera(glm::vec3(0), start, 0.5f, 50.0f);
    for (double notches : {1e6, 1e6, -1e6, -1e300, 1e300}) {
        camera.apply({.scroll = notches}, {320, 240}, kOwnEye);
        const float distance = glm::length(*camera.eye() - camera.centre());
        EXPECT_GE(distance, 0.5f * 0.999f) << notches;
        EXPECT_LE(distance, 50.0f * 1.001f) << notches;
        EXPECT_TRUE(finite(viewOf(camera))) << notches;
    }
}

TEST(OrbitCamera, InputThatIsNotANumberMovesNothing) {
    const vkt::Orbit start{30.0f, 20.0f, 5.0f};
    vkt::OrbitCamera camera(glm::vec3(0), start, 0.5f, 50.0f);
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(
        camera.apply({.turnX = nan, .turnY = inf, .panX = -inf, .panY = nan, .scroll = nan}, {320, 240}, kOwnEye));
    EXPECT_EQ(*camera.eye(), vkt::orbitEye(glm::vec3(0), start));
    camera.apply({.turnX = 1e300, .panX = 1e30, .panY = -1e30}, {320, 240}, kOwnEye);
    EXPECT_TRUE(finite(viewOf(camera)));
}

TEST(OrbitCamera, ResetGoesHome) {
    const vkt::Orbit start{30.0f, 20.0f, 5.0f};
    vkt::OrbitCamera camera(glm::vec3(1, 0, 0), start, 0.5f, 50.0f);
    const glm::vec3 home = *camera.eye();
    camera.apply({.turnX = 100, .panX = 40, .scroll = 3}, {320, 240}, kOwnEye);
    EXPECT_NE(*camera.eye(), home);
    EXPECT_TRUE(camera.apply({.reset = true}, {320, 240}, kOwnEye));
    EXPECT_EQ(*camera.eye(), home);
    EXPECT_EQ(camera.centre(), glm::vec3(1, 0, 0));
    // Without a start, home is the chapter's own camera: no eye of the orbit's.
    vkt::OrbitCamera own(glm::vec3(0), std::nullopt, 0.5f, 50.0f);
    EXPECT_FALSE(own.eye().has_value());
    own.apply({.turnX = 10}, {320, 240}, kOwnEye);
    EXPECT_TRUE(own.eye().has_value());
}

TEST(OrbitCamera, OrbitAndEyeConvert) {
    const glm::vec3 centre(0.5f, -1.0f, 2.0f);
    for (const vkt::Orbit o :
         {vkt::Orbit{0, 0, 3}, vkt::Orbit{-179.5f, 45, 1}, vkt::Orbit{90, -89, 10}, vkt::Orbit{135, 89, 0.7f}}) {
        const vkt::Orbit back = vkt::orbitThrough(vkt::orbitEye(centre, o), centre, 0.1f);
        EXPECT_NEAR(back.yaw, o.yaw, 1e-3f);
        EXPECT_NEAR(back.pitch, o.pitch, 1e-3f);
        EXPECT_NEAR(back.distance, o.distance, 1e-5f * o.distance);
    }
    // An eye at the centre, or straight above it: still an orbit, at the least distance or the pole's limit.
    const vkt::Orbit at = vkt::orbitThrough(centre, centre, 0.1f);
    EXPECT_EQ(at.distance, 0.1f);
    const vkt::Orbit above = vkt::orbitThrough(centre + glm::vec3(0, 4, 0), centre, 0.1f);
    EXPECT_EQ(above.pitch, vkt::kMaxPitch);
    EXPECT_EQ(above.yaw, 0.0f);
}

TEST(OrbitCamera, TheFlagTextRoundTrips) {
    const vkt::Orbit o{-12.3456789f, 33.3333333f, 2.71828183f};
    const std::string text = vkt::orbitFlagText(o);
    ASSERT_EQ(text.rfind("--camera-orbit ", 0), 0u);
    vkt::Options options;
    options.extra["--camera-orbit"] = text.substr(15);
    const std::optional<vkt::Orbit> parsed = vkt::orbitFlag(options, 0.1f, 10.0f);
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(parsed->yaw, o.yaw);
    EXPECT_EQ(parsed->pitch, o.pitch);
    EXPECT_EQ(parsed->distance, o.distance);
}

} // namespace
