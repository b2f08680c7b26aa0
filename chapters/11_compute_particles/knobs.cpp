// support: safe to skip on a first read. Chapter 11's knobs at run time (particles.hpp): I in the
// window takes the next integrator, and only the update's pipeline, where the integrator is a
// specialization constant, is rebuilt. S takes the next number of substeps, which changes the
// run's step length, the unit that births, lives and the fade-in are counted in: what holds a
// count of steps is counted again in the new ones.
#include "particles.hpp"

#include "app.hpp"
#include "barriers.hpp"
#include "check.hpp"
#include "error.hpp"
#include "particle_access.hpp"
#include "untrusted.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace vkt {

namespace {

// The substeps after `n`: the next of 1, 2, 4 and 8, the settings the committed accuracy data
// measured; after 8 (or more), 1.
uint32_t nextSubsteps(uint32_t n) {
    for (const uint32_t s : {1u, 2u, 4u, 8u})
        if (s > n) return s;
    return 1;
}

// A count of steps (a wait below 0, a life above it) in steps `ratio` times as short: the nearest
// whole number, and a life at least one step, so that no particle dies of the change. 0 (waiting
// for its first wait, or dead) and a value that is not finite (the update respawns it) stay.
float inNewSteps(float steps, double ratio) {
    if (!std::isfinite(steps) || steps == 0.0f) return steps;
    const double scaled = std::round(std::fabs(double(steps)) * ratio);
    if (steps > 0.0f) return float(std::max(scaled, 1.0));
    return scaled == 0.0 ? 0.0f : -float(scaled); // a wait that ends now: born at the next step
}

} // namespace

void ParticleSystem::rescaleSteps(double ratio) {
    // The floats that hold steps: the w of member 0 (the wait or the life left) and of member 1
    // (the life at birth), the first and second vec4 of a particle in AoS. A copy to the host and
    // back, a chunk at a time (a whole number of particles), on the update's queue.
    const bool soa = scene_.layout == ParticleLayout::Soa;
    const VkDeviceSize chunk = VkDeviceSize(1u << 14) * sizeof(shared::Particle); // 768 KiB
    const VkDeviceSize each = soa ? bytes_ / 3 : bytes_;
    Buffer host = createBuffer(device_, std::min(chunk, std::max<VkDeviceSize>(each, 16)),
                               VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    constexpr BufferAccess kCopy{VK_PIPELINE_STAGE_2_COPY_BIT,
                                 VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT};
    for (size_t m = 0; m < (soa ? 2u : 1u); ++m)
        for (VkDeviceSize at = 0; at < each; at += chunk) {
            const VkDeviceSize n = std::min(chunk, each - at);
            submitter_.submitAndWait(updateFamily_, [&](VkCommandBuffer cmd) {
                acquireFromGraphics(cmd, kCopy); // what the last frame's draw gave back
                bufferBarrier(cmd, members_[m].handle,
                              {VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT}, kCopy);
                const VkBufferCopy out{at, 0, n};
                vkCmdCopyBuffer(cmd, members_[m].handle, host.handle, 1, &out);
                copyToHostBarrier(cmd);
            });
            auto* v = static_cast<glm::vec4*>(host.mapped);
            for (VkDeviceSize i = 0; i < n / sizeof(glm::vec4); ++i)
                if (soa || i % 3 != 2) v[i].w = inNewSteps(v[i].w, ratio); // AoS: not the colour
            submitter_.submitAndWait(updateFamily_, [&](VkCommandBuffer cmd) {
                const VkBufferCopy back{0, at, n}; // the host's writes are visible to it: the submission
                vkCmdCopyBuffer(cmd, host.handle, members_[m].handle, 1, &back);
                // The next frame's update, or (a frame of no step) its draw and copies.
                const BufferAccess& readers = compute_.empty() ? kReadersAccess : kCopyReadAccess;
                bufferBarrier(cmd, members_[m].handle, kCopy,
                              {kUpdateAccess.stage | readers.stage, kUpdateAccess.access | readers.access});
            });
        }
}

void ParticleSystem::changeStep(float step, const std::vector<shared::GpuEmitter>& emitters) {
    VK_CHECK(vkDeviceWaitIdle(device_.handle)); // no update or draw in flight may still use what changes
    rescaleSteps(double(step_) / double(step));
    step_ = step;
    stepChanged_ = true;
    uploadEmitters(emitters);
    createDrawPipeline();
}

bool turnParticleKnobs(RenderApp& app, ParticleScene& particles, ParticleSystem& system, StepClock& clock,
                       double nominal) {
    if (!app.window) return false;
    GlfwWindow& w = app.window->glfw;
    bool turned = false;
    if (w.takePressed(GLFW_KEY_I)) {
        const auto start = std::chrono::steady_clock::now();
        // The next of euler, semi-implicit, verlet, rk4 and exact; exact has no closed form with an
        // attractor, so it is passed over then.
        do particles.integrator = Integrator((int(particles.integrator) + 1) % (int(Integrator::Exact) + 1));
        while (particles.integrator == Integrator::Exact && particles.forces.attractor);
        system.rebuildUpdate();
        std::printf("knob: integrator %s (I): the update pipeline rebuilt in %.1f ms, %zu SPIR-V instructions\n",
                    integratorName(particles.integrator), msSince(start), system.updateInstructions());
        turned = true;
    }
    // The substeps: a frame of `nominal` seconds takes more (or fewer) steps, each shorter, so the
    // clock is made again, and the system counts its lives in the new step.
    if (w.takePressed(GLFW_KEY_S)) {
        const auto start = std::chrono::steady_clock::now();
        ParticleScene next = particles;
        next.substeps = nextSubsteps(particles.substeps);
        const StepClock nextClock(next, nominal);
        const float step = nextClock.nominal().steps ? nextClock.nominal().step : system.step();
        std::vector<shared::GpuEmitter> emitters;
        try {
            emitters = gpuEmitters(particles, step); // the one refusal: a life the new step cannot count
        } catch (const Error& e) {
            std::printf("knob: substeps %u (S) refused, the run keeps %u: %s\n", next.substeps, particles.substeps,
                        printable(e.what(), 300).c_str());
            std::fflush(stdout);
            return turned;
        }
        system.changeStep(step, emitters); // any other error ends the run, as it would at the start
        particles.substeps = next.substeps;
        clock = nextClock;
        std::printf("knob: substeps %u (S): steps of %.9g s, %u a frame; the particles' waits and lives counted "
                    "again, the emitters uploaded and the draw rebuilt in %.1f ms\n",
                    particles.substeps, double(step), nextClock.nominal().steps, msSince(start));
        turned = true;
    }
    std::fflush(stdout);
    return turned;
}

std::string particleKnobReport(const ParticleScene& particles) {
    const std::string integrator = integratorName(particles.integrator);
    const std::string substeps = std::to_string(particles.substeps);
    return "knobs (the data: bench/results/2026-12-25-h100/accuracy11)\n  integrator " + integrator + " (I), " +
           substeps + " substep(s) (S)" + measuredSetting("particle_integrators.csv", integrator + " x" + substeps) +
           "\n";
}

} // namespace vkt
