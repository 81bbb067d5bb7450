#include "frame/gpu_scene.h"

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"
#include "frame/casters.h"
#include "frame/mip_chain.h"
#include "scene/adjacency.h"
#include "scene/convex_hull.h"
#include "vk/context.h"

namespace tavs::frame {
namespace {

void upload(StagedUploads& staging, const scene::Mesh& m, GpuMesh& g) {
    std::vector<float> interleaved;
    interleaved.reserve(m.positions.size() * 6);
    for (size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3& p = m.positions[i];
        const glm::vec3 n = i < m.normals.size() ? m.normals[i] : glm::vec3(0, 1, 0);
        interleaved.insert(interleaved.end(), {p.x, p.y, p.z, n.x, n.y, n.z});
    }
    const std::string name = m.name.empty() ? "mesh" : m.name;
    g.vertices =
        staging.upload(interleaved.data(), interleaved.size() * sizeof(float),
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, name + ".vertices");
    g.indices = staging.upload(m.indices.data(), m.indices.size() * sizeof(uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                               name + ".indices");
    g.indexCount = uint32_t(m.indices.size());
    if (!m.adjacency.empty()) {
        g.adjacency =
            staging.upload(m.adjacency.data(), m.adjacency.size() * sizeof(uint32_t),
                           VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, name + ".adjacency");
        g.adjacencyCount = uint32_t(m.adjacency.size());
    }
}

float longestEdge(const scene::Mesh& m) {
    float longest = 0.0f;
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3)
        for (int e = 0; e < 3; ++e) {
            const uint32_t a = m.indices[i + e], b = m.indices[i + (e + 1) % 3];
            if (a < m.positions.size() && b < m.positions.size())
                longest = std::max(longest, glm::length(m.positions[a] - m.positions[b]));
        }
    return longest;
}

// The closed box [lo, hi] (outward winding), with adjacency.
scene::Mesh boxProxy(const std::string& name, glm::vec3 lo, glm::vec3 hi) {
    scene::Mesh m;
    m.name = name + ".mask_proxy";
    for (const glm::vec3& c : boxCorners(lo, hi)) m.positions.push_back(c);
    // Two triangles per face, counter-clockwise seen from outside (corner index bits: x = 1, y = 2, z = 4).
    m.indices = {0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5, 0, 1, 5, 0, 5, 4,
                 2, 6, 7, 2, 7, 3, 0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6};
    scene::buildAdjacency(m);
    return m;
}

VkSamplerCreateInfo samplerInfo(const scene::Sampler& s) {
    auto filter = [](scene::Filter f) { return f == scene::Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; };
    auto address = [](scene::Wrap w) {
        return w == scene::Wrap::ClampToEdge      ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
               : w == scene::Wrap::MirroredRepeat ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                                                  : VK_SAMPLER_ADDRESS_MODE_REPEAT;
    };
    VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    si.magFilter = filter(s.mag);
    si.minFilter = filter(s.min);
    si.mipmapMode = s.mip == scene::MipFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
    si.addressModeU = address(s.wrapS);
    si.addressModeV = address(s.wrapT);
    si.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    si.maxLod = s.mip == scene::MipFilter::None ? 0.0f : VK_LOD_CLAMP_NONE;  // no mipmap mode: the base level only
    si.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    return si;
}

}  // namespace

GpuScene::GpuScene(vk::ResourceAllocator& alloc, const scene::Scene& scene)
    : alloc_(alloc), uploads_(alloc), items_(scene::drawItems(scene)) {
    // The images are raw allocations the destructor frees; it does not run when the constructor throws.
    try {
        scene::Image white;
        white.name = "white";
        white.width = white.height = 1;
        white.rgba = {255, 255, 255, 255};
        addImage(white);
        textureFor(0, scene::Sampler{});  // textures_[0]
        const float zero[2] = {0.0f, 0.0f};
        noTexcoords_ = vk::Buffer(alloc, sizeof(zero), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, "no_texcoords");
        noTexcoords_.upload(zero, sizeof(zero));
        for (const auto& image : scene.images) addImage(image);
        for (const auto& m : scene.meshes) addMesh(m);
        buildMaskProxies(scene);
    } catch (...) {
        for (auto& image : images_) alloc_.destroyImage(image);
        throw;
    }
}

GpuScene::~GpuScene() {
    for (auto& image : images_) alloc_.destroyImage(image);
}

void GpuScene::addImage(const scene::Image& image) {
    if (image.width == 0 || image.height == 0 || image.rgba.size() != size_t(image.width) * image.height * 4)
        throw Error(ErrorKind::Runtime, "GpuScene: image '" + image.name + "' is empty or its texels do not match " +
                                            std::to_string(image.width) + " x " + std::to_string(image.height));
    const MipChain chain = buildSrgbMipChain(image.rgba.data(), image.width, image.height);
    // A texture larger than the device allows starts at the first level that fits.
    const uint32_t limit = alloc_.context().info().limits.maxImageDimension2D;
    size_t first = 0;
    while (first + 1 < chain.levels.size() && std::max(chain.levels[first].width, chain.levels[first].height) > limit)
        ++first;
    const MipLevel& top = chain.levels[first];
    const auto levels = uint32_t(chain.levels.size() - first);
    const std::string name = "texture." + (image.name.empty() ? std::to_string(images_.size()) : image.name);
    graph::PhysicalImage gpu =
        alloc_.createSampledImage(VK_FORMAT_R8G8B8A8_SRGB, top.width, top.height, levels,
                                  VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, name);
    std::vector<VkBufferImageCopy> regions;
    for (uint32_t l = 0; l < levels; ++l) {
        const MipLevel& level = chain.levels[first + l];
        VkBufferImageCopy r{};
        r.bufferOffset = level.offset - top.offset;
        r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 1};
        r.imageExtent = {level.width, level.height, 1};
        regions.push_back(r);
    }
    images_.push_back(gpu);  // owned from here on, also if staging its texels fails
    uploads_.uploadImage(chain.texels.data() + top.offset, chain.texels.size() - top.offset, gpu.image, levels,
                         std::move(regions), name);
}

