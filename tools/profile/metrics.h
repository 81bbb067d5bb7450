// Error of an image against a reference, on RGB (alpha ignored), normalised so numbers compare across
// scenes: RMSE relative to the reference's mean, max abs error relative to its peak, PSNR with the
// reference's peak, and the fraction of pixels off by more than tolerance * peak in some channel.
#pragma once
#include <cstdint>
#include <vector>

namespace tavs::profile {

struct ErrorMetrics {
    double rmseRel = 0.0;
    double maxAbsRel = 0.0;
    double psnrDb = 0.0;  // +inf when identical
    double fracAboveTol = 0.0;
    double referenceMean = 0.0, referencePeak = 0.0;
};

ErrorMetrics compareImages(const std::vector<float>& image, const std::vector<float>& reference, uint32_t width,
                           uint32_t height, double tolerance);

// Several compared frames: mean relative RMSE and fraction, worst max error, PSNR of the pooled RMSE.
ErrorMetrics combine(const std::vector<ErrorMetrics>& perFrame);

}  // namespace tavs::profile
