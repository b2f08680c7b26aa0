// A scope guard: runs a release action when the scope ends, on every path, exceptions included.
// Chapters write it right after creating an object they teach, so creation and destruction sit
// side by side, and guards run in reverse order of declaration: the reverse order of creation.
#pragma once

#include <utility>

namespace vkt {

template <typename Release> class OnExit {
  public:
    explicit OnExit(Release release) : release_(std::move(release)) {}
    OnExit(const OnExit&) = delete;
    OnExit& operator=(const OnExit&) = delete;
    ~OnExit() { release_(); }

  private:
    Release release_;
};

} // namespace vkt
