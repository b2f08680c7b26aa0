// Chapter 11's physics checked against references that do not share its code: the closed form
// of a projectile (with and without linear drag), the true motion (Dormand-Prince 5(4) in double)
// for the order of convergence, energy along an orbit, and where particles must appear in the
// image; births and deaths counted in whole steps, exactly. `integrate` is a transcription
// check, not an independent oracle: the same integrators written again in double from their
// formulas (physics_reference.hpp), so that the GPU's state must equal theirs to float rounding.
// It reads a scene (for the emitters and forces) and the state that `11_compute_particles
// --dump-particles` wrote.
//
//   particle_reference integrate SCENE DUMP [--tolerance T]      GPU state = the transcription in double
//   particle_reference closed-form SCENE DUMP [--expect-max E]   projectile against the closed form
//   particle_reference order SCENE DUMP_H DUMP_H2 DUMP_H4 --order P
//                                       the order against the true motion (Dormand-Prince 5(4)), P +- 0.3
//   particle_reference energy SCENE DUMP --max-drift D | --min-growth G [--max-momentum-drift M]
//   particle_reference finite DUMP                               every value finite
//   particle_reference same-events DUMP_A DUMP_B                 the same births and deaths in both
//   particle_reference occlusion SCENE PFM                       visible and hidden particles
#include "../tools/pfm.hpp"
#include "dormand_prince.hpp"
#include "emitters.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "physics_reference.hpp"
#include "scene.hpp"

#include <nlohmann/json.hpp>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using glm::dvec3;
using Json = nlohmann::json;

struct State {
    dvec3 x{0.0}, v{0.0};
    int64_t life = 0; // steps left; < 0: steps to wait for the first birth
    int64_t born = 0; // the life it was born with (steps)
    bool bornOnce = false;
};

Json readJson(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw vkt::Error(path + ": cannot open");
    std::stringstream text;
    text << in.rdbuf();
    Json dump = Json::parse(text.str());
    // A run whose step the substeps knob changed has steps of more than one length: "steps" and
    // "step" do not describe it, and no reference here repeats it.
    if (dump.is_object() && dump.value("step_changed", false))
        throw vkt::Error(path + ": the run changed its step length (the substeps knob): it cannot be repeated");
    return dump;
}

struct Setup {
    vkt::ParticleScene particles;
};

// The scene's particles, with what the run changed on the command line (the dump says).
Setup readScene(const std::string& path, const Json& dump) {
    Setup s;
    const vkt::SceneExtension ext = vkt::particleExtension(s.particles);
    vkt::loadScene(path, &ext);
    s.particles.integrator = vkt::parseIntegrator(dump["integrator"].get<std::string>());
    s.particles.substeps = dump["frame_steps"].get<uint32_t>();
    return s;
}

// ---- the reference, from the formulas ----

// PCG hash (Jarzynski and Olano 2020), 32-bit unsigned arithmetic.
uint32_t pcg(uint32_t v) {
    const uint32_t state = v * 747796405u + 2891336453u;
    const uint32_t word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}
double uniform(uint32_t key, uint32_t k) {
    return double(pcg(key + k) >> 8) / 16777216.0;
}
dvec3 ball(uint32_t key, uint32_t first) {
    dvec3 c(0.0);
    for (uint32_t t = 0; t < 8; ++t) {
        c = 2.0 * dvec3(uniform(key, first + 3 * t), uniform(key, first + 3 * t + 1), uniform(key, first + 3 * t + 2)) -
            1.0;
        if (glm::dot(c, c) <= 1.0) return c;
    }
    return 0.5 * c;
}

struct Reference {
    const vkt::ParticleScene& p;
    const std::vector<vkt::EmitterRange> ranges; // which particles each emitter owns (the chapter's split)
    const vkt::test::Physics forces;

