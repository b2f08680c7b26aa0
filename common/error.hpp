// The error types shared by every chapter (design.md, "Errors").
//
// Every failure that is not an expected Vulkan result becomes one vkt::Error carrying one readable
// line: which call or which file failed and why. vkt::UsageError is the same for a bad command
// line. vkt::runChapter (app.hpp) turns them into exit codes 1 and 2. Chapter 01's check.hpp
// turns a failed Vulkan call into a vkt::Error.
//
// support: safe to skip on a first read.
#pragma once

#include <stdexcept>
#include <string>

namespace vkt {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

} // namespace vkt
