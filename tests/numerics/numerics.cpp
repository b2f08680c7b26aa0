// The numerics harness: chapter 10's shading and colour functions (shaders/include/brdf.glsl,
// colour.glsl) and chapter 11's integrators, run on the GPU over stratified and adversarial inputs,
// against C++ double-precision references written from the formulas and the functions' contracts.
//
//   numerics [--only SECTIONS] [--albedo FILE.csv] [--report FILE.md] [--json FILE.json]
//            [--shader-dir DIR] [--validation MODE] [--device INDEX]
//
// SECTIONS: a comma-separated list of shading, flush, fp16, colour, integrators, albedo (default: all).
// Checks, each a vkt::Error (exit 1) when it fails:
// - shading: over more than 10^6 inputs (tests/numerics/inputs.hpp: stratified samples of the
//   whole domain, the adversarial families, NaN and infinities in every input), every output is
//   finite; one with a NaN or infinite input is black, as cookTorrance's contract says; every
//   other is within the bound the Vulkan precision rules allow, in all three channels, for the
//   inputs as given or with their denormals flushed (either is what a conformant device may use)
//   (shading_reference.hpp); and the point light's falloff is within its bound, 0 for a light
//   vector that is not finite. The guide's code as written runs on the same inputs: its NaN and
//   Inf outputs are counted by cause and by family.
// - flush: the shading (fp32 and fp16) computed with every denormal input flushed to zero, as a
//   device without DenormPreserve may, is within the bound of the inputs as given.
// - fp16: the same in float16_t, against fp16's bound, where the device offers it; with float's
//   floors instead, it must give NaN or Inf somewhere (the floors are needed).
// - colour: each colour function over any float, NaN and the infinities included, is finite, in
//   [0, 1], within its bound, and treats NaN as 0 and an infinity as the largest float.
// - integrators: one step of each of chapter 11's integrators from >= 10^4 hard states is finite,
//   or non-finite only where float must be, and within a bound derived like the shading's.
// - albedo: the directional albedo of the specular lobe (F = 1) is <= 1 + 1e-3 on a 32x32 grid,
//   matches the double integration of the same estimator, and tends to 1 on the roughness floor;
//   the weak white furnace holds.
#include "app.hpp"
#include "barriers.hpp"
#include "buffers.hpp"
#include "descriptors.hpp"
#include "device.hpp"
#include "error.hpp"
#include "image_io.hpp"
#include "instance.hpp"
#include "memory.hpp"
#include "shader.hpp"
#include "submitter.hpp"

#include "../particles/physics_reference.hpp"
#include "../tools/ggx_albedo.hpp"
#include "../tools/tone_curves.hpp"
#include "inputs.hpp"
#include "shading_reference.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using vkt::test::D3;
using vkt::test::dot;
using vkt::test::kPi;
using vkt::test::Sample;
using Json = nlohmann::ordered_json;

const vkt::ChapterInfo kTool{
    .name = "numerics",
    .summary = "Runs the shading functions over hard inputs on the GPU and checks them against a double reference.",
    .groups = vkt::kDeviceFlags,
    .extraFlags = {{"--only", "SECTIONS", "run only these of shading,flush,fp16,colour,integrators,albedo"},
                   {"--albedo", "FILE.csv", "write the 32x32 directional-albedo grid (n_dot_v,roughness,albedo)", true},
                   {"--report", "FILE.md", "write the counts and the worst errors as Markdown", true},
                   {"--json", "FILE.json", "write every count and figure as JSON", true},
                   vkt::kShaderDirFlag},
};

// The stratified samples per run: with the adversarial families, over 10^6 inputs.
constexpr size_t kStratified = 1000000;

D3 d3(const float* v) {
    return {v[0], v[1], v[2]};
}

// The weak white furnace's estimator of numerics.comp (MODE 1, GEOMETRY 1), in double with the same
// samples: G1(V) max(V.H, 0) / (N.V N.H) for half vectors drawn with pdf D N.H, G1 Smith's for GGX.
double referenceFurnace(double nv, double perceptual, uint32_t samples) {
    const double r = std::clamp(perceptual, 0.045, 1.0), a = r * r, a2 = a * a;
    const D3 V{std::sqrt(std::max(1.0 - nv * nv, 0.0)), 0.0, nv};
    const double g1 = 2.0 * nv / (nv + std::sqrt(a2 + (1.0 - a2) * nv * nv));
    double sum = 0.0;
    for (uint32_t i = 0; i < samples; ++i) {
        const D3 H = vkt::test::ggxHalfVector(i, samples, a2);
        const double cosH = H.z;
        sum += g1 * std::max(dot(V, H), 0.0) / (nv * cosH);
    }
    return sum / samples;
}

// ---- the shading function ----

struct Run {
    std::vector<float> results; // 8 floats per sample
};
Run runHarness(const vkt::Device& device, const vkt::SpirvShader& code, int mode, const std::vector<Sample>& inputs,
               uint32_t geometry = 0);

bool finiteInputs(const Sample& s) {
    for (int c = 0; c < 4; ++c)
        if (!std::isfinite(s.n[c]) || !std::isfinite(s.v[c]) || !std::isfinite(s.l[c])) return false;
    return std::isfinite(s.params[0]) && std::isfinite(s.params[1]);
}

// The shading inputs of a sample after the contract, for a precision's threshold.
vkt::test::Shading shadingOf(const Sample& s, double minNormal) {
    // L as pbr.frag forms it in float: the light vector normalized, (0, 1, 0) when it cannot be.
    const D3 L = vkt::test::contractNormalize(d3(s.l), {0, 1, 0}, FLT_MIN);
    return vkt::test::shadingOf(d3(s.n), d3(s.v), L, {s.n[3], s.v[3], s.l[3]}, s.params[1], s.params[0], minNormal);
}

// Why the guide's code gives NaN or Inf for an input, from the input alone, in the order the
// guide's shader meets them. Each is a property of the input that float arithmetic decides:
// normalize(v) is v * inversesqrt(dot(v, v)), NaN when the squared length is 0 (or underflows).
std::string guideCause(const Sample& s) {
    if (!finiteInputs(s)) return "an input is NaN or infinite";
    if (std::max({std::fabs(s.n[3]), std::fabs(s.v[3]), std::fabs(s.l[3]), std::fabs(s.params[0]),
                  std::fabs(s.params[1])}) > 1e9f)
        return "a base colour, metallic or roughness far outside [0, 1]: a product overflows";
    auto squared = [](const float* v) { return v[0] * v[0] + v[1] * v[1] + v[2] * v[2]; }; // in float
    if (squared(s.n) == 0.0f) return "a zero normal: N = normalize(0) is NaN";
    if (squared(s.v) == 0.0f) return "a zero view vector: V = normalize(0) is NaN";
    if (squared(s.l) == 0.0f) return "the light on the surface: L = normalize(0) is NaN";
    const D3 v = vkt::test::contractNormalize(d3(s.v), {0, 0, 0}, 0.0),
             l = vkt::test::contractNormalize(d3(s.l), {0, 0, 0}, 0.0);
    const D3 sum = v + l;
    if (dot(sum, sum) < 1e-30) return "L = -V: H = normalize(V + L) is NaN";
    // The guide's D = a^2 / (pi (N.H^2 (a^2 - 1) + 1)^2): below a^2 = 2^-25 (roughness 0.013), a^2 - 1
    // rounds to -1 and the denominator is 0 wherever N.H rounds to 1.
    const float a = s.params[0] * s.params[0], a2 = a * a;
    if ((a2 - 1.0f) + 1.0f == 0.0f) return "roughness below 0.013: a^2 - 1 rounds to -1, D = a^2 / 0 where N.H = 1";
    return "other";
}

