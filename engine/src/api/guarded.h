// The API's boundary: every entry point runs its body through guarded(), which turns an internal
// exception into the public Status (by the error's kind and VkResult, see status_for.h) and logs it.
#pragma once
#include <new>
#include <stdexcept>
#include <string>

#include "api/status_for.h"
#include "core/error.h"
#include "tavs/tavs.h"

namespace tavs {

class Logger {
public:
    Logger(LogCallback cb, void* user) : cb_(cb), user_(user) {}
    void operator()(LogLevel level, const std::string& msg) const {
        if (cb_) cb_(user_, level, msg.c_str());
    }

private:
    LogCallback cb_;
    void* user_;
};

// Runs `f`, mapping exceptions to a Status (by the error's kind and VkResult) and logging the message.
template <class F>
Status guarded(const Logger& log, F&& f) {
    try {
        f();
        return Status::Ok;
    } catch (const Error& e) {
        log(LogLevel::Error, e.what());
        return statusFor(e);
    } catch (const std::bad_alloc&) {
        log(LogLevel::Error, "out of host memory");
        return Status::OutOfMemory;
    } catch (const std::exception& e) {
        log(LogLevel::Error, e.what());
        return Status::InternalError;
    }
}

}  // namespace tavs
