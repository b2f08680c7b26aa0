// Times chapter 10's effects plan (makePlan) on scenes of 10^3, 10^4 and 10^5 objects, to show
// that it grows linearly: each object is named once per material, through a set of its own. The
// sizes are interleaved and repeated, and each size's median is written with the range of its
// repeats.
//   plan_scaling OUT.csv [REPEATS]
#include "effects.hpp"
#include "geometry.hpp"
#include "scene.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: plan_scaling OUT.csv [REPEATS]\n");
        return 2;
    }
    const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 9;
    const std::vector<size_t> sizes = {1000, 10000, 100000};
    std::vector<vkt::Scene> scenes(sizes.size());
    for (size_t s = 0; s < sizes.size(); ++s) {
        vkt::Scene& scene = scenes[s];
        vkt::PbrMesh mesh = vkt::makeSphere();
        mesh.submeshes.push_back(mesh.submeshes.front()); // two parts of one material: named once
        scene.meshes.push_back(std::move(mesh));
        scene.materials.push_back(vkt::PbrMaterial{.name = "shared"});
        for (size_t i = 0; i < sizes[s]; ++i) scene.objects.push_back({"o" + std::to_string(i), 0, 0, glm::mat4(1.0f)});
    }
    std::vector<std::vector<double>> ms(sizes.size());
    size_t users = 0;
    for (int r = 0; r < repeats + 1; ++r) // the first round warms the allocator and caches, and is left out
        for (size_t s = 0; s < sizes.size(); ++s) {
            const auto start = std::chrono::steady_clock::now();
            const vkt::Plan plan = vkt::makePlan(scenes[s], 1);
            const double t =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            users = plan.variants.front().users.size();
            if (users != sizes[s]) {
                std::fprintf(stderr, "plan_scaling: %zu users for %zu objects\n", users, sizes[s]);
                return 1;
            }
            if (r > 0) ms[s].push_back(t);
        }
    std::ofstream out(argv[1]);
    out << "objects,repeats,median_ms,min_ms,max_ms,median_us_per_object\n";
    for (size_t s = 0; s < sizes.size(); ++s) {
        std::vector<double>& v = ms[s];
        std::sort(v.begin(), v.end());
        const double median = v[v.size() / 2];
        char line[160];
        std::snprintf(line, sizeof line, "%zu,%d,%.3f,%.3f,%.3f,%.3f\n", sizes[s], repeats, median, v.front(), v.back(),
                      median * 1000.0 / double(sizes[s]));
        out << line;
        std::printf("%s", line);
    }
    return out ? 0 : 1;
}