    const float h; // the run's step
    Reference(const vkt::ParticleScene& scene, float step)
        : p(scene), ranges(vkt::emitterRanges(scene)), forces(physics(scene)), h(step) {}
    size_t emitterOf(uint32_t i) const {
        size_t e = 0;
        for (size_t k = 0; k < ranges.size(); ++k)
            if (i >= ranges[k].first && i - ranges[k].first < ranges[k].count) e = k;
        return e;
    }
    // The contract's lives in steps of h: the shortest and the longest rounded to whole steps (at
    // least one), a birth's life uniform over them; the first births' waits spread evenly over
    // the longest life, particle k of an emitter of n waiting k (longest / n) steps, the ratio
    // taken down to a multiple of 2^-32.
    int64_t shortest(const vkt::Emitter& e) const {
        return std::max<int64_t>(1, std::llround(double(e.lifeMin) / double(h)));
    }
    int64_t longest(const vkt::Emitter& e) const {
        return std::max<int64_t>(shortest(e), std::llround(double(e.lifeMax) / double(h)));
    }
    void respawn(uint32_t i, uint32_t tick, State& s) const {
        const vkt::Emitter& e = p.emitters[emitterOf(i)];
        const uint32_t key = pcg(i ^ pcg(tick));
        const uint64_t choices = uint64_t(longest(e) - shortest(e) + 1);
        s.life = shortest(e) + int64_t((uint64_t(pcg(key + 48)) * choices) >> 32);
        s.born = s.life;
        s.x = dvec3(e.position) + double(e.size) * ball(key, 0);
        s.v = dvec3(e.velocity) + double(e.spread) * ball(key, 24);
        s.bornOnce = true;
    }
    // The forces the plan compiles in (the chapter's makeParticlePlan decides which), in double.
    static vkt::test::Physics physics(const vkt::ParticleScene& scene) {
        const vkt::ParticlePlan plan = vkt::makeParticlePlan(scene);
        const vkt::Forces& given = scene.forces;
        vkt::test::Physics f;
        f.gravityOn = plan.gravity;
        f.dragOn = plan.drag;
        f.attractorOn = plan.attractor;
        f.groundOn = plan.ground;
        f.gravity = given.gravity ? dvec3(*given.gravity) : dvec3(0.0);
        f.drag = given.drag ? double(*given.drag) : 0.0;
        if (given.attractor) {
            f.attractor = dvec3(given.attractor->position);
            f.strength = double(given.attractor->strength);
            f.softening2 = double(given.attractor->softening) * double(given.attractor->softening);
        }
        if (given.ground) {
            f.groundHeight = double(given.ground->height);
            f.restitution = double(given.ground->restitution);
        }
        return f;
    }
    static bool finite(const State& s) {
        return std::isfinite(s.x.x) && std::isfinite(s.x.y) && std::isfinite(s.x.z) && std::isfinite(s.v.x) &&
               std::isfinite(s.v.y) && std::isfinite(s.v.z);
    }
    // One dispatch: `steps` steps of h from `tick`, as particles.comp does it.
    void dispatch(uint32_t i, State& s, uint32_t tick, uint32_t steps, bool firstUpdate) const {
        if (firstUpdate) {
            const size_t e = emitterOf(i);
            const vkt::Emitter& em = p.emitters[e];
            const uint64_t n = std::max(ranges[e].count, 1u), spread = em.stagger ? uint64_t(longest(em)) : 0u;
            const uint64_t k = i - ranges[e].first, whole = spread / n, fraction = ((spread % n) << 32) / n;
            s.life = -int64_t(k * whole + ((k * fraction) >> 32));
        }
        for (uint32_t k = 0; k < steps; ++k) {
            if (s.life < 0 && finite(s)) {
                ++s.life;
                continue;
            }
            if (s.life <= 0 || !finite(s)) respawn(i, tick + k, s);
            forces.step(int(p.integrator), double(h), s.x, s.v);
            forces.ground(s.x, s.v);
            --s.life;
        }
        if (!finite(s)) respawn(i, tick + steps, s);
    }
};

struct Dumped {
    dvec3 x, v;
    double life, born;
};
std::vector<Dumped> particlesOf(const Json& list) {
    std::vector<Dumped> out;
    for (const Json& r : list)
        out.push_back({{r[0], r[1], r[2]}, {r[4], r[5], r[6]}, r[3].get<double>(), r[7].get<double>()});
    return out;
}

// The dump's run: how many steps of which length (frames of equal steps, as with a fixed --dt).
struct Run {
    uint64_t steps;
    float h;
    uint64_t startTick;
};
Run runOf(const Json& dump) {
    return {dump["steps"].get<uint64_t>(), dump["step"].get<float>(), dump["start_tick"].get<uint64_t>()};
}

double relative(const dvec3& a, const dvec3& b) {
    return glm::length(a - b) / (1.0 + glm::length(b));
}

