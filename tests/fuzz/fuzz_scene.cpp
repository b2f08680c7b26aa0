// Fuzzes chapter 10's scene files: the JSON parser and every check of the fields.
#include "error.hpp"
#include "fuzz_input.hpp"
#include "scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const vkt::Scene scene = vkt::loadScene(vkt::fuzz::writeInput(data, size, ".json"));
        for (const vkt::SceneObject& o : scene.objects)
            if (o.mesh < 0 || size_t(o.mesh) >= scene.meshes.size()) __builtin_trap();
        if (scene.lights.size() > vkt::kMaxLights || scene.objects.size() > vkt::kMaxObjects) __builtin_trap();
    } catch (const vkt::Error&) {
    }
    return 0;
}
