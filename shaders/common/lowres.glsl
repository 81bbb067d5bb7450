// Reduced-resolution marching (docs/scattering.md, "Reduced-resolution marching"): where the reduced grid's
// samples lie, which of them a full-resolution pixel reads (its footprint), and the depth test of the rule
// that decides which pixels are marched again at full resolution. Shared by scatter.frag (the sample
// pixel), upsample.comp, refine_cells.comp and refine_classify.frag; tests/scatter/lowres_test.cpp
// implements the same on the CPU.
//
// Block b of the reduced grid covers full-resolution pixels [b s, b s + s - 1] per axis. Its sample is the
// full-resolution march of one pixel, lowresSamplePixel(b): the ray, distance and shadow-volume bounds of
// that pixel, so a sample is exactly that pixel's value and interpolation is the only error.
#ifndef TAVS_LOWRES_GLSL
#define TAVS_LOWRES_GLSL

int lowresSampleCoord(int b, int s, int size) { return min(b * s + s / 2, size - 1); }
ivec2 lowresSamplePixel(ivec2 b, int s, ivec2 size) {
    return ivec2(lowresSampleCoord(b.x, s, size.x), lowresSampleCoord(b.y, s, size.y));
}

// The two samples pixel coordinate p lies between along one axis (n blocks): b0 the last sample at or
// before p (the first block before the first sample), b1 the next one (b0 at the end), and the weight of b1.
// For s >= 2 the blocks of p's neighbours p - 1 and p + 1 are b0 or b1, so a depth step between p and a
// neighbour lies inside the footprint [b0, b1].
void lowresAxis(int p, int s, int size, int n, out int b0, out int b1, out float f) {
    int q = p - s / 2;
    b0 = clamp(q >= 0 ? q / s : -1, 0, n - 1);
    int x0 = lowresSampleCoord(b0, s, size);
    b1 = p >= x0 ? min(b0 + 1, n - 1) : b0;
    int x1 = lowresSampleCoord(b1, s, size);
    f = x1 > x0 ? clamp(float(p - x0) / float(x1 - x0), 0.0, 1.0) : 0.0;
}

struct LowresFootprint {
    ivec2 b[4];  // the samples (blocks) in the order (b0.x, b0.y), (b1.x, b0.y), (b0.x, b1.y), (b1.x, b1.y)
    float w[4];  // bilinear weights
};

LowresFootprint lowresFootprint(ivec2 p, int s, ivec2 size) {
    ivec2 n = (size + s - 1) / s;
    int x0, x1, y0, y1;
    float fx, fy;
    lowresAxis(p.x, s, size.x, n.x, x0, x1, fx);
    lowresAxis(p.y, s, size.y, n.y, y0, y1, fy);
    LowresFootprint fp;
    fp.b[0] = ivec2(x0, y0);
    fp.b[1] = ivec2(x1, y0);
    fp.b[2] = ivec2(x0, y1);
    fp.b[3] = ivec2(x1, y1);
    fp.w[0] = (1.0 - fx) * (1.0 - fy);
    fp.w[1] = fx * (1.0 - fy);
    fp.w[2] = (1.0 - fx) * fy;
    fp.w[3] = fx * fy;
    return fp;
}

// Whether distances lo <= hi lie within the depth tolerance of each other.
bool lowresSameDepth(float lo, float hi, float tolerance) { return hi <= lo * (1.0 + tolerance); }

#endif