int integrateMode(const std::string& scenePath, const std::string& dumpPath, double tolerance) {
    const Json dump = readJson(dumpPath);
    const Setup setup = readScene(scenePath, dump);
    const Run run = runOf(dump);
    const Reference ref(setup.particles, run.h);
    const std::vector<Dumped> gpu = particlesOf(dump["particles"]);
    // Frames of `substeps` steps each (the dump's steps divide evenly with a fixed --dt).
    const uint32_t perFrame = std::max(setup.particles.substeps, 1u);
    if (run.steps % perFrame)
        throw vkt::Error(dumpPath + ": steps do not divide into frames of " + std::to_string(perFrame));
    // Births and deaths are counted in whole steps on both sides, so they must agree exactly:
    // whether each particle is alive, and how many steps it has left and was born with.
    double worst = 0;
    size_t alive = 0, disagree = 0, lifeDiffers = 0;
    for (uint32_t i = 0; i < gpu.size(); ++i) {
        State s;
        for (uint64_t f = 0; f * perFrame < run.steps; ++f)
            ref.dispatch(i, s, uint32_t(run.startTick + f * perFrame), perFrame, f == 0);
        const bool refAlive = s.life > 0, gpuAlive = gpu[i].life > 0.0;
        if (refAlive != gpuAlive) {
            ++disagree;
            continue;
        }
        if (!refAlive) continue;
        ++alive;
        worst = std::max({worst, relative(gpu[i].x, s.x), relative(gpu[i].v, s.v)});
        if (gpu[i].life != double(s.life) || gpu[i].born != double(s.born)) ++lifeDiffers;
    }
    std::printf("%s: %zu particles, %zu alive, %llu steps of %.6g s; largest relative error %.3g (tolerance %.3g); "
                "%zu disagree on being alive, %zu on the steps of life left or born with\n",
                vkt::integratorName(setup.particles.integrator), gpu.size(), alive,
                static_cast<unsigned long long>(run.steps), double(run.h), worst, tolerance, disagree, lifeDiffers);
    if (alive == 0) throw vkt::Error("no particle alive: nothing was compared");
    if (disagree > 0 || lifeDiffers > 0 || !(worst <= tolerance)) return 1;
    std::printf("integrate ok\n");
    return 0;
}

// The projectile's closed form from the particle's own birth (all born at the first step):
// x(t) = x0 + v0 t + g t^2 / 2, or with drag k: x0 + g t / k + (v0 - g / k)(1 - e^(-k t)) / k.
double closedFormError(const Setup& setup, const Json& dump) {
    const Run run = runOf(dump);
    const Reference ref(setup.particles, run.h);
    const std::vector<Dumped> gpu = particlesOf(dump["particles"]);
    const dvec3 g = setup.particles.forces.gravity ? dvec3(*setup.particles.forces.gravity) : dvec3(0.0);
    const double k = setup.particles.forces.drag ? double(*setup.particles.forces.drag) : 0.0;
    const double t = double(run.steps) * double(run.h);
    double worst = 0;
    for (uint32_t i = 0; i < gpu.size(); ++i) {
        State s;
        ref.respawn(i, uint32_t(run.startTick), s); // born at the first step
        const dvec3 x =
            k > 0 ? s.x + g * t / k + (s.v - g / k) * (-std::expm1(-k * t) / k) : s.x + s.v * t + 0.5 * g * t * t;
        worst = std::max(worst, glm::length(gpu[i].x - x));
    }
    return worst;
}

int closedFormMode(const std::string& scenePath, const std::string& dumpPath, double expectMax) {
    const Json dump = readJson(dumpPath);
    const double e = closedFormError(readScene(scenePath, dump), dump);
    std::printf("closed form: largest position error %.6g m (allowed %.3g)\n", e, expectMax);
    if (!(e <= expectMax)) return 1;
    std::printf("closed form ok\n");
    return 0;
}

