#include "tools/profile/sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "core/frame_stage.h"

namespace tavs::profile {

std::vector<SweepConfig> buildGrid(const std::vector<std::string>& methods, const std::vector<uint32_t>& steps,
                                   const std::vector<uint32_t>& refreshes,
                                   const std::vector<std::pair<uint32_t, uint32_t>>& sizes,
                                   const std::vector<std::string>& marches, const std::vector<uint32_t>& scales) {
    std::vector<SweepConfig> out;
    for (auto [w, h] : sizes)
        for (const auto& m : methods)
            for (const auto& march : marches)
                for (uint32_t scale : scales) {
                    for (uint32_t s : steps) {
                        if (m == "temporal") {
                            for (uint32_t r : refreshes) out.push_back({m, march, s, r, w, h, scale});
                        } else {
                            out.push_back({m, march, s, std::nullopt, w, h, scale});
                        }
                    }
                }
    return out;
}

void markPareto(std::vector<SweepPoint>& points) {
    for (auto& p : points) {
        p.pareto = true;
        for (const auto& q : points) {
            if (&p == &q || q.config.width != p.config.width || q.config.height != p.config.height) continue;
            const bool noWorse = q.medianGpuMs <= p.medianGpuMs && q.error.rmseRel <= p.error.rmseRel;
            const bool better = q.medianGpuMs < p.medianGpuMs || q.error.rmseRel < p.error.rmseRel;
            if (noWorse && better) {
                p.pareto = false;
                break;
            }
        }
    }
}

double renderMs(const vk::FrameTimings& t) {
    double b = std::numeric_limits<double>::max(), e = 0.0;
    for (const auto& p : t.passes) {
        if (p.stage == stageId(FrameStage::Readback)) continue;
        b = std::min(b, p.beginMs);
        e = std::max(e, p.endMs);
    }
    return e >= b ? e - b : t.gpuMs;
}

std::string sweepCsv(const std::vector<SweepPoint>& points) {
    std::string out =
        "method,march,scale,steps,refresh,width,height,frames,median_gpu_ms,median_cpu_ms,rmse_rel,max_abs_rel,psnr_db,"
        "frac_above_tol,pareto\n";
    char buf[512];
    for (const auto& p : points) {
        const auto& c = p.config;
        std::snprintf(buf, sizeof buf, "%s,%s,%u,%u,%s,%u,%u,%zu,%.6f,%.6f,%.6g,%.6g,%.4f,%.6g,%d\n", c.method.c_str(),
                      c.march.c_str(), c.scale, c.steps, c.refresh ? std::to_string(*c.refresh).c_str() : "", c.width,
                      c.height, p.frames, p.medianGpuMs, p.medianCpuMs, p.error.rmseRel, p.error.maxAbsRel,
                      std::isinf(p.error.psnrDb) ? 999.0 : p.error.psnrDb, p.error.fracAboveTol, p.pareto ? 1 : 0);
        out += buf;
    }
    return out;
}

std::string seriesLabel(const SweepConfig& c, bool withSize) {
    std::string s = c.method;
    // (Appended piecewise: GCC 12's -Wrestrict misfires on "literal" + std::string&&.)
    s += ' ';
    s += c.march;
    if (c.scale > 1) {
        s += " x1/";
        s += std::to_string(c.scale);
    }
    if (c.refresh) {
        s += " r=";
        s += std::to_string(*c.refresh);
    }
    if (withSize) {
        s += ' ';
        s += std::to_string(c.width);
        s += 'x';
        s += std::to_string(c.height);
    }
    return s;
}

PlotData sweepPlot(const std::vector<SweepPoint>& points, const std::string& title) {
    PlotData d;
    d.title = title;
    d.xLabel = "frame time (ms, GPU median, log)";
    d.yLabel = "relative RMSE (log)";
    std::set<std::pair<uint32_t, uint32_t>> sizes;
    for (const auto& p : points) sizes.insert({p.config.width, p.config.height});
    const bool withSize = sizes.size() > 1;
    for (const auto& p : points) {
        const std::string label = seriesLabel(p.config, withSize);
        auto it = std::find_if(d.series.begin(), d.series.end(), [&](const PlotSeries& s) { return s.label == label; });
        if (it == d.series.end()) {
            d.series.push_back({label, {}});
            it = d.series.end() - 1;
        }
        it->points.push_back({p.medianGpuMs, p.error.rmseRel});  // grid order: steps ascending within a series
        if (p.pareto) d.front.push_back({p.medianGpuMs, p.error.rmseRel});
    }
    return d;
}

}  // namespace tavs::profile
