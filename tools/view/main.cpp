// tavs-view: an interactive viewer, and a host of tavs's public API like tools/example_host (whose kit
// it uses: own device, own scene loading, own depth pre-pass, own shadow map, which it hands tavs). Per
// frame: depth pre-pass and shadow map, tavs, then the viewer's forward pass shading surfaces as tavs's
// surface pass does (against the same shadow map), and the compose pass adding tavs's scatter and
// tonemapping as tavs-render's PNGs are, blitted to the swapchain. It shows the scene's camera (and its
// animation) until the mouse moves it.
//
//   mouse drag: orbit   wheel: zoom   space: play / pause   1/2/3: full / hybrid / temporal
//   M: tint the pixels tavs marched this frame (the mask)   S: beauty / scatter only / surface only   Esc: quit
//
//   tavs-view [--scene FILE.glb] [--size WxH] [--method full|hybrid|temporal] [--validation] [--show-mask]
//             [--show beauty|scatter|surface] [--exposure X] [--frames N --screenshot FILE.png|FILE.exr]
//   (automation: N frames at t = k / 30, then the image: .png as shown, .exr the linear radiance, exit)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>
#include <string>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "compose_pass.h"
#include "forward_pass.h"
#include "host_args.h"
#include "host_renderer.h"
#include "screenshot.h"
#include "swapchain.h"
#include "view_args.h"

#ifndef TAVS_DEFAULT_SCENE
#define TAVS_DEFAULT_SCENE "assets/default_scene.glb"
#endif

namespace {

struct Orbit {
    bool active = false;  // false: the scene's camera (until the first drag or zoom)
    glm::vec3 target{0.0f};
    float yaw = 0.0f, pitch = 0.0f, radius = 4.0f;
    bool dragging = false;
    double lastX = 0, lastY = 0;
    glm::vec3 eye() const {
        return target -
               radius * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw));
    }
    glm::mat4 view() const { return glm::lookAtRH(eye(), target, glm::vec3(0, 1, 0)); }
};

struct State {
    Orbit orbit;
    glm::mat4 sceneView{1.0f};  // the scene camera's view this frame: where the orbit starts from
    bool playing = true, showMask = false;
    view::ViewMode mode = view::ViewMode::Beauty;
    int method = -1;  // pending method change (key 1/2/3)
};

const char* modeName(view::ViewMode m) {
    return m == view::ViewMode::Scatter ? "scatter" : m == view::ViewMode::Surface ? "surface" : "beauty";
}

Orbit orbitFromView(const glm::mat4& view) {
    const glm::mat4 camToWorld = glm::inverse(view);
    const glm::vec3 eye(camToWorld[3]), fwd = glm::normalize(-glm::vec3(camToWorld[2]));
    Orbit o;
    o.active = true;
    o.radius = 4.0f;
    o.target = eye + o.radius * fwd;  // eye = target - r * dir with dir = fwd
    o.pitch = -std::asin(std::clamp(-fwd.y, -1.0f, 1.0f));
    o.yaw = std::atan2(fwd.x, -fwd.z);
    return o;
}

void onKey(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (key == GLFW_KEY_SPACE) s->playing = !s->playing;
    if (key == GLFW_KEY_S) s->mode = view::ViewMode((uint32_t(s->mode) + 1) % 3);
    if (key == GLFW_KEY_M) s->showMask = !s->showMask;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_3) s->method = key - GLFW_KEY_1;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
}
void onButton(GLFWwindow* w, int button, int action, int) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
        if (!s->orbit.active) s->orbit = orbitFromView(s->sceneView);
        s->orbit.dragging = action == GLFW_PRESS;
        glfwGetCursorPos(w, &s->orbit.lastX, &s->orbit.lastY);
    }
}
void onCursor(GLFWwindow* w, double x, double y) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (!s->orbit.dragging) return;
    s->orbit.yaw += float(x - s->orbit.lastX) * 0.005f;
    s->orbit.pitch = std::clamp(s->orbit.pitch + float(y - s->orbit.lastY) * 0.005f, -1.5f, 1.5f);
    s->orbit.lastX = x;
    s->orbit.lastY = y;
}
void onScroll(GLFWwindow* w, double, double dy) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (!s->orbit.active) s->orbit = orbitFromView(s->sceneView);
    s->orbit.radius = std::clamp(s->orbit.radius * std::pow(0.9f, float(dy)), 0.2f, 100.0f);
}

}  // namespace