struct ShadingCounts {
    size_t inputs = 0, nonFinite = 0, contract = 0, outOfBound = 0, falloffOut = 0, nonzero = 0, guide = 0;
    size_t saturated = 0, skipped = 0;
    ShadingCounts& operator+=(const ShadingCounts& o) {
        inputs += o.inputs, nonFinite += o.nonFinite, contract += o.contract, outOfBound += o.outOfBound;
        falloffOut += o.falloffOut, nonzero += o.nonzero, guide += o.guide, saturated += o.saturated;
        skipped += o.skipped;
        return *this;
    }
};

// The point light's falloff on the GPU, `w`, against I / max(d, 0.01)^2: to 32 ULP (three roundings
// and a division on a length from sqrt(dot)); 0 for a light vector that is not finite; 0 allowed
// where d^2 leaves float's range; the largest float or Inf where the exact value does.
bool falloffWithinBound(const Sample& s, double w) {
    const double falloff = vkt::test::referenceFalloff(d3(s.l), s.params[2]);
    if (!vkt::test::finite(d3(s.l))) return w == 0.0;
    const double close = 32 * 0x1p-24 * falloff;
    if (dot(d3(s.l), d3(s.l)) > double(FLT_MAX)) return w == 0.0 || std::fabs(w - falloff) <= close;
    if (falloff > double(FLT_MAX)) return w >= double(FLT_MAX) * (1 - 32 * 0x1p-24);
    // A denormal intensity may be flushed to zero.
    return std::fabs(w - falloff) <= close + (s.params[2] < FLT_MIN ? falloff : 0.0) + 0x1p-126;
}

Json countsJson(const ShadingCounts& c) {
    return {{"inputs", c.inputs},           {"non_finite", c.nonFinite},   {"not_black", c.contract},
            {"out_of_bound", c.outOfBound}, {"falloff_out", c.falloffOut}, {"nonzero_reference", c.nonzero},
            {"guide_non_finite", c.guide},  {"saturated", c.saturated},    {"bound_not_checked", c.skipped}};
}

// Distinct values of each input dimension, and the share of inputs whose reference is not 0.
Json coverage(const std::vector<Sample>& samples, size_t nonzero) {
    const char* names[] = {"N.x",     "N.y",    "N.z",    "V.x",    "V.y",       "V.z",      "light.x",  "light.y",
                           "light.z", "base.r", "base.g", "base.b", "roughness", "metallic", "intensity"};
    Json out = Json::object();
    for (int d = 0; d < 15; ++d) {
        std::vector<uint32_t> bits(samples.size());
        for (size_t i = 0; i < samples.size(); ++i) {
            const Sample& s = samples[i];
            const float x = d < 3     ? s.n[d]
                            : d < 6   ? s.v[d - 3]
                            : d < 9   ? s.l[d - 6]
                            : d == 9  ? s.n[3]
                            : d == 10 ? s.v[3]
                            : d == 11 ? s.l[3]
                                      : s.params[d - 12];
            std::memcpy(&bits[i], &x, 4);
        }
        std::sort(bits.begin(), bits.end());
        out[names[d]] = size_t(std::unique(bits.begin(), bits.end()) - bits.begin());
    }
    return {{"distinct", out}, {"nonzero_share", double(nonzero) / double(samples.size())}};
}

std::string coverageLine(const Json& c) {
    std::string line = "coverage: distinct values per input:";
    for (const auto& [name, n] : c["distinct"].items()) line += " " + name + " " + std::to_string(n.get<size_t>());
    char share[64];
    std::snprintf(share, sizeof share, "; reference not 0 for %.1f%% of the inputs",
                  100.0 * c["nonzero_share"].get<double>());
    return line + share;
}

// The inputs as a device that flushes denormals sees them: every input below the precision's
// smallest normal number is zero. The precision rules let a device without DenormPreserve flush
// any denormal, so its result is as conformant as one that keeps them (the NVIDIA H200 flushes in
// fp32: a vector whose largest component is FLT_MIN loses its denormal components there).
// Denormal intermediates are the bound's absolute term.
// In fp16 the light vector is still normalized in float (as pbr.frag does) before it is converted,
// so its components flush below float's smallest normal, the other inputs below fp16's.
Sample flushed(const Sample& s, float smallestNormal) {
    Sample f = s;
    auto flush = [](float& x, float smallest) {
        if (std::fabs(x) < smallest) x = std::copysign(0.0f, x);
    };
    for (int c = 0; c < 4; ++c) {
        flush(f.n[c], smallestNormal);
        flush(f.v[c], smallestNormal);
        flush(f.l[c], c < 3 ? FLT_MIN : smallestNormal);
        flush(f.params[c], smallestNormal);
    }
    return f;
}

// Whether x is a value of float16_t: 0, a multiple of 2^-24 below 2^-14 (fp16's denormals), or
// a float of at most 11 significant bits up to 65504. A result computed in fp16 and widened is
// one; a result computed in fp32 almost never is.
bool isHalfValue(float x) {
    const float a = std::fabs(x);
    if (a == 0.0f) return true;
    if (!(a <= 65504.0f)) return false;
    if (a < 0x1p-14f) return std::ldexp(a, 24) == std::floor(std::ldexp(a, 24));
    uint32_t bits = 0;
    std::memcpy(&bits, &a, sizeof bits);
    return (bits & 0x1fffu) == 0u;
}

// Inputs that fp16 does not hold: a magnitude beyond 65504 (which may round to Inf, then black,
// or to 65504) or a vector whose largest component is near fp16's smallest normal (which rounding
// or flushing may take either side of safeNormalize's threshold).
bool halfHolds(const Sample& s) {
    bool fits = true;
    for (const float* v : {s.n, s.v}) {
        const float m = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
        fits = fits && m <= 65504.0f && (m > 0x1p-13f || m < 0x1p-16f);
    }
    return fits && std::fabs(s.n[3]) <= 65504.0f && std::fabs(s.v[3]) <= 65504.0f && std::fabs(s.l[3]) <= 65504.0f &&
           std::fabs(s.params[0]) <= 65504.0f && std::fabs(s.params[1]) <= 65504.0f;
}

// How far a GPU value is from the reference, in units of the bound (the largest channel's), for
// the inputs as given and as flushed: the smaller of the two is what the rules allow.
double boundRatio(const Sample& s, const float* value, const vkt::test::Precision& p, float smallestNormal) {
    double best = std::numeric_limits<double>::infinity();
    for (const Sample& t : {s, flushed(s, smallestNormal)}) {
        const vkt::test::Shading sh = shadingOf(t, p.minNormal);
        const std::array<double, 3> ref = vkt::test::referenceRgb(sh, 0, 0, 0, 0, p.minRoughness);
        const std::array<double, 3> bound = vkt::test::boundRgb(sh, ref, p);
        double ratio = 0.0;
        for (int k = 0; k < 3; ++k) {
            const double error = std::fabs(double(value[k]) - ref[k]);
            ratio = std::max(ratio, error == 0.0 ? 0.0 : error / bound[k]);
        }
        best = std::min(best, ratio);
    }
    return best;
}

