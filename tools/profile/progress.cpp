#include "tools/profile/progress.h"

#include <cstdio>

#include <unistd.h>

namespace tavs::profile {

Progress::Progress(bool forced, std::string label)
    : tty_(isatty(STDERR_FILENO) != 0), label_(std::move(label)), start_(std::chrono::steady_clock::now()) {
    enabled_ = forced || tty_;
}

void Progress::update(size_t done, size_t total) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!tty_ && printed_ && now - lastPrint_ < std::chrono::seconds(1) && done < total) return;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = done > 0 ? elapsed / double(done) * double(total - done) : 0.0;
    std::fprintf(stderr, "%s%s %zu/%zu frames, %.1f s elapsed, ETA %.1f s%s", tty_ ? "\r\033[K" : "", label_.c_str(),
                 done, total, elapsed, eta, tty_ ? "" : "\n");
    std::fflush(stderr);
    lastPrint_ = now;
    printed_ = true;
}

void Progress::finish() {
    if (enabled_ && tty_ && printed_) std::fputc('\n', stderr);
    printed_ = false;
}

}  // namespace tavs::profile
