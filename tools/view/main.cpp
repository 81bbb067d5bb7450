// tavs-view: an interactive viewer, and a host of tavs's public API like tools/example_host (whose kit
// it uses: own device, own scene loading, own depth pre-pass). Per frame: depth pre-pass, tavs, then the
// viewer's forward Lambert pass adding tavs's scatter, blitted to the swapchain.
//
//   mouse drag: orbit   wheel: zoom   space: play / pause   1/2/3: full / hybrid / temporal
//   M: tint the pixels tavs marched this frame (the mask)   S: scatter only   Esc: quit
//
//   tavs-view [--scene FILE.glb] [--size WxH] [--method full|hybrid|temporal] [--validation]
//             [--show-mask] [--frames N --screenshot FILE.png]   (automation: N frames, write the image, exit)
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <string>

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <OpenImageIO/imageio.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "forward_pass.h"
#include "host_args.h"
#include "host_renderer.h"
#include "swapchain.h"

#ifndef TAVS_DEFAULT_SCENE
#define TAVS_DEFAULT_SCENE "assets/default_scene.glb"
#endif

namespace {

struct Orbit {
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
    bool playing = true, scatterOnly = false, showMask = false;
    int method = -1;  // pending method change (key 1/2/3)
};

void onKey(GLFWwindow* w, int key, int, int action, int) {
    if (action != GLFW_PRESS) return;
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (key == GLFW_KEY_SPACE) s->playing = !s->playing;
    if (key == GLFW_KEY_S) s->scatterOnly = !s->scatterOnly;
    if (key == GLFW_KEY_M) s->showMask = !s->showMask;
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_3) s->method = key - GLFW_KEY_1;
    if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(w, GLFW_TRUE);
}
void onButton(GLFWwindow* w, int button, int action, int) {
    auto* s = static_cast<State*>(glfwGetWindowUserPointer(w));
    if (button == GLFW_MOUSE_BUTTON_LEFT) {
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
    s->orbit.radius = std::clamp(s->orbit.radius * std::pow(0.9f, float(dy)), 0.2f, 100.0f);
}

Orbit orbitFromCamera(const host::Scene& scene) {
    const glm::mat4 camToWorld = glm::inverse(host::cameraView(scene, scene.worldTransforms(0.0)));
    const glm::vec3 eye(camToWorld[3]), fwd = glm::normalize(-glm::vec3(camToWorld[2]));
    Orbit o;
    o.radius = 4.0f;
    o.target = eye + o.radius * fwd;
    o.pitch = std::asin(std::clamp(-fwd.y, -1.0f, 1.0f));  // eye = target - r * dir, dir = fwd
    o.pitch = -o.pitch;
    o.yaw = std::atan2(fwd.x, -fwd.z);
    return o;
}

// color: RGBA8, in TRANSFER_SRC_OPTIMAL after the frame's blit.
bool writePng(const host::Device& device, const host::Image& color, const std::string& path) {
    const std::vector<uint8_t> pixels =
        host::readImage(device, color.image, color.width, color.height, 4, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_PIPELINE_STAGE_2_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    auto out = OIIO::ImageOutput::create(path);
    if (!out) return false;
    OIIO::ImageSpec spec(int(color.width), int(color.height), 4, OIIO::TypeDesc::UINT8);
    return out->open(path, spec) && out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) && out->close();
}

int usage() {
    std::fprintf(stderr,
                 "usage: tavs-view [--scene FILE.glb] [--size WxH] [--method full|hybrid|temporal] [--validation] "
                 "[--show-mask] [--frames N --screenshot FILE.png]\n");
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string scenePath = TAVS_DEFAULT_SCENE, screenshot;
    uint32_t width = 640, height = 480;
    int frames = 0;  // 0: until the window closes
    bool validation = false, showMask = false;
    tavs::Method method = tavs::Method::Temporal;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const bool more = i + 1 < argc;
        if (a == "--scene" && more)
            scenePath = argv[++i];
        else if (a == "--screenshot" && more)
            screenshot = argv[++i];
        else if (a == "--frames" && more)
            frames = std::atoi(argv[++i]);
        else if (a == "--validation")
            validation = true;
        else if (a == "--show-mask")
            showMask = true;
        else if (a == "--size" && more) {
            if (!host::parseSize(argv[++i], width, height)) return usage();
        } else if (a == "--method" && more) {
            const auto m = host::methodFromName(argv[++i]);
            if (!m) return usage();
            method = *m;
        } else
            return usage();
    }
    if (frames < 0 || (!screenshot.empty() && frames == 0)) return usage();
    if (!glfwInit()) {
        std::fprintf(stderr, "tavs-view: error: glfwInit failed (no display?)\n");
        return 1;
    }
    int rc = 0;
    GLFWwindow* window = nullptr;
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    try {
        const host::Scene scene = host::loadScene(scenePath);
        glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
        window = glfwCreateWindow(int(width), int(height), "tavs-view", nullptr, nullptr);
        if (!window) throw std::runtime_error("glfwCreateWindow failed");
        State state;
        state.orbit = orbitFromCamera(scene);
        state.showMask = showMask;
        glfwSetWindowUserPointer(window, &state);
        glfwSetKeyCallback(window, onKey);
        glfwSetMouseButtonCallback(window, onButton);
        glfwSetCursorPosCallback(window, onCursor);
        glfwSetScrollCallback(window, onScroll);

        host::DeviceOptions dopt;
        dopt.validation = validation;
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
            options.settings.method = method;
            options.settings.exportMask = true;  // the M key shows it
            host::ExampleHost app(device, scene, options);
            view::ForwardPass forward(device, options.framesInFlight);
            auto makeColor = [&] {
                return device.createImage(VK_FORMAT_R8G8B8A8_UNORM, app.width(), app.height(),
                                          VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                          VK_IMAGE_ASPECT_COLOR_BIT);
            };
            host::Image color = makeColor();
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
                device.destroy(color);
                color = makeColor();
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
                const glm::mat4 viewM = state.orbit.view();
                std::memcpy(in.camera.view, glm::value_ptr(viewM), sizeof in.camera.view);
                view::ForwardParams fp;
                fp.viewProj = glm::make_mat4(in.camera.projection) * viewM;
                fp.cameraPos = state.orbit.eye();
                fp.light = in.light;
                fp.medium = in.medium;
                fp.scatterOnly = state.scatterOnly;
                fp.showMask = state.showMask;
                host::FrameHooks hooks;
                hooks.wait = acquire;
                hooks.waitStage = VK_PIPELINE_STAGE_TRANSFER_BIT;
                hooks.signal = swapchain.renderDone(imageIndex);
                const VkImage target = swapchain.image(imageIndex);
                const uint32_t slot = app.slot();
                hooks.afterTavs = [&](VkCommandBuffer cmd, const tavs::FrameOutputs& out) {
                    forward.record(cmd, slot, color, app.depth(), out.scatterView, out.maskView, scene, app.meshes(),
                                   app.world(), fp);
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
                    title += state.scatterOnly ? " | scatter only" : "";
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
            if (!screenshot.empty()) {
                if (!writePng(device, color, screenshot)) throw std::runtime_error("cannot write " + screenshot);
                std::printf("tavs-view: %d frames, %ux%u screenshot written to %s\n", frame, color.width, color.height,
                            screenshot.c_str());
            }
            for (VkSemaphore s : acquired) vkDestroySemaphore(device.device(), s, nullptr);
            device.destroy(color);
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
