// Tests: chapter 11's particle physics in double precision, written from the formulas (not from
// the shaders): the forces, the five integrators and the ground. tests/particles/reference.cpp
// runs whole simulations with it; tests/numerics checks single steps of the GLSL against it.
#pragma once

#include <glm/glm.hpp>

#include <cmath>

namespace vkt::test {

struct Physics {
    bool gravityOn = false, dragOn = false, attractorOn = false, groundOn = false;
    glm::dvec3 gravity{0.0};
    double drag = 0.0; // k: dv/dt = -k v
    glm::dvec3 attractor{0.0};
    double strength = 0.0;   // G M
    double softening2 = 0.0; // Plummer: a = G M d / (|d|^2 + eps^2)^(3/2)
    double groundHeight = 0.0, restitution = 0.0;

    glm::dvec3 acceleration(const glm::dvec3& x) const {
        glm::dvec3 a(0.0);
        if (gravityOn) a += gravity;
        if (attractorOn) {
            const glm::dvec3 d = attractor - x;
            const double r2 = glm::dot(d, d) + softening2;
            a += strength * d / (r2 * std::sqrt(r2));
        }
        return a;
    }

    // integrator: 0 explicit Euler, 1 semi-implicit Euler, 2 velocity Verlet, 3 RK4, 4 exact
    // (constant gravity and linear drag in closed form). Drag otherwise as the exact decay e^(-k h),
    // half before the step and half after (Strang splitting).
    void step(int integrator, double h, glm::dvec3& x, glm::dvec3& v) const {
        const double k = dragOn ? drag : 0.0;
        const double halfDecay = integrator == 4 ? 1.0 : std::exp(-0.5 * k * h);
        v *= halfDecay;
        switch (integrator) {
        case 0: {
            const glm::dvec3 a = acceleration(x);
            x += v * h;
            v += a * h;
            break;
        }
        case 1:
            v += acceleration(x) * h;
            x += v * h;
            break;
        case 2: {
            const glm::dvec3 a0 = acceleration(x);
            x += v * h + 0.5 * a0 * h * h;
            v += 0.5 * (a0 + acceleration(x)) * h;
            break;
        }
        case 3: {
            const glm::dvec3 k1v = acceleration(x), k1x = v;
            const glm::dvec3 k2v = acceleration(x + 0.5 * h * k1x), k2x = v + 0.5 * h * k1v;
            const glm::dvec3 k3v = acceleration(x + 0.5 * h * k2x), k3x = v + 0.5 * h * k2v;
            const glm::dvec3 k4v = acceleration(x + h * k3x), k4x = v + h * k3v;
            x += h / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
            break;
        }
        default: { // the closed form over h; std::expm1 keeps (1 - e^(-k h)) / k exact as k h -> 0
            const glm::dvec3 g = gravityOn ? gravity : glm::dvec3(0.0);
            if (k > 0.0) {
                const double s = -std::expm1(-k * h) / k;
                const double q = (h - s) / k; // cancels only where h - s is below double's resolution
                x += v * s + g * (k * h < 1e-4 ? h * h * (0.5 - k * h / 6.0) : q);
                v = v * std::exp(-k * h) + g * s;
            } else {
                x += v * h + 0.5 * g * h * h;
                v += g * h;
            }
            return;
        }
        }
        v *= halfDecay;
    }

    void ground(glm::dvec3& x, glm::dvec3& v) const {
        if (!groundOn || !(x.y < groundHeight)) return;
        x.y = groundHeight + (groundHeight - x.y) * restitution;
        if (v.y < 0.0) v.y = -v.y * restitution;
    }
};

} // namespace vkt::test