// fp32: our functions within the bound, the falloff, and the guide's failures by cause.
Json checkShadingFloat(const vkt::Device& device, const vkt::SpirvShader& code, const vkt::test::ShadingInputs& in,
                       std::vector<std::string>& failures) {
    const Run grid = runHarness(device, code, 0, in.samples);
    std::vector<ShadingCounts> perFamily(in.families.size());
    ShadingCounts total;
    double worstRatio = 0.0;
    std::map<std::string, std::pair<size_t, std::set<size_t>>> causes; // cause -> inputs, families
    std::map<std::string, size_t> earlierCauses;
    size_t earlierGuide = 0, printed = 0;
    for (size_t f = 0; f < in.families.size(); ++f)
        for (size_t i = in.families[f].begin; i < in.families[f].end; ++i) {
            const Sample& s = in.samples[i];
            ShadingCounts& c = perFamily[f];
            ++c.inputs;
            const float* ours = &grid.results[8 * i];
            const float* guide = ours + 4;
            const vkt::test::Shading sh = shadingOf(s, FLT_MIN);
            const std::array<double, 3> ref = vkt::test::referenceRgb(sh);
            if (ref[0] > 0 || ref[1] > 0 || ref[2] > 0) ++c.nonzero;
            bool finite = true;
            for (int k = 0; k < 3; ++k) finite = finite && std::isfinite(ours[k]);
            if (!finite) {
                if (printed++ < 5)
                    std::printf("  non-finite (%s): sample %zu: %g %g %g\n", in.families[f].name.c_str(), i,
                                double(ours[0]), double(ours[1]), double(ours[2]));
                ++c.nonFinite;
            } else if (sh.black) {
                if (ours[0] != 0.0f || ours[1] != 0.0f || ours[2] != 0.0f) ++c.contract;
            } else {
                const double ratio = boundRatio(s, ours, vkt::test::kFloat, FLT_MIN);
                worstRatio = std::max(worstRatio, ratio);
                if (!(ratio <= 1.0)) {
                    if (printed++ < 5)
                        std::printf(
                            "  out of bound (%s): sample %zu (r %g, metallic %g): GPU %.9g %.9g %.9g, reference "
                            "%.9g %.9g %.9g\n",
                            in.families[f].name.c_str(), i, double(s.params[0]), double(s.params[1]), double(ours[0]),
                            double(ours[1]), double(ours[2]), ref[0], ref[1], ref[2]);
                    ++c.outOfBound;
                }
            }
            const double w = ours[3];
            const bool falloffOk = falloffWithinBound(s, w);
            if (!falloffOk) {
                if (printed++ < 5)
                    std::printf("  falloff out of bound: sample %zu: GPU %.9g, reference %.9g\n", i, w,
                                vkt::test::referenceFalloff(d3(s.l), s.params[2]));
                ++c.falloffOut;
            }
            // The guide's code does not see the intensity: of the earlier grid's copies, one per
            // intensity, only the first is counted for it.
            const bool guideDuplicate =
                in.families[f].begin == in.earlierGridBegin && i >= in.earlierGridEnd && i < in.families[f].end;
            bool guideBad = false;
            for (int k = 0; k < 3; ++k) guideBad = guideBad || !std::isfinite(guide[k]);
            if (guideBad && !guideDuplicate) {
                ++c.guide;
                const std::string why = guideCause(s);
                auto& cause = causes[why];
                if (why == "other" && cause.first < 3)
                    std::printf(
                        "  guide, no named cause (%s): N (%g %g %g) V (%g %g %g) light (%g %g %g) base (%g %g %g) "
                        "r %g metallic %g\n",
                        in.families[f].name.c_str(), double(s.n[0]), double(s.n[1]), double(s.n[2]), double(s.v[0]),
                        double(s.v[1]), double(s.v[2]), double(s.l[0]), double(s.l[1]), double(s.l[2]), double(s.n[3]),
                        double(s.v[3]), double(s.l[3]), double(s.params[0]), double(s.params[1]));
                ++cause.first;
                cause.second.insert(f);
                if (i >= in.earlierGridBegin && i < in.earlierGridEnd) {
                    ++earlierGuide;
                    ++earlierCauses[why];
                }
            }
        }
    Json families = Json::array();
    for (size_t f = 0; f < in.families.size(); ++f) {
        const ShadingCounts& c = perFamily[f];
        Json j = countsJson(c);
        j["family"] = in.families[f].name;
        families.push_back(j);
        total += c;
    }
    Json guideCauses = Json::array();
    for (const auto& [cause, v] : causes) {
        Json names = Json::array();
        for (size_t f : v.second) names.push_back(in.families[f].name);
        guideCauses.push_back({{"cause", cause}, {"inputs", v.first}, {"families", names}});
    }
    Json earlier = {{"cells", in.earlierGridEnd - in.earlierGridBegin},
                    {"guide_non_finite", earlierGuide},
                    {"by_cause", earlierCauses}};
    const Json cover = coverage(in.samples, total.nonzero);
    std::printf("%s\n", coverageLine(cover).c_str());
    std::printf("%zu inputs in %zu families: %zu non-finite outputs of ours, %zu not black for a NaN or infinite "
                "input, %zu outside the precision bound in some channel (worst: %.3g of the bound), %zu falloffs "
                "outside theirs; the guide's code as written: %zu inputs with NaN or Inf, from %zu causes\n",
                total.inputs, in.families.size(), total.nonFinite, total.contract, total.outOfBound, worstRatio,
                total.falloffOut, total.guide, causes.size());
    for (const auto& g : guideCauses)
        std::printf("  guide: %s: %zu inputs in %zu families\n", g["cause"].get<std::string>().c_str(),
                    g["inputs"].get<size_t>(), g["families"].size());
    std::printf("the earlier grid's %zu cells: the guide's code as written gives NaN or Inf in %zu\n",
                in.earlierGridEnd - in.earlierGridBegin, earlierGuide);
    if (total.nonFinite > 0)
        failures.push_back(std::to_string(total.nonFinite) + " non-finite outputs of the shading functions");
    if (total.contract > 0)
        failures.push_back(std::to_string(total.contract) + " outputs not black for a NaN or infinite input");
    if (total.outOfBound > 0)
        failures.push_back(std::to_string(total.outOfBound) + " GPU values outside the precision bound");
    if (total.falloffOut > 0) failures.push_back(std::to_string(total.falloffOut) + " falloffs outside their bound");
    if (total.guide == 0) failures.push_back("the guide's code gave no NaN: the harness is not testing it");
    if (causes.count("other")) failures.push_back("the guide's code failed for a cause the harness cannot name");
    return {{"inputs", total.inputs}, {"totals", countsJson(total)}, {"worst_of_bound", worstRatio},
            {"coverage", cover},      {"families", families},        {"guide_causes", guideCauses},
            {"earlier_grid", earlier}};
}

