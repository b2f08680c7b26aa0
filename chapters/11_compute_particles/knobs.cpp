// support: safe to skip on a first read. Chapter 11's knob at run time (particles.hpp): I in the
// window takes the next integrator, and only the update's pipeline, where the integrator is a
// specialization constant, is rebuilt.
#include "particles.hpp"

#include "app.hpp"

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>

namespace vkt {

bool turnParticleKnobs(RenderApp& app, ParticleScene& particles, ParticleSystem& system) {
    if (!app.window || !app.window->glfw.takePressed(GLFW_KEY_I)) return false;
    const auto start = std::chrono::steady_clock::now();
    // The next of euler, semi-implicit, verlet, rk4 and exact; exact has no closed form with an
    // attractor, so it is passed over then.
    do particles.integrator = Integrator((int(particles.integrator) + 1) % (int(Integrator::Exact) + 1));
    while (particles.integrator == Integrator::Exact && particles.forces.attractor);
    system.rebuildUpdate();
    std::printf("knob: integrator %s (I): the update pipeline rebuilt in %.1f ms, %zu SPIR-V instructions\n",
                integratorName(particles.integrator),
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count(),
                system.updateInstructions());
    std::fflush(stdout);
    return true;
}

std::string particleKnobReport(const ParticleScene& particles) {
    const std::string integrator = integratorName(particles.integrator);
    return "knob (the data: bench/results/2026-12-25-h100/accuracy11)\n  integrator " + integrator + " (I)" +
           measuredSetting("particle_integrators.csv", integrator + " x" + std::to_string(particles.substeps)) + "\n";
}

} // namespace vkt
