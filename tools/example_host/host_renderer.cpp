#include "host_renderer.h"

#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <glm/gtc/type_ptr.hpp>

#include "shaders/embedded.h"

namespace host {

void logToStderr(void*, tavs::LogLevel level, const char* message) {
    if (level != tavs::LogLevel::Info) std::fprintf(stderr, "tavs: %s\n", message);
}

MeshSet::MeshSet(const Device& device, const Scene& scene, tavs::VolumetricPass* pass) : device_(device) {
    try {
        for (const Primitive& p : scene.primitives) {
            GpuMesh m;
            const size_t vertices = p.positions.size() / 3;
            m.vertices = device.createBuffer(vertices * 6 * sizeof(float), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
            meshes_.push_back(m);  // owned from here (destroyed on failure)
            auto* v = static_cast<float*>(m.vertices.mapped);
            for (size_t i = 0; i < vertices; ++i) {
                std::memcpy(v + 6 * i, &p.positions[3 * i], 3 * sizeof(float));
                std::memcpy(v + 6 * i + 3, &p.normals[3 * i], 3 * sizeof(float));
            }
            meshes_.back().indices =
                device.createBuffer(p.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
            std::memcpy(meshes_.back().indices.mapped, p.indices.data(), p.indices.size() * sizeof(uint32_t));
            meshes_.back().indexCount = uint32_t(p.indices.size());
            if (pass) {
                // tavs keeps its own copy (it builds triangle adjacency for the shadow volumes).
                tavs::MeshDesc desc;
                desc.positions = p.positions.data();
                desc.vertexCount = uint32_t(vertices);
                desc.indices = p.indices.data();
                desc.indexCount = uint32_t(p.indices.size());
                const tavs::Status s = pass->registerMesh(desc, &meshes_.back().id);
                if (s != tavs::Status::Ok)
                    throw std::runtime_error(std::string("tavs registerMesh: ") + tavs::statusName(s));
            }
        }
    } catch (...) {
        for (GpuMesh& m : meshes_) {
            device_.destroy(m.vertices);
            device_.destroy(m.indices);
        }
        throw;
    }
}

MeshSet::~MeshSet() {
    for (GpuMesh& m : meshes_) {
        device_.destroy(m.vertices);
        device_.destroy(m.indices);
    }
}

DepthPrepass::DepthPrepass(const Device& device, const DepthPassOptions& options) : device_(device), options_(options) {
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 2 * sizeof(glm::mat4)};
    VkPipelineLayoutCreateInfo lci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    lci.pushConstantRangeCount = 1;
    lci.pPushConstantRanges = &push;
    HOST_CHECK(vkCreatePipelineLayout(device.device(), &lci, nullptr, &layout_));
    MeshPipelineDesc desc;
    desc.layout = layout_;
    desc.vertexShader = tavs::shaders::host_depth_vert();
    desc.depthCompare = options.reversedZ ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS;
    desc.biasConstant = options.biasConstant;
    desc.biasSlope = options.biasSlope;
    try {
        pipeline_ = createMeshPipeline(device, desc);
    } catch (...) {
        vkDestroyPipelineLayout(device.device(), layout_, nullptr);
        throw;
    }
}

DepthPrepass::~DepthPrepass() {
    vkDestroyPipeline(device_.device(), pipeline_, nullptr);
    vkDestroyPipelineLayout(device_.device(), layout_, nullptr);
}

void DepthPrepass::record(VkCommandBuffer cmd, const Image& depth, const Scene& scene, const MeshSet& meshes,
                          const std::vector<glm::mat4>& world, const glm::mat4& viewProj) const {
    VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    da.imageView = depth.view;
    da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    da.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    da.clearValue.depthStencil = {options_.reversedZ ? 0.0f : 1.0f, 0};
    VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
    ri.renderArea = {{0, 0}, {depth.width, depth.height}};
    ri.layerCount = 1;
    ri.pDepthAttachment = &da;
    vkCmdBeginRendering(cmd, &ri);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    setViewport(cmd, depth.width, depth.height);
    for (const Draw& d : scene.draws) {
        const GpuMesh& m = meshes[d.primitive];
        // viewProj and model separately, multiplied in the shader exactly as tavs-view's forward pass does
        // (precise), so a later pass testing against this depth gets bit-identical depths.
        const glm::mat4 matrices[2] = {viewProj, world[d.node]};
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof matrices, matrices);
        VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &m.vertices.buffer, &offset);
        vkCmdBindIndexBuffer(cmd, m.indices.buffer, 0, VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cmd, m.indexCount, 1, 0, 0, 0);
    }
    vkCmdEndRendering(cmd);
}

