// Fuzzes chapter 10's glTF loading: tinygltf (without its image decoders) and the checks of
// accessors, indices, materials and nodes around it. The input is .gltf text or a .glb.
#include "error.hpp"
#include "fuzz_input.hpp"
#include "geometry.hpp"
#include "scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const vkt::Model model = vkt::loadGltf(vkt::fuzz::writeInput(data, size, ".gltf"));
        for (const vkt::PbrMesh& m : model.meshes)
            for (uint32_t i : m.indices)
                if (i >= m.vertices.size()) __builtin_trap();            // the loader promised every index in range
        if (model.instances.size() > vkt::kMaxObjects) __builtin_trap(); // the node-instance limit held
        for (const vkt::ModelInstance& i : model.instances)
            if (i.mesh < 0 || size_t(i.mesh) >= model.meshes.size()) __builtin_trap();
    } catch (const vkt::Error&) {
    }
    return 0;
}
