// The temporal method at a reduced march scale (docs/temporal.md, "At a reduced march scale"). A light's
// frame at scale S is a function of its samples (each its sample pixel's value), the camera distance and
// the marched values of the refined pixels, so the temporal method keeps all three and redoes what the
// motion mask says can have changed:
//   * a sample is re-marched where the mask has the light's bit at its sample pixel (lowres_mask);
//   * the refine cells, the upsample and the distance's block min/max are recomputed (the rule reads the
//     samples' mean: a cell far from the mask can change), the upsample leaving the refined pixels alone;
//   * a refined pixel keeps its value where its cell was refined in the history too and the mask does not
//     hold it; the moved ones are marched (hybrid: their volumes are rasterised under the mask) and those
//     whose cells are new too (full: same cells as hybrid by the one-discretization rule, and no volumes).
// So every frame equals the per-frame result at the same scale to float rounding.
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
    if (!casters.empty())
        in.volumes =
            passes_.shadowVolume.add(g, pf, in.distance, casters, in.shadowMap, pyramid, in.mask, in.cameraDepth);

    // The samples, kept in place: re-marched under the mask on the reduced grid, all of them otherwise.
    passes::ScatterInputs samples = in;
    samples.target = g.usePersistent(*sampleHistory_[index]);
    samples.pixelScale = scale;
    samples.name = "march_lowres";
    if (masked) {
        if (!lowresMask_.valid()) lowresMask_ = passes_.lowresMask.add(g, pf, in.mask, scale, maskedBits());
        samples.mask = lowresMask_;
    }
    const graph::ImageHandle lowres = passes_.scatter.add(g, pf, samples);

    if (!distanceMinMax_.valid()) distanceMinMax_ = passes_.distanceMinMax.add(g, pf, in.distance, scale);
    passes::RefineClassifyInputs rule;
    rule.lowres = lowres;
    rule.minmax = distanceMinMax_;
    rule.scale = scale;
    rule.rule = settings_.refine;
    const graph::ImageHandle cells = passes_.refineClassify.addCells(g, pf, rule);
    graph::PersistentImage& keptCells = *cellsHistory_[index];

    // The refined pixels without a kept value: every one on a full frame; on a masked frame the unmoved
    // ones whose cells the history's refine did not mark (the moved ones follow).
    passes::RefineMarkInputs fresh;
    fresh.cells = cells;
    fresh.scale = scale;
    fresh.stencil = newRefine_;
    if (masked && keptCells.valid()) {
        fresh.previousCells = g.usePersistent(keptCells);
        fresh.motionMask = in.mask;
        fresh.name = "refine_new_cells";
    }
    newRefine_ = passes_.refineClassify.addMarks(g, pf, fresh);
    // The moved refined pixels: the mask, less the pixels of unmarked cells (one copy of the mask for every
    // light, each clearing its own bit).
    graph::ImageHandle moved;
    if (masked) {
        if (!movedRefine_.valid())
            movedRefine_ = passes::addImageCopyPass(g, pf, "refine_moved_copy", FrameStage::March, in.mask, {},
                                                    {stencilFormat_, pf.width, pf.height}, VK_IMAGE_ASPECT_STENCIL_BIT);
        passes::RefineMarkInputs clear;
        clear.cells = cells;
        clear.scale = scale;
        clear.mode = gpu::kRefineMarkUnrefined;
        clear.clear = true;
        clear.stencil = movedRefine_;
        clear.name = "refine_moved";
        movedRefine_ = moved = passes_.refineClassify.addMarks(g, pf, clear);
    }

    // The unrefined pixels from the samples; the refined ones keep their value or are marched below.
    passes::ScatterInputs refine = in;
    refine.target = passes_.upsample.add(g, pf, lowres, in.distance, scale, settings_.refine, in.target, cells);
    refine.coverage = nullptr;
    if (moved.valid()) {
        refine.mask = moved;
        refine.name = "march_refine";
        refine.target = passes_.scatter.add(g, pf, refine);
    }
    refine.mask = newRefine_;
    refine.name = masked ? "march_refine_new" : "march_refine";
    // Outside the mask no shadow volume was rasterised: these pixels march every cell.
    if (masked) refine.method = frame::ScatterMethod::Full;
    const graph::ImageHandle result = passes_.scatter.add(g, pf, refine);

    passes::addImageCopyPass(g, pf, pf.passName("refine_cells_keep"), FrameStage::March, cells,
                             g.usePersistent(keptCells), keptCells.physical().desc, VK_IMAGE_ASPECT_COLOR_BIT);
    cellsWritten_[index] = true;
    return result;
}

}  // namespace tavs::render
