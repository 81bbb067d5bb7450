// Internal error type. Code inside the engine throws tavs::Error; the public API and the tools catch it
// at their boundary and turn it into a status code / exit code (nothing is thrown across the API).
#pragma once
#include <stdexcept>
#include <string>

namespace tavs {

enum class ErrorKind {
    BadInput,  // malformed file, impossible parameter, missing file -> CLI exit 2
    Vulkan,    // a Vulkan call failed -> CLI exit 1
    Runtime,   // anything else that went wrong at run time -> CLI exit 1
};

class Error : public std::runtime_error {
public:
    Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
    ErrorKind kind() const { return kind_; }

private:
    ErrorKind kind_;
};

[[noreturn]] inline void throwBadInput(const std::string& message) { throw Error(ErrorKind::BadInput, message); }
[[noreturn]] inline void throwRuntime(const std::string& message) { throw Error(ErrorKind::Runtime, message); }

}  // namespace tavs
