// Progress of long runs on stderr: frames done/total, elapsed, ETA. On a terminal one line redrawn in
// place; otherwise (with --progress) a line at most every second.
#pragma once
#include <chrono>
#include <string>

namespace tavs::profile {

class Progress {
public:
    // enabled: --progress given; a terminal on stderr enables it too.
    Progress(bool forced, std::string label);
    void setLabel(std::string label) { label_ = std::move(label); }
    void update(size_t done, size_t total);
    void finish();  // ends the redrawn line
    bool enabled() const { return enabled_; }

private:
    bool enabled_, tty_;
    std::string label_;
    std::chrono::steady_clock::time_point start_, lastPrint_;
    bool printed_ = false;
};

}  // namespace tavs::profile
