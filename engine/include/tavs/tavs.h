// tavs public API: volumetric shadows (single-scattering light shafts through a homogeneous medium) as a
// render pass inside a host engine that owns the Vulkan device, the frame loop and the depth buffer.
//
//   1. createPass() with the host's VkInstance / VkPhysicalDevice / VkDevice, queue family and
//      vkGetInstanceProcAddr / vkGetDeviceProcAddr (tavs loads every entry point through them).
//   2. registerMesh() for every mesh that casts shadows (positions + triangle indices, object space).
//   3. Each frame: record() into the host's command buffer with the host's depth image, camera, lights
//      (up to 8), medium and the mesh instances with their transforms (mark the ones that move). tavs never submits,
//      never waits on the device and never throws or exits: every call returns a Status.
//   4. Sample the scatter image (output.scatterView, layout SHADER_READ_ONLY_OPTIMAL, RGBA32F linear
//      radiance to add to the host's lit surface colour).
//
// Synchronisation contract: record() waits for the host's depth writes (the stages/access the host
// states) and, unless restoreDepthLayout is false, leaves the depth image in the layout it came in with.
// The scatter image is left readable by fragment and compute shaders (its writes are made available and
// visible to FRAGMENT_SHADER | COMPUTE_SHADER sampled reads). Frames in flight: the host must not
// record frame N + framesInFlight before frame N's submission has finished (the usual fence discipline).
// Required device features (the host enables them): Vulkan 1.3 dynamicRendering and synchronization2,
// Vulkan 1.2 hostQueryReset, geometryShader, depthClamp, independentBlend, and VK_KHR_push_descriptor;
// requiredDeviceFeatures() fills them in for vkCreateDevice and checkDeviceSupport() tests a device.
#pragma once
#include <cstdint>
#include <memory>

#include <vulkan/vulkan.h>

#include "tavs/version.h"

