// A planted lesson file that only a tagged file (common/planted_harness.hpp) includes.
#pragma once

inline int plantedLesson() {
    return 1;
}