// fp16: finite everywhere, black for a non-finite input, within the fp16 bound wherever the exact
// lobe fits fp16's range and the inputs are ones fp16 holds; saturated, not infinite, where it
// does not fit. And the same in fp16 with float's floors must fail somewhere.
Json checkShadingHalf(const vkt::Device& device, const std::string& dir, const vkt::test::ShadingInputs& in,
                      std::vector<std::string>& failures) {
    const vkt::SpirvShader halfCode = vkt::loadSpirv(dir + "/numerics_half.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT);
    const Run half = runHarness(device, halfCode, 0, in.samples);
    ShadingCounts c;
    double worstRatio = 0.0, worstRelative = 0.0;
    std::vector<double> relative;
    size_t printed = 0, notHalf = 0;
    for (size_t i = 0; i < in.samples.size(); ++i) {
        const Sample& s = in.samples[i];
        const float* value = &half.results[8 * i + 4];
        ++c.inputs;
        for (int k = 0; k < 3; ++k) notHalf += isHalfValue(value[k]) ? 0 : 1;
        if (!std::isfinite(value[0]) || !std::isfinite(value[1]) || !std::isfinite(value[2])) {
            ++c.nonFinite;
            continue;
        }
        const vkt::test::Shading sh = shadingOf(s, vkt::test::kHalf.minNormal);
        if (sh.black) {
            if (value[0] != 0.0f || value[1] != 0.0f || value[2] != 0.0f) ++c.contract;
            continue;
        }
        if (!halfHolds(s)) {
            ++c.skipped;
            continue;
        }
        double lobe = 0.0;
        const std::array<double, 3> ref =
            vkt::test::referenceRgb(sh, 0, 0, 0, 0, vkt::test::kHalf.minRoughness, 1.0, &lobe);
        if (ref[0] > 0 || ref[1] > 0 || ref[2] > 0) ++c.nonzero;
        const std::array<double, 3> bound = vkt::test::boundRgb(sh, ref, vkt::test::kHalf);
        if (lobe > 65504.0) { // the exact value has no fp16: it may only be cut to the largest
            ++c.saturated;
            for (int k = 0; k < 3; ++k)
                if (double(value[k]) > ref[k] + bound[k]) {
                    ++c.outOfBound;
                    break;
                }
            continue;
        }
        const double ratio = boundRatio(s, value, vkt::test::kHalf, 0x1p-14f);
        worstRatio = std::max(worstRatio, ratio);
        const bool out = !(ratio <= 1.0);
        // A sharp highlight moves with fp16's rounding of the half vector (the bound allows it);
        // the typical error is measured where the lobe is wide: roughness >= 0.25.
        const D3 sum = sh.v + sh.l;
        if (ref[1] > 1e-2 && dot(sum, sum) > 1e-2 && s.params[0] >= 0.25f) {
            const double r = std::fabs(double(value[1]) - ref[1]) / ref[1];
            worstRelative = std::max(worstRelative, r);
            relative.push_back(r);
        }
        if (out) {
            if (printed++ < 5)
                std::printf("  fp16 out of bound: sample %zu (r %g): GPU %.6g %.6g %.6g, reference %.6g %.6g %.6g\n", i,
                            double(s.params[0]), double(value[0]), double(value[1]), double(value[2]), ref[0], ref[1],
                            ref[2]);
            ++c.outOfBound;
        }
    }
    double median = 0.0;
    if (!relative.empty()) {
        std::nth_element(relative.begin(), relative.begin() + ptrdiff_t(relative.size() / 2), relative.end());
        median = relative[relative.size() / 2];
    }
    // The same in fp16 with float's floors (roughness 0.045, no saturation): what fp16's own prevent.
    const Run floatFloors =
        runHarness(device, vkt::loadSpirv(dir + "/numerics_half_float_floors.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT), 0,
                   in.samples);
    size_t floatFloorsNonFinite = 0;
    for (size_t i = 0; i < in.samples.size(); ++i)
        if (finiteInputs(in.samples[i]))
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(floatFloors.results[8 * i + 4 + size_t(k)])) {
                    ++floatFloorsNonFinite;
                    break;
                }
    std::printf("fp16: %zu inputs: %zu non-finite outputs, %zu not black for a NaN or infinite input, %zu outside the "
                "fp16 bound (worst: %.3g of the bound; relative error at roughness >= 0.25 where the value exceeds "
                "0.01: median %.3g, worst %.3g), %zu saturated where the exact lobe exceeds 65504, %zu with inputs "
                "fp16 does not hold; with float's floors instead of fp16's: %zu inputs with NaN or Inf\n",
                c.inputs, c.nonFinite, c.contract, c.outOfBound, worstRatio, median, worstRelative, c.saturated,
                c.skipped, floatFloorsNonFinite);
    if (c.nonFinite > 0) failures.push_back(std::to_string(c.nonFinite) + " non-finite outputs in fp16");
    if (c.contract > 0)
        failures.push_back(std::to_string(c.contract) + " fp16 outputs not black for a non-finite input");
    if (c.outOfBound > 0) failures.push_back(std::to_string(c.outOfBound) + " fp16 values outside the fp16 bound");
    std::printf("fp16: %zu of the %zu channels written are not fp16 values\n", notHalf, 3 * c.inputs);
    if (notHalf > 0)
        failures.push_back(std::to_string(notHalf) +
                           " fp16 results are not fp16 values: the fp16 path computed in float");
    if (floatFloorsNonFinite == 0)
        failures.push_back("fp16 with float's floors gave no NaN or Inf: the fp16 floors are not being tested");
    Json j = countsJson(c);
    j["worst_of_bound"] = worstRatio;
    j["median_relative"] = median;
    j["worst_relative"] = worstRelative;
    j["float_floors_non_finite"] = floatFloorsNonFinite;
    j["not_half_values"] = notHalf;
    return j;
}

// A device that flushes denormals, emulated here on any device: the shaders run on the inputs
// with every denormal flushed to zero (what such a device computes with), and each result must be
// within the bound of the inputs as given. lavapipe keeps denormals, so without this check a bound
// that forgets the flush passes here and fails on a device that flushes (as the H200 does).
Json checkFlushedInputs(const vkt::Device& device, const std::string& dir, const vkt::SpirvShader& code,
                        const vkt::test::ShadingInputs& in, std::vector<std::string>& failures) {
    Json out = Json::object();
    const bool half = device.has(vkt::Feature::ShaderFloat16);
    for (int precision = 0; precision < (half ? 2 : 1); ++precision) {
        const float smallest = precision == 0 ? FLT_MIN : 0x1p-14f;
        const vkt::test::Precision& p = precision == 0 ? vkt::test::kFloat : vkt::test::kHalf;
        std::vector<Sample> changed;
        std::vector<size_t> index;
        for (size_t i = 0; i < in.samples.size(); ++i) {
            const Sample f = flushed(in.samples[i], smallest);
            if (std::memcmp(&f, &in.samples[i], sizeof f) != 0 && finiteInputs(in.samples[i]) &&
                !shadingOf(in.samples[i], p.minNormal).black && (precision == 0 || halfHolds(in.samples[i]))) {
                changed.push_back(f);
                index.push_back(i);
            }
        }
        const Run run =
            precision == 0
                ? runHarness(device, code, 0, changed)
                : runHarness(device, vkt::loadSpirv(dir + "/numerics_half.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT), 0,
                             changed);
        size_t outside = 0, nonFinite = 0;
        double worst = 0.0;
        for (size_t j = 0; j < changed.size(); ++j) {
            const float* value = &run.results[8 * j + (precision == 0 ? 0 : 4)];
            if (!std::isfinite(value[0]) || !std::isfinite(value[1]) || !std::isfinite(value[2])) {
                ++nonFinite;
                continue;
            }
            const double ratio = boundRatio(in.samples[index[j]], value, p, smallest);
            worst = std::max(worst, ratio);
            if (!(ratio <= 1.0) && outside++ < 3)
                std::printf("  flushed inputs out of bound: sample %zu: GPU %.9g %.9g %.9g (%.3g of the bound)\n",
                            index[j], double(value[0]), double(value[1]), double(value[2]), ratio);
        }
        const char* name = precision == 0 ? "fp32" : "fp16";
        std::printf("denormals flushed (%s): %zu inputs hold a denormal; computed with them flushed, %zu outside the "
                    "bound of the inputs as given (worst %.3g of it), %zu non-finite\n",
                    name, changed.size(), outside, worst, nonFinite);
        if (changed.empty()) failures.push_back(std::string("no input holds a denormal in ") + name);
        if (outside + nonFinite > 0)
            failures.push_back(std::to_string(outside + nonFinite) + " " + name +
                               " values with denormals flushed outside the bound");
        out[name] = {{"inputs", changed.size()},
                     {"out_of_bound", outside},
                     {"non_finite", nonFinite},
                     {"worst_of_bound", worst}};
    }
    return out;
}

// ---- the colour functions ----

// The contract's reading of an input: NaN counts as 0, an infinity as the largest float of its sign.
double contractInput(float x) {
    if (std::isnan(x)) return 0.0;
    if (std::isinf(x)) return x > 0 ? double(FLT_MAX) : -double(FLT_MAX);
    return x;
}

// Any float as x, and colours for the three colour-to-colour functions (n.x selects: 0 Hill's fit,
// 1 the ACES transforms, 2 PBR Neutral): greys, saturated primaries and a random colour of every
// magnitude, each with NaN, +Inf and -Inf in each channel in turn.
std::vector<Sample> colourInputs() {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<float> values = {0.0f,  -0.0f,  1e-40f,     -1e-40f,  1e-30f, 1e-8f, 0.0031308f, 0.04045f,
                                 0.5f,  1.0f,   1.0000001f, 2.0f,     11.0f,  64.0f, 1e4f,       1e30f,
                                 -1.0f, -1e30f, FLT_MAX,    -FLT_MAX, nan,    -nan,  inf,        -inf};
    for (int i = 0; i <= 4096; ++i) values.push_back(float(i) / 4096.0f);
    for (int e = -300; e <= 300; ++e) values.push_back(std::pow(10.0f, float(e) / 10.0f));
    vkt::test::Random random{7};
    std::vector<Sample> out;
    for (size_t i = 0; i < values.size(); ++i) {
        const float v = values[i];
        const float w = values[random.below(values.size())];
        const float colours[][3] = {{v, v, v}, {v, 0, 0}, {0, v, 0}, {0, 0, v}, {v, w, 0.5f}};
        for (float selector : {0.0f, 1.0f, 2.0f})
            for (const auto& c : colours) // n.y marks the one sample whose scalar outputs are checked
                out.push_back({{selector, out.size() % 15 == 0 ? 1.0f : 0.0f, 0, 0}, {}, {}, {v, c[0], c[1], c[2]}});
    }
    return out;
}

// Bounds for functions 0-3 (encode, decode, Reinhard, Narkowicz's ACES fit) of the contract's x.
// The colour functions in double are tests/tools/tone_curves.hpp's.
// Their bounds, from the same precision rules: pow(x, y) is inherited from exp2(y log2 x), with
// exp2 within 3 + 2|x| ULP and log2 within 3 ULP outside [0.5, 2] and 2^-21 absolute inside. For
// the encode, y log2 x lies in [-3.5, 0]: 10 ULP from exp2 and 1.055 * 2^-21 / 2.4 from log2, so
// 2e-6 absolute with a factor 2 of margin. For the decode, y log2 x lies in [-10, 0]: 23 ULP and
// 2.4 * 2^-21 relative, so 5e-6 relative. The tone curves are a few correctly rounded operations
// and one division (2.5 ULP): 16 ULP relative. Values within 2 ULP of a branch threshold may take
// the other branch; both branches agree there to the same bounds. Hill's fit:
// the input matrix has positive entries (3 ULP relative, and 2.5 for the division by 0.6), the
// curve's division 2.5 ULP more, about 8 ULP on each curve value below 1.02; the output matrix
// cancels (coefficients of magnitude up to 2.2 in a row): 2.2 x 1.02 x (8 + 3) ULP, so 32 ULP
// absolute with margin. (Its numerator v (v + a) - b cancels near its root, but only to an
// absolute error of 2 ULP of b = 9e-5.)
bool scalarWithinBound(int function, double x, double gpu) {
    const double ulp = std::ldexp(1.0, -24);
    switch (function) {
    case 0: return std::fabs(gpu - vkt::test::srgbEncode(x)) <= 2e-6;
    case 1: return std::fabs(gpu - vkt::test::srgbDecode(x)) <= 5e-6 * vkt::test::srgbDecode(x) + 1e-9;
    case 2: return std::fabs(gpu - vkt::test::reinhard(x)) <= 16 * ulp * vkt::test::reinhard(x) + 1e-38;
    default: return std::fabs(gpu - vkt::test::acesFilmic(x)) <= 16 * ulp * vkt::test::acesFilmic(x) + 1e-38;
    }
}
// Hill's fit: 32 ULP absolute (see above). PBR Neutral: a few correctly rounded operations and
// two divisions on values below 1e30, its outputs in [0, 1]: 16 ULP relative and 8 ULP absolute
// (where the offset x - 6.25 x^2 cancels near black), except within 4 ULP of its branch points
// (min channel 0.08, peak 0.76), where either branch's value is accepted.
bool colourWithinBound(int selector, const std::array<double, 3>& c, const float* gpu) {
    const double ulp = std::ldexp(1.0, -24);
    if (selector == 0) {
        const std::array<double, 3> want = vkt::test::acesFitted(c);
        for (int k = 0; k < 3; ++k)
            if (std::fabs(double(gpu[k]) - want[k]) > 32 * ulp) return false;
        return true;
    }
    for (const double nudge : {0.0, 4 * ulp, -4 * ulp}) {
        std::array<double, 3> moved = c;
        for (double& m : moved) m *= 1.0 + nudge;
        const std::array<double, 3> want = vkt::test::pbrNeutral(moved);
        bool ok = true;
        for (int k = 0; k < 3; ++k) ok = ok && std::fabs(double(gpu[k]) - want[k]) <= 16 * ulp * want[k] + 8 * ulp;
        if (ok) return true;
    }
    return false;
}

Json checkColour(const vkt::Device& device, const vkt::SpirvShader& code, std::vector<std::string>& failures) {
    const std::vector<Sample> values = colourInputs();
    const Run colour = runHarness(device, code, 2, values);
    size_t nonFinite = 0, outOfBound = 0, nanInputs = 0, checked = 0, acesContract = 0;
    double guideDecodeWorst = 0.0;
    // The ACES transforms have no double reference here (tests/pbr/tonemap_reference has it): a
    // non-finite channel must give what the contract's value for it gives.
    std::map<std::array<uint32_t, 3>, std::array<float, 3>> acesOfFinite;
    for (size_t i = 0; i < values.size(); ++i)
        if (values[i].n[0] == 1.0f && std::isfinite(values[i].params[1]) && std::isfinite(values[i].params[2]) &&
            std::isfinite(values[i].params[3])) {
            std::array<uint32_t, 3> key{};
            std::memcpy(key.data(), &values[i].params[1], 12);
            const float* y = &colour.results[8 * i + 5];
            acesOfFinite[key] = {y[0], y[1], y[2]};
        }
    for (size_t i = 0; i < values.size(); ++i) {
        const float x = values[i].params[0];
        const int selector = int(values[i].n[0]);
        const float* y = &colour.results[8 * i];
        const double cx = contractInput(x);
        nanInputs += std::isfinite(x) ? 0 : 1;
        for (int f = 0; f < 4; ++f) {
            if (values[i].n[1] != 1.0f) break; // the scalar functions once per value
            ++checked;
            if (!std::isfinite(y[f]) || y[f] < 0.0f || y[f] > 1.0f) {
                if (nonFinite++ < 5) std::printf("  colour function %d at %.9g: %.9g\n", f, double(x), double(y[f]));
            } else if (!scalarWithinBound(f, cx, y[f])) {
                if (outOfBound++ < 5)
                    std::printf("  colour function %d out of bound at %.9g: %.9g\n", f, double(x), double(y[f]));
            }
        }
        const float* mapped = &colour.results[8 * i + 5];
        const std::array<double, 3> c{contractInput(values[i].params[1]), contractInput(values[i].params[2]),
                                      contractInput(values[i].params[3])};
        ++checked;
        bool ok = true;
        for (int k = 0; k < 3; ++k) ok = ok && std::isfinite(mapped[k]) && mapped[k] >= 0.0f && mapped[k] <= 1.0f;
        if (!ok) {
            if (nonFinite++ < 5)
                std::printf("  colour function %d of (%g %g %g): %g %g %g\n", 4 + selector, double(values[i].params[1]),
                            double(values[i].params[2]), double(values[i].params[3]), double(mapped[0]),
                            double(mapped[1]), double(mapped[2]));
            continue;
        }
        if (selector == 1) {
            std::array<float, 3> finite{};
            for (int k = 0; k < 3; ++k) finite[size_t(k)] = float(c[size_t(k)]);
            std::array<uint32_t, 3> key{};
            std::memcpy(key.data(), finite.data(), 12);
            const auto it = acesOfFinite.find(key);
            if (it != acesOfFinite.end() &&
                !std::isfinite(values[i].params[1] + values[i].params[2] + values[i].params[3]))
                ++acesContract;
            if (it != acesOfFinite.end() &&
                (it->second[0] != mapped[0] || it->second[1] != mapped[1] || it->second[2] != mapped[2]))
                if (outOfBound++ < 5)
                    std::printf("  the ACES transforms at a non-finite input differ from the contract's\n");
        } else if (!colourWithinBound(selector, c, mapped)) {
            if (outOfBound++ < 5)
                std::printf("  colour function %d out of bound at (%g %g %g): %.9g %.9g %.9g\n", 4 + selector,
                            double(values[i].params[1]), double(values[i].params[2]), double(values[i].params[3]),
                            double(mapped[0]), double(mapped[1]), double(mapped[2]));
        }
        if (values[i].n[1] == 1.0f && x >= 0.0f && x <= 1.0f)
            guideDecodeWorst = std::max(guideDecodeWorst, std::fabs(double(y[4]) - vkt::test::srgbDecode(x)));
    }
    std::printf(
        "colour functions: %zu outputs over %zu inputs (%zu of them NaN or infinite): %zu non-finite or outside "
        "[0, 1], %zu outside the bound or the contract (the ACES transforms' contract checked on %zu non-finite "
        "colours); decoding with pow(x, 2.2) is off by up to %.4f\n",
        checked, values.size(), nanInputs, nonFinite, outOfBound, acesContract, guideDecodeWorst);
    if (acesContract == 0) failures.push_back("no non-finite colour reached the ACES transforms' contract check");
    if (nonFinite > 0 || outOfBound > 0)
        failures.push_back("the colour functions failed on " + std::to_string(nonFinite + outOfBound) + " outputs");
    return {{"inputs", values.size()}, {"outputs", checked},         {"non_finite_inputs", nanInputs},
            {"non_finite", nonFinite}, {"out_of_bound", outOfBound}, {"guide_decode_worst", guideDecodeWorst}};
}

// ---- chapter 11's integrators ----

// Chapter 11: integrator x step x drag x position x velocity x softening x attractor strength.
std::vector<Sample> integratorInputs() {
    const float steps[] = {1e-40f /* a denormal */, 1e-8f, 1e-4f, 1.0f / 60.0f, 0.5f, 10.0f, 1e4f};
    const float drags[] = {0.0f, 1e-8f, 1e-3f, 0.1f, 1.0f, 10.0f, 1e6f};
    const float positions[][3] = {{0, 0, 0}, {1e-20f, 0, 0}, {1e-3f, 0, 0}, {1, 2, 3}, {1e6f, 0, 0}, {1e20f, 1e20f, 0}};
    const float velocities[][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1e10f, 0}};
    std::vector<Sample> out;
    for (int integrator = 0; integrator < 5; ++integrator)
        for (float h : steps)
            for (float k : drags)
                for (const auto& x : positions)
                    for (const auto& v : velocities)
                        for (float softening2 : {0.0f, 0.01f})
                            for (float strength : {0.0f, 1.0f})
                                out.push_back({{x[0], x[1], x[2], float(integrator)},
                                               {v[0], v[1], v[2], h},
                                               {strength, softening2, k, 0},
                                               {}});
    return out;
}

struct StepResult {
    glm::dvec3 x, v;
};
vkt::test::Physics physicsOf(const Sample& s) {
    vkt::test::Physics f;
    f.gravityOn = f.dragOn = true;
    f.attractorOn = s.l[0] != 0.0f; // a zero point mass is not compiled in (the plan leaves it out)
    f.gravity = {0.0, -9.81, 0.0};
    f.drag = s.l[2];
    f.strength = s.l[0];
    f.softening2 = s.l[1];
    return f;
}
StepResult referenceStep(const Sample& s, double dx, double dv, double dh) {
    const vkt::test::Physics f = physicsOf(s);
    glm::dvec3 x{s.n[0], s.n[1], s.n[2]}, v{s.v[0], s.v[1], s.v[2]};
    x *= 1.0 + dx;
    v *= 1.0 + dv;
    f.step(int(s.n[3]), double(s.v[3]) * (1.0 + dh), x, v);
    return {x, v};
}

// The bound on one step's GPU result, from the precision rules quoted at boundFor: the reference
// evaluated with x, v and h perturbed by 4 ULP (the rounding of the operations that feed each
// term), so that ill-conditioned states (close to the point mass) get the slack they need, plus
// 64 ULP of the terms' magnitudes for the step's own operations, and (3 + 2 k h) ULP of the
// velocity for exp(-k h), as the precision appendix allows for exp, and what flushing a denormal
// to zero may lose.
double integratorBound(const Sample& s, const StepResult& ref, int component, bool velocity) {
    const double ulp = std::ldexp(1.0, -24), delta = 4.0 * ulp;
    double spread = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const StepResult r = referenceStep(s, (corner & 1) ? delta : -delta, (corner & 2) ? delta : -delta,
                                           (corner & 4) ? delta : -delta);
        const double a = velocity ? r.v[component] : r.x[component], b = velocity ? ref.v[component] : ref.x[component];
        spread = std::max(spread, std::fabs(a - b));
    }
    const double h = s.v[3], x0 = glm::length(glm::dvec3(s.n[0], s.n[1], s.n[2]));
    const double v0 = glm::length(glm::dvec3(s.v[0], s.v[1], s.v[2]));
    const vkt::test::Physics f = physicsOf(s);
    const double a =
        std::max(glm::length(f.acceleration(glm::dvec3(s.n[0], s.n[1], s.n[2]))), glm::length(f.acceleration(ref.x)));
    const double scale = velocity ? v0 + a * h + glm::length(ref.v) : x0 + v0 * h + a * h * h + glm::length(ref.x);
    // Without shaderDenormPreserveFloat32 any denormal operand or result may be flushed to zero: an
    // absolute error of up to 2^-126 in an operand, times the magnitudes it is multiplied with.
    const double flush = std::ldexp(1.0, -126) * (1.0 + x0 + v0 + a + glm::length(ref.x) + glm::length(ref.v));
    return spread + (64.0 + 3.0 + 2.0 * double(s.l[2]) * h) * ulp * scale + flush;
}