// The largest position error of the dump's particles against their true motion from birth (all
// born at the first step, none dying): Dormand-Prince 5(4) in double on the scene's forces.
// `own` receives the truth's own error: the difference between tolerances 1e-13 and 1e-11.
double trueMotionError(const Setup& setup, const Json& dump, double* own = nullptr) {
    const Run run = runOf(dump);
    const Reference ref(setup.particles, run.h);
    const std::vector<Dumped> gpu = particlesOf(dump["particles"]);
    vkt::test::Forces f;
    f.gravity = ref.forces.gravityOn ? ref.forces.gravity : dvec3(0.0);
    f.drag = ref.forces.dragOn ? ref.forces.drag : 0.0;
    f.attractorOn = ref.forces.attractorOn;
    f.attractor = ref.forces.attractor;
    f.strength = ref.forces.strength;
    f.softening2 = ref.forces.softening2;
    const double t = double(run.steps) * double(run.h);
    double worst = 0.0, worstOwn = 0.0;
    for (uint32_t i = 0; i < gpu.size(); ++i) {
        State s;
        ref.respawn(i, uint32_t(run.startTick), s);
        if (gpu[i].born != double(s.born) || !(gpu[i].life > 0.0))
            throw vkt::Error("particle " + std::to_string(i) +
                             " was born again during the run: no single motion to compare");
        dvec3 x = s.x, v = s.v, x2 = s.x, v2 = s.v;
        if (!vkt::test::trueMotion(f, t, x, v, 1e-13) || !vkt::test::trueMotion(f, t, x2, v2, 1e-11))
            throw vkt::Error("particle " + std::to_string(i) + ": the true motion is singular");
        worst = std::max(worst, glm::length(gpu[i].x - x));
        worstOwn = std::max(worstOwn, glm::length(x2 - x));
    }
    if (own) *own = worstOwn;
    return worst;
}

// The order of convergence from runs at h, h/2 and h/4: the least-squares slope of log2(error)
// against log2(h), with the error against the true motion. Passes within 0.3 of `order`.
int orderMode(const std::string& scenePath, const std::vector<std::string>& dumps, double order) {
    std::vector<double> logH, logE;
    std::string name;
    std::printf("order against the true motion (Dormand-Prince 5(4) in double):\n");
    for (const std::string& path : dumps) {
        const Json d = readJson(path);
        const Setup setup = readScene(scenePath, d);
        name = vkt::integratorName(setup.particles.integrator);
        double own = 0.0;
        const double e = trueMotionError(setup, d, &own);
        const double h = d["step"].get<double>();
        std::printf("  h = %.6g s: largest position error %.6g m (the truth's own: %.3g m)\n", h, e, own);
        if (!(e > 100.0 * own))
            throw vkt::Error(path + ": the error is too close to the truth's own to measure an order");
        logH.push_back(std::log2(h));
        logE.push_back(std::log2(e));
    }
    const double n = double(logH.size());
    double mh = 0, me = 0;
    for (size_t i = 0; i < logH.size(); ++i) {
        mh += logH[i] / n;
        me += logE[i] / n;
    }
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < logH.size(); ++i) {
        sxy += (logH[i] - mh) * (logE[i] - me);
        sxx += (logH[i] - mh) * (logH[i] - mh);
    }
    const double measured = sxy / sxx;
    std::printf("%s: measured order %.3f (expected %.0f +- 0.3)\n", name.c_str(), measured, order);
    if (!(std::abs(measured - order) <= 0.3)) return 1;
    std::printf("order ok\n");
    return 0;
}

// Specific energy of a particle under the scene's forces: kinetic + gravity's + the attractor's.
double energy(const vkt::ParticleScene& p, const Dumped& d) {
    double e = 0.5 * glm::dot(d.v, d.v);
    if (p.forces.gravity) e -= glm::dot(dvec3(*p.forces.gravity), d.x);
    if (p.forces.attractor) {
        const dvec3 r = d.x - dvec3(p.forces.attractor->position);
        const double eps = double(p.forces.attractor->softening);
        e -= double(p.forces.attractor->strength) / std::sqrt(glm::dot(r, r) + eps * eps);
    }
    return e;
}

// Angular momentum per unit mass about the attractor, (x - c) x v: a central force leaves it
// constant (Kepler's second law), and so do semi-implicit Euler and velocity Verlet exactly, up to
// rounding (each step changes v along x - c only, and x along the new v).
dvec3 angularMomentum(const vkt::ParticleScene& p, const Dumped& d) {
    const dvec3 c = p.forces.attractor ? dvec3(p.forces.attractor->position) : dvec3(0.0);
    return glm::cross(d.x - c, d.v);
}

