// Tests: the true motion of a particle under chapter 11's forces (constant gravity, linear drag, a
// softened point mass), integrated in double with the Dormand-Prince 5(4) method (Dormand and
// Prince 1980; Hairer, Norsett and Wanner, "Solving Ordinary Differential Equations I", II.5),
// an adaptive embedded Runge-Kutta pair of order 5 with an error estimate of order 4. It shares
// nothing with the shader's integrators: drag is a force in the equations here, not a split
// decay, and the step size is chosen by the error estimate. With a tolerance of 1e-13 its error
// over a few orbits stays near 1e-11, far below the float integrators' (1e-7 at best).
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace vkt::test {

struct Forces {
    glm::dvec3 gravity{0.0};
    double drag = 0.0; // dv/dt = -k v
    bool attractorOn = false;
    glm::dvec3 attractor{0.0};
    double strength = 0.0, softening2 = 0.0; // G M, eps^2 (Plummer)

    // dv/dt for the state (x, v).
    glm::dvec3 dvdt(const glm::dvec3& x, const glm::dvec3& v) const {
        glm::dvec3 a = gravity - drag * v;
        if (attractorOn) {
            const glm::dvec3 d = attractor - x;
            const double r2 = glm::dot(d, d) + softening2;
            a += strength * d / (r2 * std::sqrt(r2));
        }
        return a;
    }
};

// Advances (x, v) by time t. Returns false if the step size collapsed (a singular orbit).
inline bool trueMotion(const Forces& f, double t, glm::dvec3& x, glm::dvec3& v, double tolerance = 1e-13) {
    // The Butcher tableau of Dormand-Prince 5(4); b is the fifth-order solution (FSAL), e = b - b*.
    constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
    constexpr double a21 = 1.0 / 5;
    constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
    constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
    constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
    constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                     a65 = -5103.0 / 18656;
    constexpr double b1 = 35.0 / 384, b3 = 500.0 / 1113, b4 = 125.0 / 192, b5 = -2187.0 / 6784, b6 = 11.0 / 84;
    constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200, e6 = 22.0 / 525,
                     e7 = -1.0 / 40;
    (void)c2, (void)c3, (void)c4, (void)c5; // autonomous: the stages' times are not needed
    struct Y {
        glm::dvec3 x, v;
    };
    auto rate = [&](const Y& y) { return Y{y.v, f.dvdt(y.x, y.v)}; };
    auto plus = [](const Y& y, double h, std::initializer_list<std::pair<double, const Y*>> terms) {
        Y out = y;
        for (const auto& [w, k] : terms) {
            out.x += h * w * k->x;
            out.v += h * w * k->v;
        }
        return out;
    };
    Y y{x, v};
    double done = 0.0, h = std::min(t, 1e-3);
    Y k1 = rate(y);
    int steps = 0;
    while (done < t) {
        if (++steps > 50000000 || h < 1e-14 * std::max(1.0, t)) return false;
        h = std::min(h, t - done);
        const Y k2 = rate(plus(y, h, {{a21, &k1}}));
        const Y k3 = rate(plus(y, h, {{a31, &k1}, {a32, &k2}}));
        const Y k4 = rate(plus(y, h, {{a41, &k1}, {a42, &k2}, {a43, &k3}}));
        const Y k5 = rate(plus(y, h, {{a51, &k1}, {a52, &k2}, {a53, &k3}, {a54, &k4}}));
        const Y k6 = rate(plus(y, h, {{a61, &k1}, {a62, &k2}, {a63, &k3}, {a64, &k4}, {a65, &k5}}));
        const Y next = plus(y, h, {{b1, &k1}, {b3, &k3}, {b4, &k4}, {b5, &k5}, {b6, &k6}});
        const Y k7 = rate(next);
        const Y err = plus(Y{glm::dvec3(0.0), glm::dvec3(0.0)}, h,
                           {{e1, &k1}, {e3, &k3}, {e4, &k4}, {e5, &k5}, {e6, &k6}, {e7, &k7}});
        // The error in units of the tolerance, mixed absolute and relative, per component.
        double worst = 0.0;
        for (int i = 0; i < 3; ++i) {
            worst = std::max(worst, std::fabs(err.x[i]) / (tolerance * (1.0 + std::fabs(next.x[i]))));
            worst = std::max(worst, std::fabs(err.v[i]) / (tolerance * (1.0 + std::fabs(next.v[i]))));
        }
        if (worst <= 1.0) {
            done += h;
            y = next;
            k1 = k7;
        }
        h *= std::clamp(0.9 * std::pow(std::max(worst, 1e-10), -0.2), 0.2, 5.0);
    }
    x = y.x;
    v = y.v;
    return true;
}

} // namespace vkt::test
