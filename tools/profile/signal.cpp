#include "tools/profile/signal.h"

#include <csignal>

namespace tavs::profile {
namespace {

volatile std::sig_atomic_t gInterrupted = 0;

extern "C" void onInterrupt(int) { gInterrupted = 1; }

}  // namespace

void installInterruptHandler() {
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = SA_RESTART;  // the Vulkan waits in flight just carry on; we stop after them
    sigaction(SIGINT, &sa, nullptr);
}

bool interruptRequested() { return gInterrupted != 0; }
void requestInterrupt() { gInterrupted = 1; }

}  // namespace tavs::profile
