// Chapter 09: an orbit camera for the windowed chapters (09, 10, 11). The eye sits on a sphere
// around a centre, placed by a yaw, a pitch and a distance; a drag turns it, the wheel dollies,
// a right-drag (or Shift-drag) pans the centre, R goes back to the chapter's own camera, and
// --camera-orbit gives a run, headless too, a fixed orbit to start from.
#pragma once

#include "options.hpp"
#include "window.hpp"

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

#include <optional>
#include <string>

namespace vkt {

//> orbit
// Degrees and world units. The eye is at
//   centre + distance * (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw)),
// so yaw 0, pitch 0 looks from +Z towards -Z, and the world's +Y is up.
struct Orbit {
    float yaw = 0.0f;      // about +Y, kept in [-180, 180)
    float pitch = 0.0f;    // above the horizon, within +-kMaxPitch
    float distance = 1.0f; // from the centre, within the camera's [min, max], never 0
};
// lookAt with +Y as up needs a view direction that is not parallel to it: at a pitch of 90
// degrees cross(forward, up) is the zero vector, whose normalization is NaN, and past it the
// image turns upside down. One degree short of the pole keeps the basis well conditioned.
inline constexpr float kMaxPitch = 89.0f;
//< orbit

inline const ExtraFlag kCameraOrbitFlag{"--camera-orbit", "YAW,PITCH,DISTANCE",
                                        "start from this orbit of the scene's centre (degrees, degrees, world units)"};

glm::vec3 orbitEye(glm::vec3 centre, const Orbit& orbit);
// The orbit whose eye is `eye` (yaw 0 and pitch +-kMaxPitch where eye lies on the vertical
// through the centre; distance at least `minDistance`).
Orbit orbitThrough(glm::vec3 eye, glm::vec3 centre, float minDistance);
// "--camera-orbit yaw,pitch,distance" with yaw in [-360, 360], pitch in [-89, 89] and distance in
// [minDistance, maxDistance]; nothing when the flag is absent; UsageError naming the range.
std::optional<Orbit> orbitFlag(const Options& options, float minDistance, float maxDistance);
// The flag that gives this orbit back, to nine significant digits (a float's round trip).
std::string orbitFlagText(const Orbit& orbit);

// The camera a window steers. At home (nothing done yet, or R pressed) it is the chapter's own
// camera, which a chapter keeps computing as before, or the --camera-orbit start; the first drag
// or scroll starts from where that camera is.
class OrbitCamera {
  public:
    OrbitCamera(glm::vec3 centre, std::optional<Orbit> start, float minDistance, float maxDistance);

    // One frame: what the window's input asks (nothing headless, with no window), applied, and
    // once the input stops the flag that reproduces the view printed. `ownEye` is where the
    // chapter's own camera is this frame, where a first move begins when there is no start.
    void steer(Window* window, VkExtent2D extent, glm::vec3 ownEye);
    // One frame's input, applied; true when the view changed (steer's work, and the unit tests').
    bool apply(const ViewInput& input, VkExtent2D extent, glm::vec3 ownEye);
    // The eye and the point it looks at: the current orbit's, or the start's; nothing at home
    // without a start (the chapter's own camera then).
    std::optional<glm::vec3> eye() const;
    glm::vec3 centre() const { return centre_; }

  private:
    void reportWhenStill(bool moved);

    glm::vec3 home_, centre_;
    std::optional<Orbit> start_, current_;
    float minDistance_, maxDistance_;
    bool moving_ = false;
};

} // namespace vkt
