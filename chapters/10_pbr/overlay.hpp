// support: safe to skip on a first read. A live overlay, drawn after the tone map into the frame's
// image with Dear ImGui (Debian's libimgui-dev): each timed pass's GPU time and the CPU frame
// time, the medians of the last frames, and the plan's effects. Nothing here is a lesson; it
// reads what the frame loop's pass timer measured.
#pragma once

#include "frames.hpp"
#include "options.hpp"
#include "pass_target.hpp"
#include "shader.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vkt {

class RenderApp;

// --overlay on|off: on by default in a window, off headless.
inline const ExtraFlag kOverlayFlag{"--overlay", "on|off",
                                    "the live overlay of pass times and the plan (default: on in a window, off "
                                    "headless; O toggles it in a window)"};
// Whether the run starts with the overlay shown; a usage error (exit 2) for another value. Call
// before the frame loop exists, with whether the run will be windowed: the loop then times its
// passes every frame (Options::liveTimings).
bool overlayWanted(const Options& options, bool windowed);
// `options` with liveTimings set where the overlay can be shown: a run that opens a window (not
// --headless, and a display to open it on), unless --overlay off, and any run with --overlay on.
// Checks --overlay's value (exit 2).
Options withOverlayTimings(const Options& options);

// The overlay while it is shown: its own render pass (loading the tone map's result), ImGui's
// context, font atlas and buffers. All of it goes with the object, on every path out.
class Overlay {
  public:
    // `title` heads the panel.
    Overlay(RenderApp& app, std::string title);
    Overlay(const Overlay&) = delete;
    Overlay& operator=(const Overlay&) = delete;
    ~Overlay();
    // After the tone map, in the same command buffer; leaves the image as the tone map did.
    // `lines` (the knobs and the plan) follow the times.
    void record(const Frame& frame, const std::vector<std::string>& lines);

  private:
    RenderApp& app_;
    std::string title_;
    DescriptorPool pool_;
    std::optional<PassTarget> pass_;
    bool laidOut_ = false; // a frame was laid out before (the panel knows its size)
};

// The overlay of a run: built when shown, gone when hidden (O in a window), so that a hidden
// overlay records nothing and holds nothing.
class OverlaySwitch {
  public:
    // `report` gives the plan as --print-plan prints it (and a chapter's knobs), one panel line
    // per line, long ones cut short; it is called only while the overlay is shown (working out a
    // plan specializes every shader variant), and again by refresh().
    using Report = std::function<std::string()>;
    OverlaySwitch(RenderApp& app, bool shown, std::string title, Report report);
    // Before a frame's passes: O in the window shows or hides it (waiting for the GPU before it goes).
    void steer();
    // After a knob changed what the report says.
    void refresh();
    void record(const Frame& frame) {
        if (overlay_) overlay_->record(frame, lines_);
    }
    bool shown() const { return overlay_ != nullptr; }

  private:
    RenderApp& app_;
    std::string title_;
    Report report_;
    std::vector<std::string> lines_;
    std::unique_ptr<Overlay> overlay_;
};

} // namespace vkt
