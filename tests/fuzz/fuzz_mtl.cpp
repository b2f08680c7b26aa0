// Fuzzes the .mtl values (chapter 09's loadObj, chapter 10's loadObjModel): the input is a
// material library, read for a one-triangle OBJ that names it. Whatever the bytes, a model that
// loads has every material value in its range (materialProblem); anything else is a vkt::Error.
#include "error.hpp"
#include "fuzz_input.hpp"
#include "geometry.hpp"

#include <unistd.h>

#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string obj = [] { // beside the library writeInput makes, naming it
        const std::string text = "mtllib vkt-fuzz-" + std::to_string(getpid()) +
                                 ".mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl a\nf 1 2 3\nusemtl b\nf 1 3 2\n";
        return vkt::fuzz::writeInput(reinterpret_cast<const uint8_t*>(text.data()), text.size(), "-model.obj");
    }();
    vkt::fuzz::writeInput(data, size, ".mtl");
    try {
        for (const vkt::PbrMaterial& m : vkt::loadObjModel(obj).materials)
            if (!vkt::materialProblem(m).empty()) __builtin_trap();
    } catch (const vkt::Error&) {
    }
    return 0;
}