int energyMode(const std::string& scenePath, const std::string& dumpPath, double maxDrift, double minGrowth,
               double maxMomentumDrift) {
    const Json dump = readJson(dumpPath);
    const Setup setup = readScene(scenePath, dump);
    const Json& snaps = dump["snapshots"];
    if (snaps.size() < 10) throw vkt::Error(dumpPath + ": fewer than 10 snapshots");
    const size_t n = snaps[0]["particles"].size();
    int failures = 0;
    for (size_t i = 0; i < n; ++i) {
        std::vector<double> t, e;
        double momentumDrift = 0.0;
        const dvec3 l0 = angularMomentum(setup.particles, particlesOf(snaps[0]["particles"])[i]);
        for (const Json& s : snaps) {
            t.push_back(double(s["steps"].get<uint64_t>()) * s["step"].get<double>());
            const Dumped d = particlesOf(s["particles"])[i];
            e.push_back(energy(setup.particles, d));
            momentumDrift =
                std::max(momentumDrift, glm::length(angularMomentum(setup.particles, d) - l0) / glm::length(l0));
        }
        const double e0 = e.front();
        double drift = 0, mt = 0, me = 0;
        for (size_t k = 0; k < e.size(); ++k) {
            drift = std::max(drift, std::abs(e[k] - e0) / std::abs(e0));
            mt += t[k] / double(e.size());
            me += e[k] / double(e.size());
        }
        double sxy = 0, sxx = 0; // least-squares slope: the trend
        for (size_t k = 0; k < e.size(); ++k) {
            sxy += (t[k] - mt) * (e[k] - me);
            sxx += (t[k] - mt) * (t[k] - mt);
        }
        const double trend = sxy / sxx * (t.back() - t.front()) / std::abs(e0);
        const double growth = (e.back() - e0) / std::abs(e0);
        std::printf("%s particle %zu: %zu snapshots over %.1f s (%llu steps); energy %.6f, largest relative drift "
                    "%.3g, trend %.3g over the run, change at the end %+.3g; angular momentum drift %.3g\n",
                    vkt::integratorName(setup.particles.integrator), i, e.size(), t.back() - t.front(),
                    static_cast<unsigned long long>(snaps.back()["steps"].get<uint64_t>()), e0, drift, trend, growth,
                    momentumDrift);
        if (maxDrift > 0 && !(drift < maxDrift && std::abs(trend) < maxDrift)) ++failures;
        if (minGrowth > 0 && !(growth > minGrowth)) ++failures;
        if (maxMomentumDrift > 0 && !(momentumDrift < maxMomentumDrift)) ++failures;
    }
    if (failures) return 1;
    std::printf("energy ok\n");
    return 0;
}

int finiteMode(const std::string& dumpPath) {
    const Json dump = readJson(dumpPath);
    size_t values = 0;
    auto check = [&](const Json& list) {
        for (const Json& r : list)
            for (const Json& v : r) {
                if (!v.is_number() || !std::isfinite(v.get<double>()))
                    throw vkt::Error(dumpPath + ": a non-finite value");
                ++values;
            }
    };
    check(dump["particles"]);
    for (const Json& s : dump["snapshots"]) check(s["particles"]);
    std::printf("%zu values after %llu steps, all finite\nfinite ok\n", values,
                static_cast<unsigned long long>(dump["steps"].get<uint64_t>()));
    return 0;
}

