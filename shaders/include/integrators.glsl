// Chapter 11: the forces on a particle and five ways to step it through time. The includer
// declares the constants that say which forces exist (HAS_GRAVITY, HAS_DRAG, HAS_ATTRACTOR,
// HAS_GROUND, as specialization constants, so that absent forces are compiled out) and uses
// `ParticlePush` from shared.h for their parameters. The numerics harness includes it too.
#ifndef VKT_INTEGRATORS_GLSL
#define VKT_INTEGRATORS_GLSL

#define kIntegratorEuler 0
#define kIntegratorSemiImplicit 1
#define kIntegratorVerlet 2
#define kIntegratorRk4 3
#define kIntegratorExact 4

//> acceleration
// The position-dependent forces: constant gravity and a point mass. The attractor's pull is
// softened (Plummer): at the centre itself it is 0/0 without softening, which the update
// catches (a non-finite particle respawns) rather than hides.
vec3 acceleration(ParticlePush p, vec3 x) {
    vec3 a = vec3(0.0);
    if (HAS_GRAVITY) a += p.gravity;
    if (HAS_ATTRACTOR) {
        const vec3 d = p.attractor - x;
        const float r2 = dot(d, d) + p.softening2;
        a += p.strength * d / (r2 * sqrt(r2));
    }
    return a;
}
//< acceleration

// The closed form with drag needs s = (1 - e^(-u)) / k and q = (h - s) / k, u = k h. Both
// cancel catastrophically as u -> 0, so below u = 0.1 they come from their series (the first
// omitted term is under 2e-8 relative there); above, the direct form loses at most ~2e-6.
vec2 decayIntegrals(float k, float h) {
    const float u = k * h;
    if (u < 0.1) {
        const float s = h * (1.0 - u * (1.0 / 2.0 - u * (1.0 / 6.0 - u * (1.0 / 24.0 - u / 120.0))));
        const float q = h * h * (1.0 / 2.0 - u * (1.0 / 6.0 - u * (1.0 / 24.0 - u * (1.0 / 120.0 - u / 720.0))));
        return vec2(s, q);
    }
    const float s = (1.0 - exp(-u)) / k;
    return vec2(s, (h - s) / k);
}

//> integrators
// One step of length h. Linear drag is not a force the integrators approximate: its effect over
// a step is exactly v -> v e^(-k h), which no step size can destabilise. It is split in halves
// around the step (Strang splitting): applied wholly after, the splitting alone would make every
// integrator first order.
void integrate(ParticlePush p, int integrator, float h, inout vec3 x, inout vec3 v) {
    const float halfDecay = HAS_DRAG && integrator != kIntegratorExact ? exp(-0.5 * p.drag * h) : 1.0;
    v *= halfDecay;
    if (integrator == kIntegratorEuler) { // the guide's: position from the old velocity
        const vec3 a = acceleration(p, x);
        x += v * h;
        v += a * h;
    } else if (integrator == kIntegratorSemiImplicit) { // velocity first, then position from it
        v += acceleration(p, x) * h;
        x += v * h;
    } else if (integrator == kIntegratorVerlet) { // velocity Verlet: second order, symplectic
        const vec3 a0 = acceleration(p, x);
        x += v * h + 0.5 * a0 * h * h;
        v += 0.5 * (a0 + acceleration(p, x)) * h;
    } else if (integrator == kIntegratorRk4) { // classical Runge-Kutta on (x, v)
        const vec3 a1 = acceleration(p, x);
        const vec3 v2 = v + 0.5 * h * a1, a2 = acceleration(p, x + 0.5 * h * v);
        const vec3 v3 = v + 0.5 * h * a2, a3 = acceleration(p, x + 0.5 * h * v2);
        const vec3 v4 = v + h * a3, a4 = acceleration(p, x + h * v3);
        x += h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4);
        v += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    } else { // exact, for constant gravity with linear drag (the plan allows it only then)
        if (HAS_DRAG && p.drag > 0.0) {
            const vec2 sq = decayIntegrals(p.drag, h);
            const vec3 g = HAS_GRAVITY ? p.gravity : vec3(0.0);
            // x(h) = x + g h / k + (v - g / k) s, rearranged so that k -> 0 stays exact:
            x += v * sq.x + g * sq.y;
            v = v * exp(-p.drag * h) + g * sq.x;
            return; // drag is in the closed form already
        }
        const vec3 g = HAS_GRAVITY ? p.gravity : vec3(0.0);
        x += v * h + 0.5 * g * h * h;
        v += g * h;
        return;
    }
    v *= halfDecay;
}
//< integrators

//> ground
// The ground plane: a particle below it is put back above by the restitution's share of how far
// it went under, and its downward speed is reflected and scaled by the same share.
void collideGround(ParticlePush p, inout vec3 x, inout vec3 v) {
    if (HAS_GROUND && x.y < p.groundHeight) {
        x.y = p.groundHeight + (p.groundHeight - x.y) * p.restitution;
        if (v.y < 0.0) v.y = -v.y * p.restitution;
    }
}
//< ground

#endif
