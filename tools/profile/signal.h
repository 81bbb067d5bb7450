// Ctrl-C handling: SIGINT only sets a flag; the frame loops check it between frames, so a run stops
// after the current frame and still writes everything it measured.
#pragma once

namespace tavs::profile {

void installInterruptHandler();
bool interruptRequested();
void requestInterrupt();                   // what the handler does (tests, or a caller that wants to stop early)
constexpr int kInterruptedExitCode = 130;  // 128 + SIGINT, as shells report it

}  // namespace tavs::profile