namespace tavs {

enum class Status : int32_t {
    Ok = 0,
    InvalidArgument,  // a null handle, an impossible parameter, an unknown mesh id, ...
    VersionMismatch,  // the header the host compiled against is not compatible with this library
    Unsupported,      // the device lacks a required feature / format
    OutOfMemory,
    DeviceLost,   // VK_ERROR_DEVICE_LOST: the pass is unusable; every later call returns DeviceLost
                  // at once without touching the device (no retry loop inside): destroy it
    VulkanError,  // any other failed Vulkan call (see the log message)
    InternalError,
};
const char* statusName(Status s);

enum class LogLevel : int32_t { Info, Warning, Error };
using LogCallback = void (*)(void* user, LogLevel level, const char* message);

struct HostDevice {
    uint32_t headerVersion = TAVS_VERSION;
    VkInstance instance = VK_NULL_HANDLE;
    VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
    VkDevice device = VK_NULL_HANDLE;
    uint32_t queueFamily = 0;
    PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
    PFN_vkGetDeviceProcAddr getDeviceProcAddr = nullptr;
    uint32_t framesInFlight = 2;                       // 1..8
    const VkAllocationCallbacks* allocator = nullptr;  // optional, used for every tavs-created object
    LogCallback log = nullptr;                         // optional
    void* logUser = nullptr;
    bool occlusionQueryPreciseEnabled = false;  // lets the temporal method measure mask coverage exactly
};

enum class Method : uint32_t { Full = 0, Hybrid = 1, Temporal = 2 };
// How the marcher visits the cells a method marches; both give the same image up to float rounding.
// Plain samples every cell; Minmax decides runs of cells lit or dark through a min/max pyramid of the shadow
// map and samples only the rest (docs/scattering.md, where the table says when it pays).
enum class March : uint32_t { Plain = 0, Minmax = 1 };

// Each field's valid range and default; createPass() and setSettings() return InvalidArgument for a
// value outside its range, and the log message names the field.
struct Settings {
    // 1..16384, no default (must be set): the host's render resolution (the depth image's size).
    uint32_t width = 0, height = 0;
    // Full, Hybrid or Temporal; default Temporal.
    Method method = Method::Temporal;
    // 1..4096, default 64: marching steps per marched interval.
    uint32_t steps = 64;
    // Any value, default 0: temporal: recompute everything every N frames (0 = never).
    uint32_t refresh = 0;
    // [0, 1], default 0.8: temporal: mask coverage above which every pixel is marched (measured).
    float maskThreshold = 0.8f;
    // [1.5, 64], default 2.5: temporal: shadow-volume slab half-width in shadow-map texels (at least
    // sqrt(2): the bilinear lookups reach that far).
    float maskDilationTexels = 2.5f;
    // 16..16384, default 1024: width and height of the shadow map tavs renders (unused for frames that
    // bring their own, FrameInputs::shadowMap).
    uint32_t shadowMapSize = 1024;
    // Finite and >= 0, default 1.25: constant depth bias of tavs's shadow map, in units of the depth
    // format's minimum resolvable difference.
    float shadowBiasConstant = 1.25f;
    // Finite and >= 0, default 4.0: slope-scaled depth bias of tavs's shadow map.
    float shadowBiasSlope = 4.0f;
    // Default false: also output the mask view (FrameOutputs::maskView), for diagnostics.
    bool exportMask = false;
    // Plain or Minmax, default Plain (since 0.4; a host built against an older header gets the default).
    March march = March::Plain;
    // 1, 2 or 4, default 1 (since 0.6; a host built against an older header gets the default): march one
    // pixel per marchScale x marchScale block, upsample by depth and re-march at full resolution the pixels
    // at depth edges and shadow boundaries (docs/scattering.md, "Reduced-resolution marching"). 1 marches
    // every pixel. Every method takes 2 and 4 (Method::Temporal: docs/temporal.md).
    uint32_t marchScale = 1;
    // Default true (since 0.7; a host built against an older header gets the default): temporal: a masked
    // pixel outside the moving instances' footprints is corrected by the cells whose shadow-map lookups
    // changed instead of marched whole (docs/temporal.md, "Differential re-marching"); the same result to
    // within rounding. Spot and directional lights with tavs's own shadow map.
    bool differential = true;
};

using MeshId = uint32_t;

struct MeshDesc {
    const float* positions = nullptr;  // xyz per vertex, object space
    uint32_t vertexCount = 0;
    const uint32_t* indices = nullptr;  // 3 per triangle
    uint32_t indexCount = 0;
};

// Column-major 4x4 matrices (GLM / OpenGL / Vulkan convention), world space in the host's units.
struct Instance {
    MeshId mesh = 0;
    float transform[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    bool moving = false;  // may move from frame to frame (the temporal method re-marches what it touches)
};

struct Camera {
    float view[16];               // world -> view
    float projection[16];         // view -> Vulkan clip space (y down, depth 0..1; reversed-Z allowed, see DepthInput)
    float farDistance = 1000.0f;  // distance a ray that hits nothing is integrated to
};

// Point: omnidirectional (KHR_lights_punctual `point`, intensity in candela); direction and cone angles
// are ignored. tavs renders its shadow map itself (FrameInputs::shadowMap must be null for it).
enum class LightType : uint32_t { Spot = 0, Directional = 1, Point = 2 };

struct Light {
    LightType type = LightType::Spot;
    float position[3] = {0, 0, 0};
    float direction[3] = {0, -1, 0};  // the direction light travels
    float color[3] = {1, 1, 1};
    float intensity = 1.0f;       // KHR_lights_punctual units
    float innerConeAngle = 0.0f;  // radians
    float outerConeAngle = 0.7853982f;
    // Spot and point: KHR_lights_punctual `range` (the distance where the light's 1/d^2 falls to zero),
    // finite and >= 0, 0 = infinite; ignored for directional. Appended in 0.5: a host built against an
    // older header passes the shorter struct (the library reads HostDevice::headerVersion).
    float range = 0.0f;
};

struct Medium {
    float sigmaA[3] = {0, 0, 0};  // absorption per unit length
    float sigmaS[3] = {0, 0, 0};  // scattering per unit length
    float g = 0.0f;               // Henyey-Greenstein asymmetry (-1, 1)
};

struct DepthInput {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;  // depth aspect only
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;                            // its layout when record() runs
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;  // the host's last writes
    VkAccessFlags2 access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    float clearDepth = 1.0f;  // the value of pixels nothing was drawn to (0 for reversed-Z)
    bool restoreLayout = true;
};

// Optional: the host's own shadow map for FrameInputs::light (never for additionalLights, whose shadow
// maps tavs always renders itself), instead of the one tavs renders from the registered
// instances. It must hold exactly the registered instances' depths at this frame's transforms (the
// shadow volumes and the temporal mask are built from those instances; the mask's exactness assumes the
// map shows no other caster), rendered from the light: for a spot light a perspective projection whose
// centre is light.position, for a directional light an orthographic projection along light.direction.
// Medium points outside the map's frustum count as lit; for a directional light the medium is lit only
// inside the map's frustum. Depth bias is the host's (it must push depths away from the light).
struct ShadowMapInput {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;      // depth aspect only, 2D, one mip level
    VkFormat format = VK_FORMAT_UNDEFINED;  // a depth format the device can sample
    uint32_t width = 0, height = 0;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // its layout when record() runs (not UNDEFINED)
    VkPipelineStageFlags2 stages = VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;  // the host's last writes
    VkAccessFlags2 access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    float lightViewProj[16];    // world -> the map's clip space (Vulkan: depth 0..1), column-major
    bool reversedZ = false;     // depth 1 nearest the light, 0 farthest (compared with GREATER_OR_EQUAL)
    bool restoreLayout = true;  // leave it in `layout` (else SHADER_READ_ONLY_OPTIMAL when tavs read it)
};

struct FrameInputs {
    DepthInput depth;
    // For `light` only. Null: tavs renders its own (Settings::shadowMapSize); additionalLights always use
    // tavs's own maps.
    const ShadowMapInput* shadowMap = nullptr;
    Camera camera;
    Light light;  // the first light
    Medium medium;
    const Instance* instances = nullptr;  // every shadow caster this frame
    uint32_t instanceCount = 0;
    bool reset = false;  // forget all history (a cut, a teleport)
    // The lights after `light` (0..7, so 8 in all), any mix of types; each gets its own shadow map (rendered
    // by tavs), shadow volumes and march, and the scatter image is the sum of every light's. More than 7,
    // or a count with a null pointer: InvalidArgument. Appended in 0.5 (an older header has one light).
    const Light* additionalLights = nullptr;
    uint32_t additionalLightCount = 0;
};

struct PassTiming {
    char name[32];
    double milliseconds;
    // The stage of the frame the pass belongs to: "upload", "shadow", "surface", "volumes", "mask",
    // "march", "combine" or "readback" (docs/profiling.md). Appended in 0.3: a host built against an
    // older header gets the older, shorter struct filled (the library reads HostDevice::headerVersion).
    char stage[16];
};

struct FrameOutputs {
    VkImage scatterImage = VK_NULL_HANDLE;  // tavs-owned, RGBA32F, valid until the next record() or resize()
    VkImageView scatterView = VK_NULL_HANDLE;
    VkImageLayout scatterLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    VkImageLayout depthLayout = VK_IMAGE_LAYOUT_UNDEFINED;  // the depth image's layout after record()
    // The host shadow map's layout after record() (tavs leaves it untouched when the frame needs no
    // shadow map: no caster inside the light's frustum, or nothing scatters).
    VkImageLayout shadowMapLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    const char* temporalMode = "";  // "full", "masked" or "reused" (temporal method), for diagnostics
    // With Settings::exportMask: R8_UNORM, 1 where this frame marched the pixel, 0 where it reused the
    // history; tavs-owned, SHADER_READ_ONLY_OPTIMAL, readable by vertex/fragment/compute shaders.
    VkImage maskImage = VK_NULL_HANDLE;
    VkImageView maskView = VK_NULL_HANDLE;
};

class VolumetricPass {
public:
    virtual ~VolumetricPass() = default;
    virtual Status registerMesh(const MeshDesc& mesh, MeshId* id) = 0;
    virtual Status record(VkCommandBuffer cmd, const FrameInputs& inputs, FrameOutputs* outputs) = 0;
    virtual Status resize(uint32_t width, uint32_t height) = 0;
    virtual Status setSettings(const Settings& settings) = 0;  // recreates what the change needs
    // GPU time per pass of the newest frame whose timestamps are available (never waits).
    virtual Status lastTimings(PassTiming* timings, uint32_t capacity, uint32_t* count) = 0;
    // After OutOfMemory or VulkanError the pass is as it was before the call and may be used on:
    // registerMesh registered nothing, setSettings kept the previous settings, and a failed record()
    // may be repeated for the same frame (what it had recorded into cmd may still be submitted).
    // DeviceLost is final (see Status).
};

// Creates the pass. On failure *pass is null, nothing tavs created is left on the device, and the log
// callback has the reason.
Status createPass(const HostDevice& device, const Settings& settings, std::unique_ptr<VolumetricPass>* pass);

// What the host enables in vkCreateDevice for tavs. requiredDeviceFeatures() fills every field and
// links the chain inside the struct: features2.pNext = &v12, v12.pNext = &v13, v13.pNext = nullptr.
//
//   tavs::RequiredDeviceFeatures req;
//   tavs::requiredDeviceFeatures(&req);
//   req.features2.features.samplerAnisotropy = VK_TRUE;  // the host's own features: set them here, and
//   req.v13.pNext = &myOtherFeatures;                    // chain further structs after v13
//   std::vector<const char*> exts(req.extensions, req.extensions + req.extensionCount);  // + the host's
//   createInfo.pNext = &req.features2;  // pEnabledFeatures stays null
//
// Do not chain another VkPhysicalDeviceVulkan12Features / 13Features (each may appear once): set the
// host's flags in v12 / v13. Optional: occlusionQueryPrecise where the device has it (then set
// HostDevice::occlusionQueryPreciseEnabled). The chain points into the struct, so it cannot be copied;
// the extension names are static strings of the library.
struct RequiredDeviceFeatures {
    RequiredDeviceFeatures() = default;
    RequiredDeviceFeatures(const RequiredDeviceFeatures&) = delete;
    RequiredDeviceFeatures& operator=(const RequiredDeviceFeatures&) = delete;

    VkPhysicalDeviceFeatures2 features2{};
    VkPhysicalDeviceVulkan12Features v12{};
    VkPhysicalDeviceVulkan13Features v13{};
    const char* const* extensions = nullptr;
    uint32_t extensionCount = 0;
};
void requiredDeviceFeatures(RequiredDeviceFeatures* out);

// Whether a physical device can run tavs (Vulkan 1.3, the features and extensions above, a graphics +
// compute queue family with timestamps): Ok, or Unsupported with one log message listing everything it
// lacks; InvalidArgument for null handles. Queries only the physical device.
Status checkDeviceSupport(VkInstance instance, VkPhysicalDevice physicalDevice,
                          PFN_vkGetInstanceProcAddr getInstanceProcAddr, LogCallback log = nullptr,
                          void* logUser = nullptr);

}  // namespace tavs
