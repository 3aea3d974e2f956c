// Libm-free elementary functions for the pair loop.
//
// A prototype pair loop ran 4.5x faster with -Ofast than -O3 only because of the
// libm calls per pair (exp, fmod, round). Rather than fast-math (which breaks
// the NaN guards), the hot loop calls these: inline, branch-light, vectorisable,
// and accurate to float rounding for the arguments SPH uses.
#pragma once

#include "primitives/precision.H"

#include <cstdint>
#include <cstring>

#if !defined(__CUDA_ARCH__)
#include <cmath>
#endif

namespace sphFoam
{
//- exp(x) for x in [-88, 0]: the Gaussian kernel's exp(-q^2), q^2 <= 9.
//  2^k * p(f) with a degree-6 polynomial; relative error < 2.5e-7 (float; 2.47e-7 measured over [-87, 0]).
//  In double builds std::exp keeps the reference exact.
SPH_HD real expNegative(real x)
{
#if defined(__CUDA_ARCH__) && !defined(SPHFOAM_DOUBLE)
    // The SFU's exp2 (ex2.approx) after one multiply: 2 instructions against
    // expf's ~10; relative error < 1e-6 for x in [-9, 0] (the Gaussian's
    // range), the order of the float sums' rounding (gpu tests).
    return __expf(x);
#elif defined(__CUDA_ARCH__)
    return exp(x);
#elif defined(SPHFOAM_DOUBLE)
    return std::exp(x);
#else
    // x = k ln2 + f, |f| <= ln2/2
    const float log2e = 1.44269504088896341f;
    const float kf = __builtin_floorf(x * log2e + 0.5f);
    const float f = x - kf * 0.693145751953125f - kf * 1.428606765330187e-06f;
    // Taylor/minimax on [-ln2/2, ln2/2]
    float p = 1.0f / 720.0f;
    p = p * f + 1.0f / 120.0f;
    p = p * f + 1.0f / 24.0f;
    p = p * f + 1.0f / 6.0f;
    p = p * f + 0.5f;
    p = p * f + 1.0f;
    p = p * f + 1.0f;
    // scale by 2^k through the exponent bits (k >= -126 for x >= -87)
    const int32_t k = int32_t(kf);
    int32_t bits = (k + 127) << 23;
    float scale;
    std::memcpy(&scale, &bits, sizeof scale);
    return p * scale;
#endif
}

//- 1/x for the pair loop's one division. On the GPU in float, the SFU's
//  reciprocal (2 ulp) instead of the IEEE division's ~10-instruction sequence
//  with its slow-path branch; exact elsewhere. x > 0 and normal here.
SPH_HD real reciprocal(real x)
{
#if defined(__CUDA_ARCH__) && !defined(SPHFOAM_DOUBLE)
    return __fdividef(1.0f, x);
#else
    return real(1) / x;
#endif
}

//- x^n for a small non-negative integer n, by squaring (no pow call).
SPH_HD real ipow(real x, int n)
{
    real r = 1;
    while (n > 0)
    {
        if (n & 1) r *= x;
        x *= x;
        n >>= 1;
    }
    return r;
}

SPH_HD real sqrtReal(real x)
{
#if defined(__CUDA_ARCH__)
    return sqrt(x);
#else
    return std::sqrt(x);
#endif
}
} // namespace sphFoam