uint32_t GpuScene::textureFor(uint32_t image, const scene::Sampler& desc) {
    size_t sampler = 0;
    while (sampler < samplers_.size() && !(samplers_[sampler].first == desc)) ++sampler;
    if (sampler == samplers_.size()) samplers_.emplace_back(desc, vk::Sampler(alloc_.context(), samplerInfo(desc)));
    for (size_t t = 0; t < textureKeys_.size(); ++t)
        if (textureKeys_[t] == std::pair<uint32_t, size_t>(image, sampler)) return uint32_t(t);
    textureKeys_.emplace_back(image, sampler);
    textures_.push_back({images_[image].view, samplers_[sampler].second.handle()});
    return uint32_t(textures_.size() - 1);
}

void GpuScene::addMesh(const scene::Mesh& m) {
    GpuMesh g;
    g.baseColor = m.baseColor;
    if (m.alphaMode == scene::AlphaMode::Mask) g.alphaCutoff = m.alphaCutoff;
    if (g.masked()) ++maskedMeshes_;
    if (m.baseColorTexture && !m.positions.empty() && !m.indices.empty()) {
        const scene::TextureRef& ref = *m.baseColorTexture;
        const uint32_t image = ref.image + 1;  // images_[0] is the white image
        if (image >= images_.size())
            throw Error(ErrorKind::Runtime, "GpuScene: mesh '" + m.name + "' refers to image " +
                                                std::to_string(ref.image) + ", which its scene does not have");
        std::vector<glm::vec2> uv(m.positions.size(), glm::vec2(0.0f));
        const std::vector<glm::vec2>& set = m.texcoords[ref.texCoord];
        for (size_t i = 0; i < uv.size() && i < set.size(); ++i)
            uv[i] = glm::vec2(ref.uvTransform * glm::vec3(set[i], 1.0f));
        g.texcoords = uploads_.upload(uv.data(), uv.size() * sizeof(glm::vec2), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                      (m.name.empty() ? "mesh" : m.name) + ".texcoords");
        g.texture = textureFor(image, ref.sampler);
    }
    g.closed = m.closed;
    g.outward = m.outward;
    g.boundsMin = m.boundsMin;
    g.boundsMax = m.boundsMax;
    g.longestEdge = longestEdge(m);
    if (!m.positions.empty() && !m.indices.empty()) {
        const size_t staged = uploads_.pendingCount();
        try {
            upload(uploads_, m, g);
        } catch (...) {
            uploads_.dropPending(staged);  // the copies into this mesh's buffers, which go with g
            throw;
        }
    }
    meshes_.push_back(std::move(g));
    proxyConsidered_.push_back(false);
}

void GpuScene::setItems(std::vector<scene::DrawItem> items, const scene::Scene& scene) {
    items_ = std::move(items);
    buildMaskProxies(scene);
}

