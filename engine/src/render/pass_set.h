// Every pass the renderer can put in a frame, with its pipelines built once per device: the renderer
// owns one set and lends it to the temporal method.
#pragma once
#include "passes/combine_pass.h"
#include "passes/depth_to_distance_pass.h"
#include "passes/distance_minmax_pass.h"
#include "passes/lowres_mask_pass.h"
#include "passes/mask_view_pass.h"
#include "passes/motion_mask_pass.h"
#include "passes/refine_classify_pass.h"
#include "passes/scatter_pass.h"
#include "passes/scatter_sum_pass.h"
#include "passes/shadow_map_pass.h"
#include "passes/shadow_minmax_pass.h"
#include "passes/shadow_volume_pass.h"
#include "passes/surface_mark_pass.h"
#include "passes/surface_pass.h"
#include "passes/upsample_pass.h"

namespace tavs::render {

struct PassSet {
    // stencilFormat: the motion mask's format; with a depth aspect it is also the camera's depth image
    // (then the surface pass can run masked).
    // withMinmax: the scatter pass can walk the min/max pyramid (frame::MarchMode::Minmax).
    // withMasked: the scatter pass can march a stencil mask's pixels only (the temporal method's motion
    // mask, reduced-resolution marching's refine mask).
    // withDelta: differential re-marching (the temporal method's scatter_delta pass).
    // slabCapacity: the shadow volumes' slab buffer's records.
    PassSet(const vk::Context& ctx, VkFormat stencilFormat, VkFormat surfaceDepthFormat, bool withMinmax,
            bool withMasked, bool withDelta = false, uint32_t slabCapacity = passes::kMaxSlabRecords)
        : shadowMap(ctx),
          shadowMinMax(ctx),
          surface(ctx, surfaceDepthFormat),
          combine(ctx, keptImageMaskFormat(surfaceDepthFormat, withMasked)),
          depthToDistance(ctx),
          shadowVolume(ctx, stencilFormat, surfaceDepthFormat, slabCapacity),
          scatter(ctx, stencilFormat, withMinmax, withMasked, withMasked && withDelta),
          scatterSum(ctx, keptImageMaskFormat(surfaceDepthFormat, withMasked)),
          motionMask(ctx, stencilFormat),
          maskView(ctx, stencilFormat),
          distanceMinMax(ctx),
          upsample(ctx),
          refineClassify(ctx, stencilFormat),
          lowresMask(ctx, stencilFormat),
          surfaceMark(ctx, stencilFormat) {}
    // The masked combine and scatter sum test the mask where it is the camera depth image's stencil (the
    // masked surface path); otherwise they have no masked variant.
    static VkFormat keptImageMaskFormat(VkFormat surfaceDepthFormat, bool withMasked) {
        return withMasked && (graph::aspectOf(surfaceDepthFormat) & VK_IMAGE_ASPECT_STENCIL_BIT) ? surfaceDepthFormat
                                                                                                 : VK_FORMAT_UNDEFINED;
    }
    passes::ShadowMapPass shadowMap;
    passes::ShadowMinMaxPass shadowMinMax;
    passes::SurfacePass surface;
    passes::CombinePass combine;
    passes::DepthToDistancePass depthToDistance;
    passes::ShadowVolumePass shadowVolume;
    passes::ScatterPass scatter;
    passes::ScatterSumPass scatterSum;
    passes::MotionMaskPass motionMask;
    passes::MaskViewPass maskView;
    // Reduced-resolution marching (RendererSettings::marchScale > 1).
    passes::DistanceMinMaxPass distanceMinMax;
    passes::UpsamplePass upsample;
    passes::RefineClassifyPass refineClassify;
    passes::LowresMaskPass lowresMask;    // the temporal method at a march scale above 1
    passes::SurfaceMarkPass surfaceMark;  // the temporal method's masked surface (kSurfaceBit)
};

}  // namespace tavs::render
