#include "tools/profile/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include "core/error.h"

namespace tavs::profile {

ErrorMetrics compareImages(const std::vector<float>& image, const std::vector<float>& reference, uint32_t width,
                           uint32_t height, double tolerance) {
    const size_t n = size_t(width) * height;
    if (image.size() != n * 4 || reference.size() != n * 4) throwRuntime("compareImages: image sizes differ");
    ErrorMetrics m;
    double sum = 0.0, peak = 0.0;
    for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) {
            const double v = reference[4 * i + c];
            sum += v;
            peak = std::max(peak, v);
        }
    m.referenceMean = sum / double(3 * n);
    m.referencePeak = peak;
    // A black reference (no scattering at all) has no scale: report absolute errors then.
    const double meanScale = m.referenceMean > 0.0 ? m.referenceMean : 1.0;
    const double peakScale = peak > 0.0 ? peak : 1.0;

    OIIO::ImageSpec spec(int(width), int(height), 4, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf a(spec), b(spec);
    a.set_pixels(OIIO::get_roi(spec), OIIO::TypeDesc::FLOAT, image.data());
    b.set_pixels(OIIO::get_roi(spec), OIIO::TypeDesc::FLOAT, reference.data());
    OIIO::ROI roi = OIIO::get_roi(spec);
    roi.chbegin = 0;
    roi.chend = 3;
    const float fail = float(tolerance * peakScale);
    OIIO::ImageBufAlgo::CompareResults r = OIIO::ImageBufAlgo::compare(a, b, fail, fail, roi, 1);
    // OIIO 2.4 also sets `error` when pixels fail the threshold; only an error without failures is one.
    if (r.error && r.nfail == 0)
        throwRuntime("image comparison failed: " + a.geterror() + b.geterror() + OIIO::geterror());
    m.rmseRel = r.rms_error / meanScale;
    m.maxAbsRel = r.maxerror / peakScale;
    m.psnrDb = r.rms_error > 0.0 ? 20.0 * std::log10(peakScale / r.rms_error) : std::numeric_limits<double>::infinity();
    m.fracAboveTol = double(r.nfail) / double(n);
    return m;
}

ErrorMetrics combine(const std::vector<ErrorMetrics>& perFrame) {
    ErrorMetrics m;
    if (perFrame.empty()) return m;
    double msPeak = 0.0;
    for (const auto& f : perFrame) {
        m.rmseRel += f.rmseRel;
        m.fracAboveTol += f.fracAboveTol;
        m.maxAbsRel = std::max(m.maxAbsRel, f.maxAbsRel);
        m.referenceMean += f.referenceMean;
        m.referencePeak = std::max(m.referencePeak, f.referencePeak);
        // Squared RMSE relative to the peak, recovered from the per-frame PSNR.
        msPeak += std::isinf(f.psnrDb) ? 0.0 : std::pow(10.0, -f.psnrDb / 10.0);
    }
    const double k = double(perFrame.size());
    m.rmseRel /= k;
    m.fracAboveTol /= k;
    m.referenceMean /= k;
    m.psnrDb = msPeak > 0.0 ? -10.0 * std::log10(msPeak / k) : std::numeric_limits<double>::infinity();
    return m;
}

}  // namespace tavs::profile
