// support: safe to skip on a first read. The live overlay (overlay.hpp): ImGui's Vulkan backend
// drawing a panel of text into the frame's image, in a render pass of its own after the tone map.
#include "overlay.hpp"

#include "check.hpp"
#include "descriptors.hpp"
#include "error.hpp"
#include "glfw_window.hpp"
#include "render_app.hpp"
#include "submitter.hpp"
#include "untrusted.hpp"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace vkt {

namespace {

constexpr size_t kRecentFrames = 60; // the medians are of this many frames

void checkBackendResult(VkResult result) {
    if (result < 0) throwVkError(result, "Dear ImGui's Vulkan backend", __FILE__, __LINE__);
}

// The tone map's pass with its result loaded instead of cleared: the panel is drawn over it, and
// the image is left in the layout and with the dependency the tone map's pass leaves it in. The
// incoming dependency is colourPass's as it is: colour writes before it (the tone map's) made
// visible to colour reads and writes (the load and the panel).
RenderPassDesc overPass(VkFormat format, VkImageLayout finalLayout) {
    RenderPassDesc d = colourPass(format, finalLayout);
    d.attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    d.attachments[0].initialLayout = finalLayout;
    return d;
}

} // namespace

bool overlayWanted(const Options& options, bool windowed) {
    const std::string value = options.value(kOverlayFlag.name, windowed ? "on" : "off");
    if (value != "on" && value != "off") throw UsageError("--overlay expects on or off, not " + quote(value));
    return value == "on";
}

Options withOverlayTimings(const Options& options) {
    Options timed = options;
    // Windowed as RenderApp decides it (useHeadless): not --headless, and a display to open on.
    const bool windowed = !options.headless && displayAvailable();
    const bool on = overlayWanted(options, windowed); // a bad value fails here, before any Vulkan object
    timed.liveTimings = on || (windowed && options.value(kOverlayFlag.name, "") != "off");
    return timed;
}

Overlay::Overlay(RenderApp& app, std::string title) : app_(app), title_(std::move(title)) {
    const VkDevice device = app_.device.handle;
    // One combined image sampler: the font atlas's, which the backend allocates a set for (and
    // never frees: the pool goes with the overlay).
    pool_ = createPoolFor(device,
                          {{.binding = 0,
                            .descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                            .descriptorCount = 1,
                            .stageFlags = VK_SHADER_STAGE_FRAGMENT_BIT}},
                          1);
    // ImGui 1.86's backend takes a render pass (it predates dynamic rendering), so this pass is
    // one whatever --dynamic-rendering says.
    pass_.emplace(device, overPass(app_.loop.format(), app_.loop.finalLayout()), false);

    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini: a run writes only the files it was asked for
    io.LogFilename = nullptr;
    ImGui::StyleColorsDark();
    // Its vertex and index buffers are one set per call of RenderDrawData in turn, reused after
    // ImageCount calls: at least as many as frames in flight, so none is rewritten while in use.
    ImGui_ImplVulkan_InitInfo info{.Instance = app_.instance.handle,
                                   .PhysicalDevice = app_.device.physical,
                                   .Device = device,
                                   .QueueFamily = app_.device.families.graphics,
                                   .Queue = app_.device.graphics,
                                   .PipelineCache = VK_NULL_HANDLE,
                                   .DescriptorPool = pool_.handle,
                                   .Subpass = 0,
                                   .MinImageCount = kFramesInFlight,
                                   .ImageCount = kFramesInFlight,
                                   .MSAASamples = VK_SAMPLE_COUNT_1_BIT,
                                   .Allocator = nullptr,
                                   .CheckVkResultFn = checkBackendResult};
    try {
        if (!ImGui_ImplVulkan_Init(&info, pass_->renderPass()))
            throw Error("Dear ImGui's Vulkan backend did not start");
        Submitter submitter(app_.device);
        submitter.submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects(); // the staging buffer, once the upload has finished
    } catch (...) {
        // The backend keeps its state in the context once Init has begun, also when a Vulkan call
        // of its own threw through checkBackendResult: it is shut down then too.
        if (ImGui::GetIO().BackendRendererUserData) ImGui_ImplVulkan_Shutdown();
        ImGui::DestroyContext();
        throw;
    }
}