// Each emitter of the scene holds one particle that does not move. Its pixel is found by
// projecting it with the scene's camera; an emitter named "hidden" must not show there (the
// sphere in front of it wins the depth test), every other one must add its radiance.
int occlusionMode(const std::string& scenePath, const std::string& pfmPath) {
    vkt::ParticleScene particles;
    const vkt::SceneExtension ext = vkt::particleExtension(particles);
    const vkt::Scene scene = vkt::loadScene(scenePath, &ext);
    const vkt::FloatImage image = vkt::test::readPfm(pfmPath);
    const vkt::Camera& c = scene.camera;
    const glm::dmat4 view = glm::lookAt(dvec3(c.position), dvec3(c.target), dvec3(c.up));
    const double aspect = double(image.width) / double(image.height), f = 1.0 / std::tan(double(c.fovY) / 2);
    int failures = 0;
    for (size_t e = 0; e < particles.emitters.size(); ++e) {
        const vkt::Emitter& em = particles.emitters[e];
        const glm::dvec4 v = view * glm::dvec4(dvec3(em.position), 1.0);
        const double px = (f / aspect * v.x / -v.z * 0.5 + 0.5) * image.width;
        const double py = (0.5 - f * v.y / -v.z * 0.5) * image.height; // +Y is up on screen
        double best = -1;
        glm::dvec3 colour = dvec3(em.colour) * double(em.intensity);
        const int channel = colour.r > colour.g ? (colour.r > colour.b ? 0 : 2) : (colour.g > colour.b ? 1 : 2);
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int x = int(px) + dx, y = int(py) + dy;
                if (x < 0 || y < 0 || x >= int(image.width) || y >= int(image.height)) continue;
                best = std::max(best, double(image.rgb[(size_t(y) * image.width + x) * 3 + channel]));
            }
        const bool hidden = em.colour.r == 0 && em.colour.g == 0 && em.colour.b > 0; // the blue one is behind
        const double expected = colour[channel];
        const bool ok = hidden ? best < 0.05 * expected : best > 0.5 * expected;
        std::printf("emitter %zu at pixel (%.1f, %.1f): channel %d = %.4g, %s (radiance %.4g)\n", e, px, py, channel,
                    best, hidden ? "hidden behind the sphere" : "in view", expected);
        if (!ok) ++failures;
    }
    if (failures) return 1;
    std::printf("occlusion ok\n");
    return 0;
}

// Two runs whose scenes differ by a rounding step (every emitter's life one float ULP longer)
// must make the same discrete decisions: each particle alive or not in both, born with the same
// life and with the same life left. A birth or a death decided on rounded time, not on whole
// steps, flips where the exact time falls on a step boundary.
int sameEventsMode(const std::string& pathA, const std::string& pathB) {
    const std::vector<Dumped> a = particlesOf(readJson(pathA)["particles"]);
    const std::vector<Dumped> b = particlesOf(readJson(pathB)["particles"]);
    if (a.size() != b.size() || a.empty()) throw vkt::Error(pathB + ": not the particles of " + pathA);
    size_t differ = 0;
    for (size_t i = 0; i < a.size(); ++i) {
        const bool same = (a[i].life > 0.0) == (b[i].life > 0.0) &&
                          std::abs(a[i].born - b[i].born) <= 1e-3 * std::abs(a[i].born) &&
                          std::abs(a[i].life - b[i].life) <= 1e-3 * std::max(std::abs(a[i].born), 1.0);
        if (!same && differ++ < 5)
            std::printf("particle %zu: life %.9g of %.9g, against %.9g of %.9g\n", i, a[i].life, a[i].born, b[i].life,
                        b[i].born);
    }
    std::printf("same events: %zu particles, %zu with another birth, death or life\n", a.size(), differ);
    if (differ > 0) return 1;
    std::printf("same events ok\n");
    return 0;
}

double option(int argc, char** argv, const char* name, double fallback) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::string(argv[i]) == name) return std::stod(argv[i + 1]);
    return fallback;
}

} // namespace

int main(int argc, char** argv) {
    try {
        const std::string mode = argc > 1 ? argv[1] : "";
        if (mode == "integrate" && argc >= 4)
            return integrateMode(argv[2], argv[3], option(argc, argv, "--tolerance", 1e-4));
        if (mode == "closed-form" && argc >= 4)
            return closedFormMode(argv[2], argv[3], option(argc, argv, "--expect-max", 1e-4));
        if (mode == "order" && argc >= 6)
            return orderMode(argv[2], {argv[3], argv[4], argv[5]}, option(argc, argv, "--order", 1));
        if (mode == "energy" && argc >= 4)
            return energyMode(argv[2], argv[3], option(argc, argv, "--max-drift", 0),
                              option(argc, argv, "--min-growth", 0), option(argc, argv, "--max-momentum-drift", 0));
        if (mode == "finite" && argc >= 3) return finiteMode(argv[2]);
        if (mode == "same-events" && argc >= 4) return sameEventsMode(argv[2], argv[3]);
        if (mode == "occlusion" && argc >= 4) return occlusionMode(argv[2], argv[3]);
        std::fprintf(stderr,
                     "usage: particle_reference integrate|closed-form|order|energy|finite|same-events|occlusion ...\n");
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "particle_reference: error: %s\n", e.what());
        return 1;
    }
}
