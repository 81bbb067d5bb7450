// The temporal method at a reduced march scale (docs/temporal.md, "At a reduced march scale"). A light's
// frame at scale S is a function of its samples (each its sample pixel's value), the camera distance and
// the marches of the refined pixels, blended in by the refine cells' weights (continuous in the samples, so
// a sample off by a rounding moves the image by about as much). The temporal method keeps all three and
// redoes what the motion mask says can have changed, as at scale 1:
//   * a sample is re-marched where the mask has the light's bit at its sample pixel (lowres_mask): whole
//     where its ray may have changed (kFootprintBit), else corrected differentially;
//   * the refine cells, the upsample and the distance's block min/max are recomputed (the rule reads the
//     samples' mean: a cell far from the mask can change);
//   * a refined pixel (its cell's weight > 0) keeps its march, in an image of the refined marches, where its
//     cell had a weight in the history too and the mask does not hold it; a moved one is marched whole where
//     its ray may have changed (hybrid: its volumes are rasterised there) or corrected where its cell was
//     kept; the rest are marched whole with full (the same cells as hybrid by the one-discretization rule,
//     and no volumes).
// So every frame equals the per-frame result at the same scale to float rounding.
#include <algorithm>

#include "passes/image_copy_pass.h"
#include "render/temporal_frame.h"

namespace tavs::render {

uint32_t TemporalFrame::maskedBits() const {
    uint32_t bits = 0;
    for (uint32_t i = 0; i < lightMovers_.size(); ++i)
        if (!lightMovers_[i].empty()) bits |= 1u << i;
    return bits;
}

graph::ImageHandle TemporalFrame::addLowresScatter(graph::FrameGraph& g, const passes::PassFrame& pf, uint32_t index,
                                                   passes::ScatterInputs in, graph::ImageHandle pyramid) {
    const uint32_t scale = settings_.marchScale;
    const bool masked = in.mask.valid();
    const auto& casters = (*in_.casters)[index].casters;
    // Under the mask, and with differential re-marching only where it marks pixels marched whole
    // (pf.maskAlso): the samples and refined pixels marched with hybrid lie there.
    if (!casters.empty())
        in.volumes =
            passes_.shadowVolume.add(g, pf, in.distance, casters, in.shadowMap, pyramid, in.mask, in.cameraDepth);
    passes::PassFrame marchFrame = pf;
    marchFrame.maskAlso = 0;  // the scatter pass splits the mask itself

    // The samples, kept in place: re-marched (or corrected) under the mask on the reduced grid, all of them
    // otherwise. The footprint rectangles are the full grid's, so the reduced march draws whole.
    passes::ScatterInputs samples = in;
    samples.target = g.usePersistent(*sampleHistory_[index]);
    samples.pixelScale = scale;
    samples.name = "march_lowres";
    samples.deltaName = "march_lowres_delta";
    if (masked) {
        if (!lowresMask_.valid()) {
            const bool split = std::find(deltaPlanned_.begin(), deltaPlanned_.end(), true) != deltaPlanned_.end();
            lowresMask_ =
                passes_.lowresMask.add(g, pf, in.mask, scale, maskedBits() | (split ? passes::kFootprintBit : 0u));
        }
        samples.mask = lowresMask_;
    }
    passes::PassFrame reduced = marchFrame;
    reduced.footprintRects.clear();
    const graph::ImageHandle lowres = passes_.scatter.add(g, reduced, samples);

    if (!distanceMinMax_.valid()) distanceMinMax_ = passes_.distanceMinMax.add(g, pf, in.distance, scale);
    const graph::ImageHandle cells =
        passes_.refineClassify.addCells(g, pf, lowres, distanceMinMax_, scale, settings_.refine);
    graph::PersistentImage& keptCells = *cellsHistory_[index];
    // decide() counts the kept cells as history, so a masked frame has them.
    const bool history = masked && keptCells.valid();

    // The refined pixels marched whole without volumes (all of them on a full frame, with hybrid and its
    // volumes): on a masked frame those with no kept march, less the moved ones whose ray may have changed
    // ("whole": with differential re-marching the footprint bit, else any moved pixel).
    passes::RefineMarkInputs fresh;
    fresh.cells = cells;
    fresh.scale = scale;
    fresh.stencil = newRefine_;
    if (history) {
        fresh.previousCells = g.usePersistent(keptCells);
        fresh.motionMask = in.mask;
        fresh.footprintBits = in.splitByFootprint ? passes::kFootprintBit : 0xffu;
        fresh.mode = gpu::kRefineMarkNewCells;
        fresh.name = "refine_new_cells";
    }
    newRefine_ = passes_.refineClassify.addMarks(g, pf, fresh);
    // The moved refined pixels marched whole with their volumes ("whole") or corrected (their cell kept): a
    // copy of the mask (one for every light, each editing its own bit) less the others.
    graph::ImageHandle moved;
    if (history) {
        if (!movedRefine_.valid())
            movedRefine_ = passes::addImageCopyPass(g, pf, "refine_moved_copy", FrameStage::March, in.mask, {},
                                                    {stencilFormat_, pf.width, pf.height}, VK_IMAGE_ASPECT_STENCIL_BIT);
        passes::RefineMarkInputs unkept = fresh;
        unkept.stencil = movedRefine_;
        unkept.mode = gpu::kRefineMarkUnkept;
        unkept.clear = true;
        unkept.name = "refine_moved";
        movedRefine_ = moved = passes_.refineClassify.addMarks(g, pf, unkept);
    }

    // The refined pixels' marches, kept in their own image: marched below or kept from the history.
    passes::ScatterInputs refine = in;
    refine.target = g.usePersistent(*refinedHistory_[index]);
    refine.coverage = nullptr;
    if (moved.valid()) {
        refine.mask = moved;
        refine.name = "march_refine";
        refine.deltaName = "march_refine_delta";
        refine.target = passes_.scatter.add(g, marchFrame, refine);
    }
    refine.mask = newRefine_;
    refine.splitByFootprint = false;
    refine.previousShadowMap = {};
    refine.name = masked ? "march_refine_new" : "march_refine";
    // Where no shadow volume was rasterised these pixels march every cell.
    if (masked) refine.method = frame::ScatterMethod::Full;
    marchFrame.footprintRects.clear();
    const graph::ImageHandle refined = passes_.scatter.add(g, marchFrame, refine);
    // This frame's image, whole: the samples upsampled, the refined marches blended in by their weights.
    const graph::ImageHandle result =
        passes_.upsample.add(g, pf, lowres, in.distance, cells, refined, scale, settings_.refine, in.target);

    passes::addImageCopyPass(g, pf, pf.passName("refine_cells_keep"), FrameStage::March, cells,
                             g.usePersistent(keptCells), keptCells.physical().desc, VK_IMAGE_ASPECT_COLOR_BIT);
    cellsWritten_[index] = true;
    return result;
}

}  // namespace tavs::render