Overlay::~Overlay() {
    app_.loop.waitIdle(); // a frame in flight may still draw with the atlas and buffers
    ImGui_ImplVulkan_Shutdown();
    ImGui::DestroyContext();
}

void Overlay::record(const Frame& frame, const std::vector<std::string>& lines) {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(float(frame.extent.width), float(frame.extent.height));
    io.DeltaTime = 1.0f / 60.0f; // nothing here animates
    // A panel that sizes itself is measured in its first frame and drawn from the second, so the
    // first frame of an overlay is laid out twice: a one-frame headless run shows it too.
    for (int layout = 0; layout < (laidOut_ ? 1 : 2); ++layout) {
        ImGui_ImplVulkan_NewFrame();
        ImGui::NewFrame();
        ImGui::SetNextWindowPos(ImVec2(8, 8));
        ImGui::SetNextWindowBgAlpha(0.65f);
        ImGui::Begin(title_.c_str(), nullptr,
                     ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs |
                         ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoFocusOnAppearing |
                         ImGuiWindowFlags_NoNav);
        ImGui::TextUnformatted(title_.c_str());
        const FrameTimings::Recent recent = app_.loop.harness().recentTimes(kRecentFrames);
        if (recent.gpuMs.empty()) { // the first frames, before a frame's timestamps have been read back
            ImGui::TextUnformatted("no frame timed yet");
        } else {
            ImGui::Text("median of the last %zu frames", kRecentFrames);
            ImGui::Text("%-16s %8.3f ms", "CPU frame", recent.cpuMs);
            for (const auto& [pass, ms] : recent.gpuMs) ImGui::Text("%-16s %8.3f ms GPU", pass.c_str(), ms);
        }
        ImGui::Separator();
        for (const std::string& line : lines) ImGui::TextUnformatted(line.c_str());
        if (!app_.loop.headless()) ImGui::TextUnformatted("O: overlay  R: reset view  Esc: quit");
        ImGui::End();
        ImGui::Render();
    }
    laidOut_ = true;

    app_.loop.beginPass(frame, "overlay pass");
    pass_->begin(app_.loop, frame.cmd, frame.imageIndex, {frame.image, frame.view}, frame.extent, {});
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), frame.cmd);
    pass_->end(frame.cmd);
    app_.loop.endPass(frame);
}

OverlaySwitch::OverlaySwitch(RenderApp& app, bool shown, std::string title, Report report)
    : app_(app), title_(std::move(title)), report_(std::move(report)) {
    if (shown) {
        overlay_ = std::make_unique<Overlay>(app_, title_);
        refresh();
    }
}

void OverlaySwitch::refresh() {
    lines_.clear();
    if (!overlay_) return;                                // worked out again when it is shown
    constexpr size_t kWidest = 60;                        // characters of a panel line
    const std::string report = printableLines(report_()); // names from the scene file, escaped as on the terminal
    size_t start = 0;
    while (start < report.size()) {
        const size_t end = std::min(report.find('\n', start), report.size());
        std::string line = report.substr(start, end - start);
        if (line.size() > kWidest) line = line.substr(0, kWidest - 3) + "...";
        if (!line.empty()) lines_.push_back(std::move(line));
        start = end + 1;
    }
}

void OverlaySwitch::steer() {
    if (!app_.window || !app_.window->glfw.takePressed(GLFW_KEY_O)) return;
    if (overlay_) {
        overlay_.reset();
    } else {
        overlay_ = std::make_unique<Overlay>(app_, title_);
        refresh();
    }
    std::printf("overlay %s (O)\n", overlay_ ? "on" : "off");
    std::fflush(stdout);
}

} // namespace vkt
