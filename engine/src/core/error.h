// Internal error type. Code inside the engine throws tavs::Error; the public API and the tools catch it
// at their boundary and turn it into a status code / exit code (nothing is thrown across the API).
// Callers decide by kind() and vkResult(), never by the message, which is for people.
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>

namespace tavs {

enum class ErrorKind {
    BadInput,     // malformed file, impossible parameter, missing file -> CLI exit 2
    Unsupported,  // the device lacks a feature, extension or format tavs needs -> CLI exit 1
    Vulkan,       // a Vulkan call failed (vkResult() says how) -> CLI exit 1
    Runtime,      // anything else that went wrong at run time -> CLI exit 1
};

class Error : public std::runtime_error {
public:
    // vkResult: the VkResult of the failed Vulkan call, 0 (VK_SUCCESS) when no call failed. Kept as its
    // integer value so core needs no Vulkan headers.
    Error(ErrorKind kind, const std::string& message, int32_t vkResult = 0)
        : std::runtime_error(message), kind_(kind), vkResult_(vkResult) {}
    ErrorKind kind() const { return kind_; }
    int32_t vkResult() const { return vkResult_; }

private:
    ErrorKind kind_;
    int32_t vkResult_;
};

[[noreturn]] inline void throwBadInput(const std::string& message) { throw Error(ErrorKind::BadInput, message); }
[[noreturn]] inline void throwUnsupported(const std::string& message) { throw Error(ErrorKind::Unsupported, message); }
[[noreturn]] inline void throwRuntime(const std::string& message) { throw Error(ErrorKind::Runtime, message); }

}  // namespace tavs
