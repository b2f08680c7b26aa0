#include "orbit_camera.hpp"

#include "error.hpp"
#include "untrusted.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vkt {

namespace {

constexpr float kDegreesPerPixel = 0.3f; // a 600-pixel drag turns half a circle
constexpr double kDollyPerNotch = 0.9;   // each notch away from the user brings the eye 10% closer

float wrapYaw(float yaw) {
    if (yaw >= -180.0f && yaw < 180.0f) return yaw; // as it is: a round trip through the flag stays exact
    const float wrapped = std::fmod(yaw + 180.0f, 360.0f);
    return (wrapped < 0.0f ? wrapped + 360.0f : wrapped) - 180.0f;
}

} // namespace

//> orbit-eye
glm::vec3 orbitEye(glm::vec3 centre, const Orbit& o) {
    const float yaw = glm::radians(o.yaw), pitch = glm::radians(o.pitch);
    return centre +
           o.distance * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}
//< orbit-eye

Orbit orbitThrough(glm::vec3 eye, glm::vec3 centre, float minDistance) {
    const glm::vec3 d = eye - centre;
    const float horizontal = std::hypot(d.x, d.z);
    const float distance = glm::length(d);
    if (!(distance > 0.0f) || !std::isfinite(distance)) return {0.0f, 0.0f, minDistance};
    const float pitch = std::clamp(glm::degrees(std::atan2(d.y, horizontal)), -kMaxPitch, kMaxPitch);
    const float yaw = horizontal > 0.0f ? glm::degrees(std::atan2(d.x, d.z)) : 0.0f;
    return {wrapYaw(yaw), pitch, std::max(distance, minDistance)};
}

std::optional<Orbit> orbitFlag(const Options& options, float minDistance, float maxDistance) {
    if (!options.has(kCameraOrbitFlag.name)) return std::nullopt;
    const std::string text = options.value(kCameraOrbitFlag.name, "");
    char range[160];
    std::snprintf(range, sizeof range,
                  "--camera-orbit expects YAW,PITCH,DISTANCE with yaw in [-360, 360], pitch in [-%g, %g] (degrees) "
                  "and distance in [%.4g, %.4g] for this scene, got ",
                  double(kMaxPitch), double(kMaxPitch), double(minDistance), double(maxDistance));
    const std::string expected = range + quote(text, 120, '\'');
    double v[3] = {};
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
        const size_t comma = i < 2 ? text.find(',', start) : text.size();
        if (comma == std::string::npos) throw UsageError(expected);
        const std::optional<double> value = parseDouble(text.substr(start, comma - start));
        if (!value) throw UsageError(expected);
        v[i] = *value;
        start = comma + 1;
    }
    if (std::abs(v[0]) > 360.0 || std::abs(v[1]) > double(kMaxPitch) || !(v[2] >= double(minDistance)) ||
        !(v[2] <= double(maxDistance)))
        throw UsageError(expected);
    return Orbit{wrapYaw(float(v[0])), float(v[1]), float(v[2])};
}

std::string orbitFlagText(const Orbit& o) {
    char text[96];
    std::snprintf(text, sizeof text, "--camera-orbit %.9g,%.9g,%.9g", double(o.yaw), double(o.pitch),
                  double(o.distance));
    return text;
}

OrbitCamera::OrbitCamera(glm::vec3 centre, std::optional<Orbit> start, float minDistance, float maxDistance)
    : home_(centre), centre_(centre), start_(start), minDistance_(minDistance), maxDistance_(maxDistance) {}

void OrbitCamera::steer(Window* window, VkExtent2D extent, glm::vec3 ownEye) {
    if (window) reportWhenStill(apply(window->glfw.takeViewInput(), extent, ownEye));
}

bool OrbitCamera::apply(const ViewInput& in, VkExtent2D extent, glm::vec3 ownEye) {
    if (in.reset) {
        const bool was = current_.has_value();
        current_.reset(); // home: the start, or the chapter's own camera
        centre_ = home_;
        return was;
    }
    // A motion that is not a number (no window system sends one) moves nothing, and one frame's
    // motion is held to a hundred thousand pixels or notches, so that every step stays a float.
    const auto finite = [](double v) { return std::isfinite(v) ? std::clamp(v, -1e5, 1e5) : 0.0; };
    const ViewInput d{.turnX = finite(in.turnX),
                      .turnY = finite(in.turnY),
                      .panX = finite(in.panX),
                      .panY = finite(in.panY),
                      .scroll = finite(in.scroll)};
    if (!d.any()) return false;
    Orbit o = current_ ? *current_ : start_ ? *start_ : orbitThrough(ownEye, home_, minDistance_);
    // A drag turns the eye about the centre: right moves the eye left around it, down raises
    // it. The pitch stops short of the poles, the yaw wraps.
    o.yaw = wrapYaw(o.yaw - float(d.turnX) * kDegreesPerPixel);
    o.pitch = std::clamp(o.pitch + float(d.turnY) * kDegreesPerPixel, -kMaxPitch, kMaxPitch);
    // The wheel scales the distance, so a notch moves as far in proportion near and far, and the
    // eye never reaches the centre.
    o.distance = std::clamp(float(double(o.distance) * std::pow(kDollyPerNotch, d.scroll)), minDistance_, maxDistance_);
    // A pan moves the centre in the view's plane, the point under the cursor staying under it at
    // the centre's depth for a 45-degree vertical field of view (2 tan(22.5) = 0.83 of the
    // distance spans the window's height).
    if (d.panX != 0 || d.panY != 0) {
        const glm::vec3 eye = orbitEye(centre_, o);
        const glm::vec3 forward = glm::normalize(centre_ - eye); // never vertical: |pitch| <= 89
        const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0, 1, 0)));
        const glm::vec3 up = glm::cross(right, forward);
        const float perPixel = 0.83f * o.distance / float(std::max(extent.height, 1u));
        centre_ += (-float(d.panX) * right + float(d.panY) * up) * perPixel;
        // The centre stays within the farthest distance of home: the scene stays in reach.
        const glm::vec3 offset = centre_ - home_;
        if (const float away = glm::length(offset); away > maxDistance_)
            centre_ = home_ + offset * (maxDistance_ / away);
    }
    current_ = o;
    return true;
}

std::optional<glm::vec3> OrbitCamera::eye() const {
    if (current_) return orbitEye(centre_, *current_);
    if (start_) return orbitEye(home_, *start_);
    return std::nullopt;
}

void OrbitCamera::reportWhenStill(bool moved) {
    if (moved) {
        moving_ = true;
        return;
    }
    if (!moving_) return;
    moving_ = false;
    if (!current_) {
        std::printf("camera: back home\n");
    } else if (centre_ == home_) {
        std::printf("camera: %s\n", orbitFlagText(*current_).c_str());
    } else {
        std::printf("camera: %s about the centre (%.9g, %.9g, %.9g), panned from the scene's\n",
                    orbitFlagText(*current_).c_str(), double(centre_.x), double(centre_.y), double(centre_.z));
    }
    std::fflush(stdout);
}

} // namespace vkt