namespace {

// The camera depth image: rendered by the pre-pass, sampled by tavs, copied out by tests.
Image createDepthImage(const Device& device, uint32_t width, uint32_t height) {
    return device.createImage(
        kDepthFormat, width, height,
        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
        VK_IMAGE_ASPECT_DEPTH_BIT);
}

}  // namespace

ExampleHost::ExampleHost(Device& device, const Scene& scene, const HostOptions& options)
    : device_(device), scene_(scene), width_(options.width), height_(options.height) {
    // 1. The pass, from the host's handles.
    tavs::HostDevice hd = device.hostDevice(options.framesInFlight);
    hd.allocator = options.allocator;
    if (options.getDeviceProcAddr) hd.getDeviceProcAddr = options.getDeviceProcAddr;
    hd.headerVersion = options.headerVersion;
    hd.log = &logToStderr;
    tavs::Settings settings = options.settings;
    settings.width = width_;
    settings.height = height_;
    const tavs::Status s = tavs::createPass(hd, settings, &pass_);
    if (s != tavs::Status::Ok) throw std::runtime_error(std::string("tavs::createPass: ") + tavs::statusName(s));
    try {
        // 2. Every mesh, once.
        meshes_ = std::make_unique<MeshSet>(device, scene, pass_.get());
        prepass_ = std::make_unique<DepthPrepass>(device);
        if (options.shadow != ShadowSource::Tavs)
            shadowMapper_ = std::make_unique<ShadowMapper>(device, scene, options.shadowMapSize,
                                                           options.shadow == ShadowSource::HostReversedZ);
        restoreShadowLayout_ = options.restoreShadowLayout;
        record_ = options.record;
        depth_ = createDepthImage(device, width_, height_);
        VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pci.queueFamilyIndex = device.family();
        HOST_CHECK(vkCreateCommandPool(device.device(), &pci, nullptr, &pool_));
        cmds_.resize(options.framesInFlight);
        VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        cai.commandPool = pool_;
        cai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        cai.commandBufferCount = options.framesInFlight;
        HOST_CHECK(vkAllocateCommandBuffers(device.device(), &cai, cmds_.data()));
        for (uint32_t i = 0; i < options.framesInFlight; ++i) {
            VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            fci.flags = VK_FENCE_CREATE_SIGNALED_BIT;
            VkFence f = VK_NULL_HANDLE;
            HOST_CHECK(vkCreateFence(device.device(), &fci, nullptr, &f));
            fences_.push_back(f);
        }
    } catch (...) {
        release();
        throw;
    }
}

ExampleHost::~ExampleHost() { release(); }

void ExampleHost::release() {
    waitIdle();
    pass_.reset();  // after the device is idle: tavs's resources may be in use until then
    for (VkFence f : fences_) vkDestroyFence(device_.device(), f, nullptr);
    fences_.clear();
    if (pool_) vkDestroyCommandPool(device_.device(), pool_, nullptr);
    pool_ = VK_NULL_HANDLE;
    device_.destroy(depth_);
    prepass_.reset();
    shadowMapper_.reset();
    meshes_.reset();
}

void ExampleHost::waitIdle() const {
    if (device_.device()) vkDeviceWaitIdle(device_.device());
}

tavs::FrameInputs ExampleHost::inputs(double t) {
    world_ = scene_.worldTransforms(t);
    instances_.clear();
    for (const Draw& d : scene_.draws) {
        tavs::Instance inst;
        inst.mesh = (*meshes_)[d.primitive].id;
        std::memcpy(inst.transform, glm::value_ptr(world_[d.node]), sizeof inst.transform);
        inst.moving = scene_.nodeMoving(d.node);
        instances_.push_back(inst);
    }
    tavs::FrameInputs in;
    const glm::mat4 view = cameraView(scene_, world_);
    const glm::mat4 proj = vulkanPerspective(scene_.yfov, float(width_) / float(height_), scene_.znear, scene_.zfar);
    std::memcpy(in.camera.view, glm::value_ptr(view), sizeof in.camera.view);
    std::memcpy(in.camera.projection, glm::value_ptr(proj), sizeof in.camera.projection);
    in.camera.farDistance = scene_.zfar;
    lights_ = worldLights(scene_, world_);
    in.light = lights_[0];
    in.additionalLights = lights_.size() > 1 ? lights_.data() + 1 : nullptr;
    in.additionalLightCount = uint32_t(lights_.size() - 1);
    in.medium = scene_.medium;
    in.instances = instances_.data();
    in.instanceCount = uint32_t(instances_.size());
    return in;
}