// Where a non-finite step is what float arithmetic must give: at the unsoftened point mass's
// centre (0/0; the update turns it into a birth), or where the exact result leaves float's range.
bool singularOrOverflow(const Sample& s, const StepResult& ref) {
    const double eps2 = s.l[1];
    const double r2 = glm::dot(glm::dvec3(s.n[0], s.n[1], s.n[2]), glm::dvec3(s.n[0], s.n[1], s.n[2])) + eps2;
    const bool singular = r2 < 1e-36 || glm::dot(ref.x, ref.x) + eps2 < 1e-36; // float flushes or underflows
    const double big = 3.4e38;
    const bool overflow = !(std::fabs(ref.x.x) < big && std::fabs(ref.x.y) < big && std::fabs(ref.x.z) < big &&
                            std::fabs(ref.v.x) < big && std::fabs(ref.v.y) < big && std::fabs(ref.v.z) < big);
    return singular || overflow;
}

Run runHarness(const vkt::Device& device, const vkt::SpirvShader& code, int mode, const std::vector<Sample>& inputs,
               uint32_t geometry) {
    const VkDevice dev = device.handle;
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    const vkt::Buffer in =
        vkt::createBuffer(device, inputs.size() * sizeof(Sample), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, host);
    const vkt::Buffer out = vkt::createBuffer(device, inputs.size() * 32, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, host);
    std::memcpy(in.mapped, inputs.data(), inputs.size() * sizeof(Sample));
    const std::vector<VkDescriptorSetLayoutBinding> bindings = {
        {0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr},
        {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_COMPUTE_BIT, nullptr}};
    const vkt::DescriptorSetLayout setLayout = vkt::createSetLayout(dev, bindings);
    const VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(uint32_t)};
    const vkt::PipelineLayout layout = vkt::createPipelineLayout(dev, {setLayout}, {range});
    const vkt::DescriptorPool pool = vkt::createPoolFor(dev, bindings, 1);
    const VkDescriptorSet set = vkt::allocateSets(dev, pool, setLayout, 1).front();
    vkt::writeBufferDescriptor(dev, set, 0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, in.handle);
    vkt::writeBufferDescriptor(dev, set, 1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, out.handle);
    const vkt::ShaderModule module = vkt::createShaderModule(dev, code);
    vkt::Specialization constants;
    constants.set(0, mode);
    constants.set(2, geometry);
    const vkt::Pipeline pipeline = vkt::createComputePipeline(dev, module, layout, &constants);
    const uint32_t count = static_cast<uint32_t>(inputs.size());
    vkt::Submitter submitter(device);
    submitter.submitAndWait([&](VkCommandBuffer cmd) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout, 0, 1, &set, 0, nullptr);
        vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof count, &count);
        vkCmdDispatch(cmd, (count + 63) / 64, 1, 1);
        const VkMemoryBarrier2 toHost{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                      .srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                      .srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                      .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                      .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
        const VkDependencyInfo dep{
            .sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1, .pMemoryBarriers = &toHost};
        vkCmdPipelineBarrier2(cmd, &dep);
    });
    Run run;
    run.results.resize(size_t(count) * 8);
    std::memcpy(run.results.data(), out.mapped, run.results.size() * sizeof(float));
    return run;
}