void GpuScene::buildMaskProxies(const scene::Scene& scene) {
    for (const auto& item : items_) {
        if (!item.moving || item.mesh >= meshes_.size() || proxyConsidered_[item.mesh]) continue;
        proxyConsidered_[item.mesh] = true;
        const scene::Mesh& m = scene.meshes[item.mesh];
        GpuMesh& g = meshes_[item.mesh];
        if (m.positions.empty() || !(m.boundsMin.x <= m.boundsMax.x)) continue;
        const size_t triangles = m.indices.size() / 3;
        std::optional<scene::Mesh> hull;
        if (triangles > kMaskHullTriangles) {
            hull = scene::convexHull(m.positions);
            // A hull too big to stand in for the mesh (a smooth one of many thousand vertices): the coarser
            // lattice hull over its vertices, which still holds the mesh, within a cell of its hull.
            if (hull && hull->indices.size() / 3 > kMaskHullMaxTriangles)
                if (auto coarse = scene::latticeHull(hull->positions, kLatticeHullCells)) hull = std::move(coarse);
        }
        setOutline(g, m, hull ? &hull->positions : nullptr);
        if (triangles <= kMaskHullTriangles) {
            if (m.closed && isConvex(m)) g.maskPoints = m.positions;
            continue;
        }
        // The mask draws a conservative proxy with far fewer silhouette edges: the convex hull when it
        // is small (at most a quarter of the mesh and kMaskHullMaxTriangles), else (very large meshes)
        // the bounding box.
        if (hull && hull->indices.size() / 3 * 4 <= triangles && hull->indices.size() / 3 <= kMaskHullMaxTriangles) {
            g.maskProxy = std::make_unique<GpuMesh>();
            upload(uploads_, *hull, *g.maskProxy);
            g.maskProxy->closed = true;
            g.maskProxy->boundsMin = hull->boundsMin;
            g.maskProxy->boundsMax = hull->boundsMax;
            g.maskProxy->longestEdge = longestEdge(*hull);
            g.maskPoints = hull->positions;
        } else if (triangles > kMaskProxyTriangles) {
            // Pad by a relative epsilon: the box must contain every vertex after rounding.
            const glm::vec3 pad = 1e-5f * (m.boundsMax - m.boundsMin) + 1e-7f;
            g.maskProxy = std::make_unique<GpuMesh>();
            upload(uploads_, boxProxy(m.name, m.boundsMin - pad, m.boundsMax + pad), *g.maskProxy);
            g.maskProxy->closed = true;
            g.maskProxy->boundsMin = m.boundsMin - pad;
            g.maskProxy->boundsMax = m.boundsMax + pad;
            g.maskProxy->longestEdge = glm::length(m.boundsMax - m.boundsMin + 2.0f * pad);
            const auto corners = boxCorners(m.boundsMin - pad, m.boundsMax + pad);
            g.maskPoints.assign(corners.begin(), corners.end());
        } else if (hull && hull->positions.size() <= kOutlineMaxPoints) {
            // No proxy: the mask draws the mesh's own slabs, which the pyramid over its hull holds.
            g.maskPoints = hull->positions;
        }
    }
}

bool GpuScene::isConvex(const scene::Mesh& m) {
    // Every face's plane has all the vertices on one side (within a rounding of the mesh's size): the
    // faces are the hull's. (Only the mask's tightness rests on it: a pyramid over any vertices holds the
    // mesh's slabs.)
    const float tolerance = 1e-5f * glm::length(m.boundsMax - m.boundsMin);
    for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]],
                        c = m.positions[m.indices[t + 2]];
        glm::vec3 n = glm::cross(b - a, c - a);
        const float len = glm::length(n);
        if (!(len > 0.0f)) continue;  // degenerate: no plane
        n /= len;
        bool above = false, below = false;
        for (const glm::vec3& p : m.positions) {
            const float s = glm::dot(n, p - a);
            above = above || s > tolerance;
            below = below || s < -tolerance;
        }
        if (above && below) return false;
    }
    return true;
}

void GpuScene::setOutline(GpuMesh& g, const scene::Mesh& m, const std::vector<glm::vec3>* hull) {
    // The hull (it contains every vertex), else the vertices themselves, whichever is fewer.
    const std::vector<glm::vec3>* points = &m.positions;
    if (hull && hull->size() < points->size()) points = hull;
    if (points->size() <= kOutlineMaxPoints) {
        g.outline = *points;
        return;
    }
    const auto corners = boxCorners(m.boundsMin, m.boundsMax);
    g.outline.assign(corners.begin(), corners.end());
}

}  // namespace tavs::frame