void ExampleHost::waitForSlot() const {
    HOST_CHECK(vkWaitForFences(device_.device(), 1, &fences_[slot()], VK_TRUE, UINT64_MAX));
}

tavs::Status ExampleHost::frame(const tavs::FrameInputs& given, tavs::FrameOutputs* out, const FrameHooks* hooks) {
    const size_t slot = size_t(frame_ % cmds_.size());
    // Frames in flight: wait for the submission that last used this slot (and tavs's slot with it).
    HOST_CHECK(vkWaitForFences(device_.device(), 1, &fences_[slot], VK_TRUE, UINT64_MAX));
    HOST_CHECK(vkResetFences(device_.device(), 1, &fences_[slot]));
    VkCommandBuffer cmd = cmds_[slot];
    HOST_CHECK(vkResetCommandBuffer(cmd, 0));
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    HOST_CHECK(vkBeginCommandBuffer(cmd, &bi));

    // The host's depth pre-pass. The barrier states the layout the host believes the image is in: if tavs
    // had not restored it, validation would report the mismatch here.
    imageBarrier(cmd, depth_.image, VK_IMAGE_ASPECT_DEPTH_BIT, depthLayout_, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
                     VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                 VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                 VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT);
    depthLayout_ = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    const glm::mat4 viewProj = glm::make_mat4(given.camera.projection) * glm::make_mat4(given.camera.view);
    // The pre-pass draws the host's own scene at the transforms inputs() gave tavs.
    if (world_.size() != scene_.nodes.size()) world_ = scene_.worldTransforms(0.0);
    prepass_->record(cmd, depth_, scene_, *meshes_, world_, viewProj);
    // The host's own shadow map of the same transforms (unless the caller brings one).
    tavs::ShadowMapInput shadowMap;
    const bool ownShadowMap = shadowMapper_ && !given.shadowMap;
    if (ownShadowMap) {
        shadowMap = shadowMapper_->record(cmd, *meshes_, world_, given.light);
        shadowMap.restoreLayout = restoreShadowLayout_;
    }

    // tavs, into the same command buffer: it waits for the depth writes stated here and restores the layout.
    tavs::FrameInputs in = given;
    in.depth.image = depth_.image;
    in.depth.view = depth_.view;
    in.depth.format = kDepthFormat;
    in.depth.layout = depthLayout_;
    in.depth.stages = VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    // Read too: tavs's restoring barrier makes its layout transition visible to these accesses, and the
    // host's later depth tests read.
    in.depth.access = VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    in.depth.clearDepth = 1.0f;
    in.depth.restoreLayout = given.depth.restoreLayout;
    if (ownShadowMap) in.shadowMap = &shadowMap;
    tavs::FrameOutputs o;
    const tavs::Status s = record_ ? record_(*pass_, cmd, in, &o) : pass_->record(cmd, in, &o);
    if (s == tavs::Status::Ok) {
        depthLayout_ = o.depthLayout;
        if (ownShadowMap) shadowMapper_->setLayout(o.shadowMapLayout);
        last_ = o;
        if (out) *out = o;
        if (hooks && hooks->afterTavs) hooks->afterTavs(cmd, o);
    }
    HOST_CHECK(vkEndCommandBuffer(cmd));
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    if (hooks && hooks->wait) {
        si.waitSemaphoreCount = 1;
        si.pWaitSemaphores = &hooks->wait;
        si.pWaitDstStageMask = &hooks->waitStage;
    }
    if (hooks && hooks->signal) {
        si.signalSemaphoreCount = 1;
        si.pSignalSemaphores = &hooks->signal;
    }
    HOST_CHECK(vkQueueSubmit(device_.queue(), 1, &si, fences_[slot]));
    ++frame_;
    return s;
}

std::vector<float> ExampleHost::readScatter() {
    waitIdle();
    if (!last_.scatterImage) throw std::runtime_error("no frame recorded yet");
    return readRgba32f(device_, last_.scatterImage, width_, height_, last_.scatterLayout,
                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT);
}

tavs::Status ExampleHost::resize(uint32_t width, uint32_t height) {
    waitIdle();
    const tavs::Status s = pass_->resize(width, height);
    if (s != tavs::Status::Ok) return s;
    device_.destroy(depth_);
    depth_ = createDepthImage(device_, width, height);
    depthLayout_ = VK_IMAGE_LAYOUT_UNDEFINED;
    width_ = width;
    height_ = height;
    last_ = {};
    return s;
}

}  // namespace host
