// Fuzzes chapter 11's part of a scene file: the particles, their emitters and forces, read through
// chapter 10's scene parser, and the step plan they give.
#include "emitters.hpp"
#include "error.hpp"
#include "fuzz_input.hpp"

#include <cmath>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        vkt::ParticleScene particles;
        const vkt::SceneExtension extension = vkt::particleExtension(particles);
        vkt::loadScene(vkt::fuzz::writeInput(data, size, ".json"), &extension);
        if (particles.count > vkt::kMaxParticles || particles.emitters.size() > vkt::kMaxEmitters) __builtin_trap();
        if (particles.count > 0 && particles.emitters.empty()) __builtin_trap();
        for (const vkt::Emitter& e : particles.emitters)
            if (!(e.lifeMin <= e.lifeMax) || !(e.lifeMax <= vkt::kMaxLife)) __builtin_trap();
        for (const double seconds : {0.0, 1.0 / 60, 0.5, 10.0, 1e9}) {
            const vkt::StepPlan plan = vkt::stepsFor(particles, seconds);
            if (plan.steps > vkt::kMaxSubsteps || !std::isfinite(plan.step) || plan.step > particles.maxStep * 1.0001f)
                __builtin_trap();
        }
    } catch (const vkt::Error&) {
    }
    return 0;
}
