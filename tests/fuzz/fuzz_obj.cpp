// Fuzzes chapter 09's OBJ loading: the line checks, tinyobjloader, index checks and mesh building.
#include "error.hpp"
#include "fuzz_input.hpp"
#include "model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const vkt::Mesh mesh = vkt::loadObj(vkt::fuzz::writeInput(data, size, ".obj"));
        for (uint32_t index : mesh.indices)
            if (index >= mesh.vertices.size()) __builtin_trap(); // every index must be in range
    } catch (const vkt::Error&) {
    }
    return 0;
}