Json checkIntegrators(const vkt::Device& device, const vkt::SpirvShader& code, std::vector<std::string>& failures) {
    const std::vector<Sample> states = integratorInputs();
    const Run steps = runHarness(device, code, 3, states);
    size_t stepNonFinite = 0, stepExpected = 0, stepOutOfBound = 0, naiveWrong = 0, decayStates = 0;
    double stepWorst = 0.0, decayWorst = 0.0, naiveWorst = 0.0;
    for (size_t i = 0; i < states.size(); ++i) {
        const Sample& s = states[i];
        const float* x = &steps.results[8 * i];
        const float* v = x + 4;
        const StepResult ref = referenceStep(s, 0, 0, 0);
        const bool finite = std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]) && std::isfinite(v[0]) &&
                            std::isfinite(v[1]) && std::isfinite(v[2]);
        if (singularOrOverflow(s, ref)) {
            stepExpected += finite ? 0 : 1;
        } else if (!finite) {
            if (stepNonFinite < 5)
                std::printf("  integrator %d non-finite: x (%g %g %g) v (%g %g %g) h %g k %g GM %g eps2 %g\n",
                            int(s.n[3]), double(s.n[0]), double(s.n[1]), double(s.n[2]), double(s.v[0]), double(s.v[1]),
                            double(s.v[2]), double(s.v[3]), double(s.l[2]), double(s.l[0]), double(s.l[1]));
            ++stepNonFinite;
        } else {
            for (int c = 0; c < 3; ++c)
                for (const bool vel : {false, true}) {
                    const double gpu = vel ? v[c] : x[c], want = vel ? ref.v[c] : ref.x[c];
                    const double bound = integratorBound(s, ref, c, vel), error = std::fabs(gpu - want);
                    stepWorst = std::max(stepWorst, error / bound);
                    if (error > bound) {
                        if (stepOutOfBound < 5)
                            std::printf("  integrator %d out of bound (%s[%d]): GPU %.9g, reference %.9g, bound %.3g\n",
                                        int(s.n[3]), vel ? "v" : "x", c, gpu, want, bound);
                        ++stepOutOfBound;
                    }
                }
        }
        // The closed form's (1 - e^(-u)) / k, u = k h: guarded, and naive, against double's expm1.
        const double k = s.l[2], h = s.v[3], u = k * h;
        if (k > 0 && u >= 1e-12 && u <= 1e6 && s.n[3] == 0.0f) {
            ++decayStates;
            const double want = -std::expm1(-u) / k;
            decayWorst = std::max(decayWorst, std::fabs(double(x[3]) - want) / want);
            const double naive = std::fabs(double(v[3]) - want) / want;
            naiveWorst = std::max(naiveWorst, naive);
            naiveWrong += naive > 1e-3 ? 1 : 0;
        }
    }
    std::printf("integrators over %zu states: %zu non-finite steps where float can be finite, %zu at the point mass's "
                "centre or overflowing (as float must), %zu outside the bound (worst: %.3g of the bound); "
                "(1 - e^(-kh)) / k over the %zu states with k h in [1e-12, 1e6]: guarded within %.3g relative, naive "
                "off by up to %.3g (%zu of them over 1e-3)\n",
                states.size(), stepNonFinite, stepExpected, stepOutOfBound, stepWorst, decayStates, decayWorst,
                naiveWorst, naiveWrong);
    if (stepNonFinite > 0 || stepOutOfBound > 0)
        failures.push_back("the integrators failed on " + std::to_string(stepNonFinite + stepOutOfBound) + " states");
    // The series' first omitted term is under 2e-8 relative and the direct form loses ~2e-6
    // (integrators.glsl): 1e-5 holds both with the float roundings of the evaluation.
    if (decayWorst > 1e-5) failures.push_back("the guarded (1 - e^(-kh)) / k is off by " + std::to_string(decayWorst));
    return {{"states", states.size()},        {"non_finite", stepNonFinite}, {"expected_non_finite", stepExpected},
            {"out_of_bound", stepOutOfBound}, {"worst_of_bound", stepWorst}, {"decay_states", decayStates},
            {"decay_worst", decayWorst},      {"naive_worst", naiveWorst},   {"naive_over_1e-3", naiveWrong}};
}

