// Comparisons of RGBA float images (the AOVs the renderer reads back) on their RGB channels; alpha is
// ignored. Shared by every test that compares one render against another.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace tavs::test {

// The largest RGB difference between two RGBA images (a NaN counts as infinite), the pixel where it is,
// and the reference's RGB peak.
struct ImageDiff {
    float worst = 0.0f, peak = 0.0f;
    size_t worstPixel = 0;
};

inline ImageDiff diffAgainst(const std::vector<float>& got, const std::vector<float>& reference) {
    ImageDiff d;
    if (got.size() != reference.size()) {  // images of different sizes differ everywhere
        d.worst = INFINITY;
        return d;
    }
    for (size_t i = 0; i < reference.size(); ++i) {
        if (i % 4 == 3) continue;
        d.peak = std::max(d.peak, reference[i]);
        const float diff = std::abs(got[i] - reference[i]);
        const float e = std::isnan(diff) ? INFINITY : diff;  // a NaN is the worst difference, never skipped
        if (e > d.worst) {
            d.worst = e;
            d.worstPixel = i / 4;
        }
    }
    return d;
}

// The largest RGB value of an RGBA image.
inline float rgbPeak(const std::vector<float>& rgba) {
    float peak = 0.0f;
    for (size_t i = 0; i < rgba.size(); ++i)
        if (i % 4 != 3) peak = std::max(peak, rgba[i]);
    return peak;
}

inline bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace tavs::test
