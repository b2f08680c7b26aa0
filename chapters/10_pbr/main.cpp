// Chapter 10: physically based shading of real scenes.
//
// Adds: scenes in JSON (scene.*) with built-in shapes, OBJ and glTF models (geometry.*, gltf.cpp);
// metallic-roughness materials with texture maps and normal mapping; point, spot and directional
// lights, an ambient term or an environment light with image-based lighting precomputed by
// compute shaders (environment.*); only the effects a scene uses compiled into its pipelines
// (effects.*); an HDR colour target (RGBA16F or RGBA32F), then a tone-map pass into the display
// image (renderer.*). --output-float writes the HDR target before tone mapping.
// Builds on chapters 01-09.
#include "app.hpp"
#include "overlay.hpp"
#include "renderer.hpp"
#include "untrusted.hpp"

#include <cstdio>

namespace {

const vkt::ChapterInfo kChapter{
    .name = "10_pbr",
    .summary = "Physically based shading: a JSON scene of spheres and models under analytic and image-based light.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags | vkt::kSceneFlags,
    .extraFlags = vkt::pbrFlags(),
};

//> main
void run(const vkt::Options& options) {
    // Files and flags first, before any Vulkan object: a bad scene is one clear error.
    vkt::Scene scene = vkt::loadPbrScene(options);
    const vkt::PbrSettings settings = vkt::pbrSettings(options);
    const std::string shaderDir = vkt::shaderDirectory(options);
    if (options.printPlan) { // the plan, and what each variant's shader keeps, without a GPU
        std::printf("%s", vkt::printableLines(vkt::pbrPlanReport(scene, settings, shaderDir)).c_str());
        return;
    }
    std::printf("%s\n", vkt::printableLines(vkt::sceneSummary(scene)).c_str());

    vkt::RenderApp app(kChapter, vkt::withOverlayTimings(options), vkt::pbrDeviceRequirements(settings));
    vkt::PbrRenderer renderer(app, scene, settings, shaderDir);
    // The pass times and the plan over the image (overlay.hpp: support, safe to skip).
    vkt::OverlaySwitch overlay(app, vkt::overlayWanted(options, !app.headless), kChapter.name,
                               [&] { return renderer.knobReport() + renderer.planReport(); });
    // In the constructor: the environment light's precomputation (again only when the quality
    // knob changes its sample counts). Then per frame: the PBR
    // pass, the tone map into the frame's image, and the present (or the headless read-back).
    while (const std::optional<vkt::Frame> frame = app.loop.begin()) {
        renderer.steer(*frame); // a window's drag, wheel or R moves the camera
        overlay.steer();        // O shows or hides the overlay
        // +, -, T, M or Q: what it rebuilt is printed, then the plan where T, M or Q changed it.
        if (const vkt::KnobTurn turn = renderer.turnKnobs(); turn != vkt::KnobTurn::None) {
            if (turn == vkt::KnobTurn::Plan) std::printf("%s", vkt::printableLines(renderer.planReport()).c_str());
            std::fflush(stdout); // for whoever watches the output of a run in a window
            overlay.refresh();
        }
        renderer.recordHdrPass(*frame);
        renderer.recordTonemapPass(*frame);
        overlay.record(*frame);
        renderer.recordFloatReadback(*frame);
        app.loop.end(*frame, vkt::renderPassResult(app.loop.finalLayout()));
    }
    if (const std::optional<uint64_t> n = renderer.fragmentInvocations())
        std::printf("fragment shader invocations in the HDR pass: %llu\n", static_cast<unsigned long long>(n.value()));
    app.finish(renderer.outputs()); // --output-float from the HDR image, the rest as chapter 03 writes them
}
//< main

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