// The directional albedo of the specular lobe, F = 1, on a 32x32 grid of (N.V, roughness), and
// the weak white furnace.
Json checkAlbedo(const vkt::Device& device, const vkt::SpirvShader& code, std::string& csv,
                 std::vector<std::string>& failures) {
    std::vector<Sample> cells;
    for (int a = 0; a < 32; ++a)
        for (int b = 0; b < 32; ++b)
            cells.push_back({{}, {}, {}, {(float(a) + 0.5f) / 32.0f, (float(b) + 0.5f) / 32.0f, 0, 0}});
    const Run albedo = runHarness(device, code, 1, cells);
    double maxAlbedo = 0.0, worstAlbedoError = 0.0;
    size_t worstCell = 0;
    csv = "n_dot_v,roughness,albedo\n";
    for (size_t c = 0; c < cells.size(); ++c) {
        const double e = albedo.results[8 * c];
        const double ref = vkt::test::directionalAlbedo(cells[c].params[0], cells[c].params[1], 4096,
                                                        vkt::test::Geometry::SchlickAnalytic);
        maxAlbedo = std::max(maxAlbedo, e);
        const double relative = std::fabs(e - ref) / std::max(ref, 1e-6);
        if (relative > worstAlbedoError) {
            worstAlbedoError = relative;
            worstCell = c;
        }
        char row[96];
        std::snprintf(row, sizeof row, "%.6f,%.6f,%.6f\n", double(cells[c].params[0]), double(cells[c].params[1]), e);
        csv += row;
    }
    std::printf("directional albedo (specular, F = 1): max %.6f over 32x32 cells; worst relative difference from "
                "the double integration %.3g (N.V %.4f, roughness %.4f)\n",
                maxAlbedo, worstAlbedoError, double(cells[worstCell].params[0]), double(cells[worstCell].params[1]));
    // The weak white furnace (Heitz 2014) with Smith's own G1 for GGX (the --geometry smith-ggx
    // variant): the GGX distribution's visible normals integrate to exactly 1 for every N.V and
    // roughness, an identity of the published theory. The GPU's estimate must equal the same
    // estimator in double to rounding, and that estimator must converge to 1: with 64 times the
    // samples, within 2e-3 on the grazing row (N.V = 1/64, the hardest) and a middle one.
    //
    // The smooth limit: with Smith's G, the single-scattering albedo tends to 1 as the roughness
    // falls (a mirror loses nothing to masking). On the roughness floor (alpha = 0.045^2) the
    // exact albedo is 1 - O(alpha) at every N.V: the double estimator with 64x the samples gives
    // its value in each cell of the smoothest column, and the GPU's must lie within the
    // estimator's stated convergence (2e-3) plus 1e-4 of rounding of it, below as well as above.
    const Run smith = runHarness(device, code, 1, cells, 1);
    double furnaceGpu = 0.0, furnaceConverged = 0.0, smoothLowest = 1.0, smoothWorst = 0.0, smoothExact = 1.0;
    for (size_t c = 0; c < cells.size(); ++c) {
        const double nv = cells[c].params[0], r = cells[c].params[1];
        furnaceGpu = std::max(furnaceGpu, std::fabs(double(smith.results[8 * c + 1]) - referenceFurnace(nv, r, 4096)));
        if (c / 32 == 0 || c / 32 == 16)
            furnaceConverged = std::max(furnaceConverged, std::fabs(referenceFurnace(nv, r, 4096 * 64) - 1.0));
        if (r < 1.0 / 32.0) { // the smoothest column, clamped to the roughness floor
            const double gpu = smith.results[8 * c];
            smoothLowest = std::min(smoothLowest, gpu);
            const double converged = vkt::test::directionalAlbedo(nv, r, 4096 * 64, vkt::test::Geometry::Smith);
            smoothExact = std::min(smoothExact, converged);
            smoothWorst = std::max(smoothWorst, std::fabs(gpu - converged));
        }
    }
    std::printf("weak white furnace (Smith G1 of GGX): the GPU within %.3g of the double estimator; with 64x the "
                "samples that estimator is within %.3g of 1; smooth limit: the Smith albedo on the roughness floor "
                "is at least %.4f at every N.V (converged, in double: %.4f), the GPU within %.3g of the converged "
                "value (Schlick-GGX: %.4f at the lowest N.V)\n",
                furnaceGpu, furnaceConverged, smoothLowest, smoothExact, smoothWorst, double(albedo.results[0]));
    // The albedo with F = 1 can only lose energy: 1 + 1e-3 allows the estimator's own error (the
    // GPU matches the double estimator to 1e-3, and that one converges to within 2e-3 of its
    // integral; no cell of a lossless lobe can exceed 1 by more).
    if (maxAlbedo > 1.0 + 1e-3) failures.push_back("the specular albedo exceeds 1: " + std::to_string(maxAlbedo));
    if (worstAlbedoError > 1e-3)
        failures.push_back("the GPU's albedo differs from the double integration by " +
                           std::to_string(worstAlbedoError));
    if (furnaceGpu > 1e-4 || furnaceConverged > 2e-3)
        failures.push_back("the weak white furnace: the GPU is off the double estimator by " +
                           std::to_string(furnaceGpu) + ", which is off 1 by " + std::to_string(furnaceConverged));
    if (smoothWorst > 2e-3 + 1e-4)
        failures.push_back("the smooth limit: the Smith albedo on the roughness floor is off its converged value by " +
                           std::to_string(smoothWorst));
    return {{"max_albedo", maxAlbedo},       {"worst_relative", worstAlbedoError},
            {"furnace_gpu", furnaceGpu},     {"furnace_converged", furnaceConverged},
            {"smooth_lowest", smoothLowest}, {"smooth_converged_lowest", smoothExact},
            {"smooth_worst", smoothWorst},   {"schlick_lowest_nv", double(albedo.results[0])}};
}

