// Chapter 11: compute particles in the physically based scene, the full renderer.
//
// Adds: a scene's particle emitters and forces (emitters.*), their update by a compute shader
// over a storage buffer with a choice of integrators and substeps, and their draw from that
// buffer inside chapter 10's HDR pass, with the barriers between the two (particles.*).
// Builds on chapters 01-10.
#include "app.hpp"
#include "emitters.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "overlay.hpp"
#include "particles.hpp"
#include "renderer.hpp"
#include "untrusted.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

namespace {

std::vector<vkt::ExtraFlag> chapterFlags() {
    std::vector<vkt::ExtraFlag> flags = vkt::pbrFlags();
    for (const vkt::ExtraFlag& f : vkt::particleFlags()) flags.push_back(f);
    return flags;
}

const vkt::ChapterInfo kChapter{
    .name = "11_compute_particles",
    .summary = "Particles simulated by a compute shader and drawn in the physically based scene: the full renderer.",
    .groups = vkt::kDeviceFlags | vkt::kRenderFlags | vkt::kSceneFlags,
    .extraFlags = chapterFlags(),
};

// Every particle's state as rows of JSON numbers, written as text: as a JSON value of the library,
// a million particles would take gigabytes. A number is the float's shortest exact decimal; a
// value that is not finite is null, as the library writes it.
std::string particlesText(const std::vector<vkt::ParticleState>& particles) {
    std::string out = "[";
    char number[32];
    for (size_t i = 0; i < particles.size(); ++i) {
        out += i ? ",\n  [" : "\n  [";
        const vkt::ParticleState& p = particles[i];
        for (int c = 0; c < 12; ++c) {
            const double d = (c < 4 ? p.positionLife : c < 8 ? p.velocity : p.colour)[c % 4];
            const char* end = std::isfinite(d) ? std::to_chars(number, number + sizeof number, d).ptr
                                               : std::copy_n("null", 4, number);
            out.append(c ? ", " : "").append(number, size_t(end - number));
        }
        out += "]";
    }
    return out + "\n]";
}

// --start-tick: the step counter's first value, up to 2^53 (10^6 frames' worth and far beyond).
uint64_t startTick(const vkt::Options& options) {
    if (!options.has("--start-tick")) return 0;
    const std::optional<uint64_t> t = vkt::parseUnsigned(options.value("--start-tick", "")); // exactly: no rounding
    if (!t || *t > (uint64_t(1) << 53))
        throw vkt::UsageError("--start-tick expects a whole number from 0 to 2^53 (9007199254740992), got " +
                              vkt::quote(options.value("--start-tick", ""), 120, '\''));
    return *t;
}

vkt::UpdateQueue updateQueue(const vkt::Options& options) {
    const std::string q = options.value("--update-queue", "graphics");
    if (q == "graphics") return vkt::UpdateQueue::Graphics;
    if (q == "compute") return vkt::UpdateQueue::Compute;
    throw vkt::UsageError("--update-queue expects graphics or compute, got " + vkt::quote(q, 120, '\''));
}

//> main
void run(const vkt::Options& options) {
    // Files and flags first: the scene with its particles, then what the command line changes.
    vkt::ParticleScene particles;
    const vkt::SceneExtension extension = vkt::particleExtension(particles);
    vkt::Scene scene = vkt::loadPbrScene(options, &extension, vkt::buildDirectory() + "/assets/scenes/particles.json");
    vkt::applyParticleFlags(options, particles);
    const vkt::PbrSettings settings = vkt::pbrSettings(options);
    const vkt::ParticlePlan plan = vkt::makeParticlePlan(particles);
    const double nominal = options.dt.value_or(1.0 / 60);
    vkt::StepClock clock(particles, nominal);
    vkt::ParticleOptions particleOptions{.queue = updateQueue(options),
                                         .workgroup = options.uintValue("--workgroup", 256, 1, 1u << 30),
                                         .workgroupGiven = options.has("--workgroup"),
                                         .startTick = startTick(options),
                                         .step = clock.nominal().steps ? clock.nominal().step : 1.0f / 60.0f,
                                         .compareBandwidth = options.has("--compare-bandwidth"),
                                         .snapshotEvery = options.uintValue("--dump-every", 0, 1, 1u << 30)};
    const std::string dumpPath = options.value("--dump-particles", "");
    if (particleOptions.snapshotEvery > 0 && dumpPath.empty())
        throw vkt::UsageError("--dump-every needs --dump-particles");
    if (!dumpPath.empty() && particles.count > vkt::kMaxDumpedParticles) // every particle, or none
        throw vkt::UsageError("--dump-particles writes at most " + std::to_string(vkt::kMaxDumpedParticles) +
                              " particles, and the run has " + std::to_string(particles.count));
    const std::string shaderDir = vkt::shaderDirectory(options);
    if (options.printPlan) {
        std::printf("%s", vkt::printableLines(vkt::pbrPlanReport(scene, settings, shaderDir) +
                                              vkt::particlePlanReport(particles, plan))
                              .c_str());
        return;
    }
    std::printf(
        "%s", vkt::printableLines(vkt::sceneSummary(scene) + "\n" + vkt::particlePlanReport(particles, plan)).c_str());

    vkt::RenderApp app(kChapter, vkt::withOverlayTimings(options), vkt::pbrDeviceRequirements(settings));
    vkt::PbrRenderer renderer(app, scene, settings, shaderDir);
    std::optional<vkt::ParticleSystem> system;
    if (particles.count > 0) {
        particleOptions.timed = app.options.liveTimings || !options.timings.empty(); // the compute queue's passes too
        system.emplace(app.device, particles, plan, particleOptions, shaderDir, renderer.pipelineCache(),
                       renderer.hdrPass(), renderer.samples());
        std::printf("particle update: %u invocations per workgroup, %zu SPIR-V instructions, %.1f MiB of particles\n",
                    system->workgroup(), system->updateInstructions(), double(system->bytes()) / (1 << 20));
        std::printf("%s", system->queueReport().c_str());
    }
    // The pass times and both plans over the image (chapter 10's overlay.hpp: support, safe to skip).
    vkt::OverlaySwitch overlay(app, vkt::overlayWanted(options, !app.headless), kChapter.name, [&] {
        return vkt::particleKnobReport(particles) + renderer.planReport() + vkt::particlePlanReport(particles, plan);
    }); // the knob, then both plans

    //> frame
    // Each frame: the update in compute, then the scene and the particles in the HDR pass. The
    // frame's time is stepped in the run's fixed step, no longer than the scene's max_step.
    double previous = 0.0;
    while (const std::optional<vkt::Frame> frame = app.loop.begin()) {
        const double seconds = options.dt ? *options.dt : frame->number == 0 ? 1.0 / 60.0 : frame->seconds - previous;
        previous = frame->seconds;
        renderer.steer(*frame); // a window's drag, wheel or R moves the camera
        overlay.steer();        // O shows or hides the overlay
        if (system && vkt::turnParticleKnobs(app, particles, *system, clock, nominal)) { // I, S: the plan again
            std::printf("%s", vkt::printableLines(vkt::particlePlanReport(particles, plan)).c_str());
            std::fflush(stdout); // for whoever watches the output of a run in a window
            overlay.refresh();
        }
        if (!system) {
            const vkt::ImageState last = renderer.record(*frame, {});
            overlay.record(*frame); // leaves the image as the tone map did
            app.loop.end(*frame, last);
            continue;
        }
        system->collect(app.loop, frame->slot);
        system->recordUpdate(app.loop, *frame, clock.advance(seconds));
        const vkt::ImageState last =
            renderer.record(*frame, [&](const vkt::PbrRenderer::PassContext& pass) { system->recordDraw(pass); });
        overlay.record(*frame);
        app.loop.end(*frame, last, system->endFrame(*frame));
    }
    //< frame
    if (system) system->collectAll(app.loop); // the last frames' snapshots and compute-queue timings
    if (const std::optional<uint64_t> n = renderer.fragmentInvocations())
        std::printf("fragment shader invocations in the HDR pass: %llu\n", static_cast<unsigned long long>(n.value()));

    std::vector<vkt::OutputFile> outputs; // written with --output and the others, all or nothing
    if (!dumpPath.empty()) {
        // The state as the GPU left it, with what the reference needs to repeat the run (its
        // frames all have --dt's steps), unless the substeps knob changed the step: then "steps"
        // counts steps of more than one length, and "step" and "frame_steps" are the last ones.
        const vkt::StepPlan frameSteps = clock.nominal();
        const nlohmann::json head{{"integrator", vkt::integratorName(particles.integrator)},
                                  {"count", particles.count},
                                  {"steps", system ? system->steps() - particleOptions.startTick : 0},
                                  {"start_tick", particleOptions.startTick},
                                  {"frame_steps", particles.count ? frameSteps.steps : 0u},
                                  {"step", particles.count ? frameSteps.step : 0.0f},
                                  {"step_changed", system && system->stepChanged()}};
        // The snapshots (taken before the final read-back), each written as text, as the particles
        // are: particlesText's rows, not a JSON value of the library.
        std::string snapshots;
        if (system)
            for (const vkt::ParticleSnapshot& s : system->takeSnapshots(app.loop))
                snapshots += std::string(snapshots.empty() ? "\n  " : ",\n  ") +
                             "{\"frame\": " + nlohmann::json(s.frame).dump() +
                             ", \"steps\": " + nlohmann::json(s.steps).dump() +
                             ", \"step\": " + nlohmann::json(s.step).dump() +
                             ", \"particles\": " + particlesText(s.particles) + "}";
        // The fields above as the library writes them, without the closing brace, then the rest.
        std::string text = head.dump(1);
        text.erase(text.rfind('\n'));
        text += ",\n \"particles\": " +
                particlesText(system ? system->readBack(particles.count) : std::vector<vkt::ParticleState>{}) +
                ",\n \"snapshots\": [" + snapshots + "]\n}\n";
        outputs.push_back({dumpPath, {text.begin(), text.end()}});
    }
    for (vkt::OutputFile& f : renderer.outputs()) outputs.push_back(std::move(f));
    app.finish(std::move(outputs));
}
//< main

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kChapter, run);
}
