// A test-only interposer on a device's entry points (SQLite's discipline for malloc failures): every
// fallible allocation or creation call tavs makes (vkAllocate*, vkCreate*, vkMapMemory, vkBind*Memory,
// vkBegin/EndCommandBuffer, vkQueueSubmit2) is counted, and the Nth after arm() returns the armed
// VkResult without reaching the driver. It also tracks every live object tavs created through it, so a
// test can assert that a failed call left nothing behind.
//
// Hand getDeviceProcAddr() to tavs in place of the loader's (HostDevice::getDeviceProcAddr on the API
// path, vk::HeadlessOptions::getDeviceProcAddr on the tool path). Single-threaded tests only: the state
// is process-wide, one device at a time.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace tavs::test::fault {

// The entry points the interposer forwards to (the loader's by default).
void setRealGetDeviceProcAddr(PFN_vkGetDeviceProcAddr real);
PFN_vkGetDeviceProcAddr getDeviceProcAddr();

// The nth counted call from now (1-based) fails with `result`; every later call succeeds again.
void arm(uint64_t n, VkResult result);
void disarm();
uint64_t callsSinceArm();
bool fired();                    // the armed call was reached (and failed)
const std::string& firedCall();  // its entry point's name

// Objects created through the interposer and not yet destroyed ("VkImage 0x..."; command buffers die
// with their pool and are not listed).
size_t liveObjectCount();
std::vector<std::string> liveObjects();

}  // namespace tavs::test::fault