int main(int argc, char** argv) {
    const std::optional<view::ViewArgs> parsed = view::parseViewArgs(argc, argv, TAVS_DEFAULT_SCENE);
    if (!parsed) return 2;
    const view::ViewArgs& args = *parsed;
    const int frames = args.frames;
    if (!glfwInit()) {
        std::fprintf(stderr, "tavs-view: error: glfwInit failed (no display?)\n");
        return 1;
    }
    int rc = 0;
    GLFWwindow* window = nullptr;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    try {
        const host::Scene scene = host::loadScene(args.scene);
        for (const std::string& w : scene.warnings) std::fprintf(stderr, "tavs-view: warning: %s\n", w.c_str());
        // The forward pass shades with one light, so tavs gets that one too (the picture stays one lighting).
        if (scene.lights.size() > 1)
            std::fprintf(stderr, "tavs-view: warning: %s: lights 1..%zu: only the first light is shown\n",
                         args.scene.c_str(), scene.lights.size() - 1);
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window = glfwCreateWindow(int(args.width), int(args.height), "tavs-view", nullptr, nullptr);
        if (!window) throw std::runtime_error("glfwCreateWindow failed");
        State state;
        state.showMask = args.showMask;
        state.mode = args.mode;
        glfwSetWindowUserPointer(window, &state);
        glfwSetKeyCallback(window, onKey);
        glfwSetMouseButtonCallback(window, onButton);
        glfwSetCursorPosCallback(window, onCursor);
        glfwSetScrollCallback(window, onScroll);

        host::DeviceOptions dopt;
        dopt.validation = args.validation;
        uint32_t n = 0;
        const char** ext = glfwGetRequiredInstanceExtensions(&n);
        if (!ext) throw std::runtime_error("GLFW found no Vulkan surface support");
        dopt.instanceExtensions.assign(ext, ext + n);
        dopt.swapchain = true;
        dopt.familyOk = [](VkInstance inst, VkPhysicalDevice pd, uint32_t f) {
            return glfwGetPhysicalDevicePresentationSupport(inst, pd, f) == GLFW_TRUE;
        };
        host::Device device(dopt);
        HOST_CHECK(glfwCreateWindowSurface(device.instance(), window, nullptr, &surface));
        struct SurfaceGuard {  // destroyed before the instance, on every path
            VkInstance instance;
            VkSurfaceKHR& surface;
            ~SurfaceGuard() {
                if (surface) vkDestroySurfaceKHR(instance, surface, nullptr);
                surface = VK_NULL_HANDLE;
            }
        } surfaceGuard{device.instance(), surface};
        {
            int fw = 0, fh = 0;
            glfwGetFramebufferSize(window, &fw, &fh);
            view::Swapchain swapchain(device, surface);
            swapchain.create(uint32_t(fw), uint32_t(fh));
            host::HostOptions options;
            options.width = swapchain.extent().width;
            options.height = swapchain.extent().height;
            options.settings.method = args.method;
            options.settings.exportMask = true;         // the M key shows it
            options.shadow = host::ShadowSource::Host;  // the viewer's own map, shading its surfaces and handed to tavs
            options.shadowMapSize = options.settings.shadowMapSize;  // the size tavs-render's map has
            host::ExampleHost app(device, scene, options);
            host::ShadowMapper& shadowMapper = *app.shadowMapper();
            view::ForwardPass forward(device, options.framesInFlight);
            view::ComposePass compose(device);
            // radiance: the forward pass's surface term, then the linear picture; display: tonemapped.
            auto makeRadiance = [&] {
                return device.createImage(
                    VK_FORMAT_R32G32B32A32_SFLOAT, app.width(), app.height(),
                    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                    VK_IMAGE_ASPECT_COLOR_BIT);
            };
            auto makeDisplay = [&] {
                return device.createImage(VK_FORMAT_R8G8B8A8_UNORM, app.width(), app.height(),
                                          VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                          VK_IMAGE_ASPECT_COLOR_BIT);
            };
            host::Image radiance = makeRadiance(), color = makeDisplay();
            std::vector<VkSemaphore> acquired(options.framesInFlight);
            for (VkSemaphore& s : acquired) {
                VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
                HOST_CHECK(vkCreateSemaphore(device.device(), &sci, nullptr, &s));
            }
            auto recreate = [&] {
                int w = 0, h = 0;
                glfwGetFramebufferSize(window, &w, &h);
                while ((w == 0 || h == 0) && !glfwWindowShouldClose(window)) {  // minimised: wait
                    glfwWaitEvents();
                    glfwGetFramebufferSize(window, &w, &h);
                }
                if (w == 0 || h == 0) return;
                HOST_CHECK(vkDeviceWaitIdle(device.device()));
                swapchain.create(uint32_t(w), uint32_t(h));
                const tavs::Status s = app.resize(swapchain.extent().width, swapchain.extent().height);
                if (s != tavs::Status::Ok) throw std::runtime_error(std::string("tavs resize: ") + tavs::statusName(s));
                device.destroy(radiance);
                device.destroy(color);
                radiance = makeRadiance();
                color = makeDisplay();
            };

            double t = 0.0, lastTime = glfwGetTime(), titleTime = 0.0;
            int frame = 0, framesSinceTitle = 0;
            while (!glfwWindowShouldClose(window) && (frames == 0 || frame < frames)) {
                glfwPollEvents();
                const double now = glfwGetTime();
                // Automation runs on a fixed clock (t = k / 30) so screenshots do not depend on speed.
                if (state.playing) t = frames ? double(frame) / 30.0 : t + (now - lastTime);
                lastTime = now;
                if (state.method >= 0) {
                    tavs::Settings s = options.settings;
                    s.method = tavs::Method(state.method);
                    s.width = app.width();
                    s.height = app.height();
                    const tavs::Status st = app.pass().setSettings(s);
                    if (st != tavs::Status::Ok)
                        throw std::runtime_error(std::string("tavs setSettings: ") + tavs::statusName(st));
                    options.settings.method = s.method;
                    state.method = -1;
                }
                int cw = 0, ch = 0;
                glfwGetFramebufferSize(window, &cw, &ch);
                if (cw == 0 || ch == 0 || uint32_t(cw) != swapchain.extent().width ||
                    uint32_t(ch) != swapchain.extent().height) {
                    recreate();
                    continue;
                }
                app.waitForSlot();
                const VkSemaphore acquire = acquired[app.slot()];
                uint32_t imageIndex = 0;
                const VkResult ar = vkAcquireNextImageKHR(device.device(), swapchain.handle(), UINT64_MAX, acquire,
                                                          VK_NULL_HANDLE, &imageIndex);
                if (ar == VK_ERROR_OUT_OF_DATE_KHR) {
                    recreate();
                    continue;
                }
                if (ar != VK_SUBOPTIMAL_KHR) HOST_CHECK(ar);

                tavs::FrameInputs in = app.inputs(t);
                in.additionalLights = nullptr;  // light 0 only, as the forward pass shades
                in.additionalLightCount = 0;
                state.sceneView = glm::make_mat4(in.camera.view);
                const glm::mat4 viewM = state.orbit.active ? state.orbit.view() : state.sceneView;
                std::memcpy(in.camera.view, glm::value_ptr(viewM), sizeof in.camera.view);
                view::ForwardParams fp;
                fp.viewProj = glm::make_mat4(in.camera.projection) * viewM;
                fp.cameraPos = glm::vec3(glm::inverse(viewM)[3]);
                fp.light = in.light;
                fp.medium = in.medium;
                fp.shadow.view = shadowMapper.image().view;
                fp.shadow.viewProj = shadowMapper.lightViewProj(in.light);
                fp.shadow.size = shadowMapper.size();
                fp.shadow.reversedZ = shadowMapper.reversedZ();
                fp.boundsMin = shadowMapper.sceneBoundsMin();
                fp.boundsMax = shadowMapper.sceneBoundsMax();
                view::ComposeParams cp;
                cp.mode = state.mode;
                cp.exposure = args.exposure;
                cp.showMask = state.showMask;
                host::FrameHooks hooks;
                hooks.wait = acquire;
                hooks.waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
                hooks.signal = swapchain.renderDone(imageIndex);
                const VkImage target = swapchain.image(imageIndex);
                const uint32_t slot = app.slot();
                hooks.afterTavs = [&](VkCommandBuffer cmd, const tavs::FrameOutputs& out) {
                    // The shadow map this frame rendered (tavs left it where shadowMapper.layout() says),
                    // sampled by the forward pass; the next frame's map starts from there.
                    host::imageBarrier(
                        cmd, shadowMapper.image().image, VK_IMAGE_ASPECT_DEPTH_BIT, shadowMapper.layout(),
                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
                    shadowMapper.setLayout(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
                    forward.record(cmd, slot, radiance, app.depth(), scene, app.meshes(), app.world(), fp);
                    compose.record(cmd, radiance, color, out.scatterView, out.maskView, cp);
                    host::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_TRANSFER_BIT, 0,
                                       VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT);
                    VkImageBlit blit{};
                    blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                    blit.srcOffsets[1] = blit.dstOffsets[1] = {int32_t(color.width), int32_t(color.height), 1};
                    vkCmdBlitImage(cmd, color.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
                    host::imageBarrier(cmd, target, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                       VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_PIPELINE_STAGE_2_TRANSFER_BIT,
                                       VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
                };
                tavs::FrameOutputs out;
                const tavs::Status st = app.frame(in, &out, &hooks);
                if (st != tavs::Status::Ok)
                    throw std::runtime_error(std::string("tavs record: ") + tavs::statusName(st));
                VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
                pi.waitSemaphoreCount = 1;
                pi.pWaitSemaphores = &hooks.signal;
                pi.swapchainCount = 1;
                VkSwapchainKHR sc = swapchain.handle();
                pi.pSwapchains = &sc;
                pi.pImageIndices = &imageIndex;
                const VkResult pr = vkQueuePresentKHR(device.queue(), &pi);
                if (pr == VK_ERROR_OUT_OF_DATE_KHR || pr == VK_SUBOPTIMAL_KHR)
                    recreate();
                else
                    HOST_CHECK(pr);
                ++frame;
                ++framesSinceTitle;
                if (now - titleTime > 0.5 || frames) {  // per-pass GPU times of the newest finished frame
                    tavs::PassTiming timings[16];
                    uint32_t count = 0;
                    std::string title = std::string("tavs-view | ") + host::methodName(options.settings.method);
                    if (options.settings.method == tavs::Method::Temporal)
                        title += std::string(" (") + out.temporalMode + ")";
                    title += state.playing ? "" : " | paused";
                    title += state.mode == view::ViewMode::Beauty ? "" : std::string(" | ") + modeName(state.mode);
                    title += state.showMask ? " | mask" : "";
                    if (app.pass().lastTimings(timings, 16, &count) == tavs::Status::Ok) {
                        double total = 0.0;
                        for (uint32_t i = 0; i < count && i < 16; ++i) {
                            char buf[96];
                            std::snprintf(buf, sizeof buf, " | %.31s %.1f", timings[i].name, timings[i].milliseconds);
                            title += buf;
                            total += timings[i].milliseconds;
                        }
                        char buf[64];
                        std::snprintf(buf, sizeof buf, " | GPU %.1f ms | %.1f fps", total,
                                      now > titleTime ? framesSinceTitle / (now - titleTime) : 0.0);
                        title += buf;
                    }
                    glfwSetWindowTitle(window, title.c_str());
                    if (frames) std::printf("%s\n", title.c_str());
                    titleTime = now;
                    framesSinceTitle = 0;
                }
            }
            HOST_CHECK(vkDeviceWaitIdle(device.device()));
            if (!args.screenshot.empty()) {
                view::writeScreenshot(device, color, radiance, args.screenshot);
                std::printf("tavs-view: %d frames, %ux%u %s screenshot written to %s\n", frame, color.width,
                            color.height, modeName(state.mode), args.screenshot.c_str());
            }
            for (VkSemaphore s : acquired) vkDestroySemaphore(device.device(), s, nullptr);
            device.destroy(color);
            device.destroy(radiance);
        }
        if (device.validationErrors()) {
            std::fprintf(stderr, "tavs-view: error: %u validation errors\n", device.validationErrors());
            rc = 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "tavs-view: error: %s\n", e.what());
        rc = 1;
    }
    if (window) glfwDestroyWindow(window);
    glfwTerminate();
    return rc;
}
