// The shadow map's min/max pyramid (`shadow_minmax`): per bilinear footprint, then per 2^k x 2^k block of
// footprints, the nearest and farthest stored depth. The scatter marcher reads it to decide whole runs of
// cells lit or dark at once (shaders/common/shadow_minmax.glsl has the layout and the keys).
#pragma once
#include <glm/glm.hpp>

#include "graph/frame_graph.h"
#include "passes/pass_frame.h"

namespace tavs::passes {

constexpr VkFormat kMinmaxPyramidFormat = VK_FORMAT_R32G32_SFLOAT;

// The atlas holding every level for a shadow map of `mapExtent` texels, and the number of levels.
glm::uvec2 minmaxAtlasExtent(glm::uvec2 mapExtent);
uint32_t minmaxLevelCount(glm::uvec2 mapExtent);
// Where level k lies in that atlas: its first texel and its size.
glm::uvec2 minmaxLevelOrigin(glm::uvec2 mapExtent, uint32_t k);
glm::uvec2 minmaxLevelExtent(glm::uvec2 mapExtent, uint32_t k);

// The shadow-map texels first .. last (inclusive) on both axes.
struct MapTexelRect {
    glm::uvec2 first{0u}, last{0u};
};

class ShadowMinMaxPass {
public:
    explicit ShadowMinMaxPass(const vk::Context& ctx);
    // shadowMap: the depth image (tavs's own or the host's), mapExtent its size; the map's depth convention
    // comes from frame.light. target: a kept image of the atlas's extent to build into (invalid: a new one).
    // changed: target holds the pyramid of a map that differs from shadowMap only in these texels, so only
    // the footprints and blocks over them are rebuilt (min and max are exact, so this equals a whole build).
    graph::ImageHandle add(graph::FrameGraph& graph, const PassFrame& frame, graph::ImageHandle shadowMap,
                           glm::uvec2 mapExtent, graph::ImageHandle target = {},
                           const MapTexelRect* changed = nullptr) const;

private:
    vk::Pipeline pipeline_;
};

}  // namespace tavs::passes