std::string reportMarkdown(const Json& j) {
    std::ostringstream md;
    if (j.contains("shading")) {
        const Json& s = j["shading"];
        md << "| family | inputs | ours: non-finite | not black | outside the bound | falloff outside | reference not "
              "0 "
              "| guide: NaN or Inf |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
        for (const Json& f : s["families"])
            md << "| " << f["family"].get<std::string>() << " | " << f["inputs"] << " | " << f["non_finite"] << " | "
               << f["not_black"] << " | " << f["out_of_bound"] << " | " << f["falloff_out"] << " | "
               << f["nonzero_reference"] << " | " << f["guide_non_finite"] << " |\n";
        md << "\n| why the guide's code gives NaN or Inf | inputs | families |\n| --- | --- | --- |\n";
        for (const Json& g : s["guide_causes"])
            md << "| " << g["cause"].get<std::string>() << " | " << g["inputs"] << " | " << g["families"].size()
               << " |\n";
        md << "\n";
    }
    return md.str();
}

void run(const vkt::Options& options) {
    const std::string dir = vkt::shaderDirectory(options);
    std::set<std::string> only;
    {
        std::stringstream list(options.value("--only", "shading,flush,fp16,colour,integrators,albedo"));
        for (std::string item; std::getline(list, item, ',');) {
            if (item != "shading" && item != "flush" && item != "fp16" && item != "colour" && item != "integrators" &&
                item != "albedo")
                throw vkt::UsageError("--only expects a comma-separated list of shading, flush, fp16, colour, "
                                      "integrators, albedo; got '" +
                                      item + "'");
            only.insert(item);
        }
    }
    const vkt::SpirvShader code = vkt::loadSpirv(dir + "/numerics.comp.spv", VK_SHADER_STAGE_COMPUTE_BIT);
    vkt::Instance instance = vkt::createInstance({.appName = kTool.name, .validation = options.validation});
    vkt::Device device = vkt::selectAndCreateDevice(
        instance.handle, VK_NULL_HANDLE,
        {.requiredFeatures = {vkt::Feature::Synchronization2}, .optionalFeatures = {vkt::Feature::ShaderFloat16}},
        options.device);
    std::printf("numerics on %s (%s %s)\n", device.info.name.c_str(), device.info.driverName.c_str(),
                device.info.driverInfo.c_str());
    // The float controls the device offers: whether a shader may ask for NaN and infinity to be
    // preserved, and what happens to denormals (docs/numerics.md, "Float controls").
    VkPhysicalDeviceVulkan12Properties v12{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_PROPERTIES};
    VkPhysicalDeviceProperties2 props{.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, .pNext = &v12};
    vkGetPhysicalDeviceProperties2(device.physical, &props);
    std::printf("float controls (fp32): SignedZeroInfNanPreserve %s, DenormPreserve %s, DenormFlushToZero %s\n",
                v12.shaderSignedZeroInfNanPreserveFloat32 ? "offered" : "not offered",
                v12.shaderDenormPreserveFloat32 ? "offered" : "not offered",
                v12.shaderDenormFlushToZeroFloat32 ? "offered" : "not offered");
    std::printf("fp16: shaderFloat16 %s; float controls: SignedZeroInfNanPreserve %s, DenormPreserve %s, "
                "DenormFlushToZero %s\n",
                device.has(vkt::Feature::ShaderFloat16) ? "offered" : "not offered",
                v12.shaderSignedZeroInfNanPreserveFloat16 ? "offered" : "not offered",
                v12.shaderDenormPreserveFloat16 ? "offered" : "not offered",
                v12.shaderDenormFlushToZeroFloat16 ? "offered" : "not offered");
    Json report = {{"device", device.info.name}, {"driver", device.info.driverName + " " + device.info.driverInfo}};

    //> checks
    std::vector<std::string> failures;
    std::string csv;
    if (only.count("shading") || only.count("fp16") || only.count("flush")) {
        const vkt::test::ShadingInputs inputs = vkt::test::shadingInputs(kStratified);
        if (only.count("shading")) report["shading"] = checkShadingFloat(device, code, inputs, failures);
        if (only.count("flush")) report["flush"] = checkFlushedInputs(device, dir, code, inputs, failures);
        if (only.count("fp16")) {
            if (device.has(vkt::Feature::ShaderFloat16))
                report["fp16"] = checkShadingHalf(device, dir, inputs, failures);
            else
                std::printf("fp16: not offered by this device; the fp16 checks did not run\n");
        }
    }
    if (only.count("colour")) report["colour"] = checkColour(device, code, failures);
    if (only.count("integrators")) report["integrators"] = checkIntegrators(device, code, failures);
    if (only.count("albedo")) report["albedo"] = checkAlbedo(device, code, csv, failures);
    //< checks

    if (options.has("--albedo") && !csv.empty()) vkt::writeFileAtomically(options.value("--albedo", ""), csv);
    if (options.has("--report")) vkt::writeFileAtomically(options.value("--report", ""), reportMarkdown(report));
    if (options.has("--json")) vkt::writeFileAtomically(options.value("--json", ""), report.dump(1) + "\n");
    if (!failures.empty()) {
        std::string all;
        for (const std::string& f : failures) all += (all.empty() ? "" : "; ") + f;
        throw vkt::Error(all);
    }
}

} // namespace

int main(int argc, char** argv) {
    return vkt::runChapter(argc, argv, kTool, run);
}
