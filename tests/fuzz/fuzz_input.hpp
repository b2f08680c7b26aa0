// libFuzzer harness helper: the loaders under test take a path, so each input is written to a
// file of this process's own first. A vkt::Error is the expected answer to bad input; anything
// else (another exception, a crash, a hang, a sanitizer report) is a bug that libFuzzer reports.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace vkt::fuzz {

inline std::string writeInput(const uint8_t* data, size_t size, const char* extension) {
    const std::string path = "/tmp/vkt-fuzz-" + std::to_string(getpid()) + extension;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) __builtin_trap();
    if (size > 0 && std::fwrite(data, 1, size, f) != size) __builtin_trap();
    std::fclose(f);
    return path;
}

} // namespace vkt::fuzz
