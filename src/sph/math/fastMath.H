// Libm-free elementary functions for the pair loop.
//
// A prototype pair loop ran 4.5x faster with -Ofast than -O3 only because of the
// libm calls per pair (exp, fmod, round). Rather than fast-math (which breaks
// the NaN guards), the hot loop calls these: inline, branch-light, vectorisable,
// and accurate to float rounding for the arguments SPH uses.
#pragma once

#include "primitives/precision.H"
#include "sph/math/lanes.H"

#include <cstdint>
#include <cstring>

#if !defined(__CUDA_ARCH__)
#include <cmath>
#endif

namespace sphFoam
{
//- exp(x) for x in [-88, 0]: the Gaussian kernel's exp(-q^2), q^2 <= 9.
//  2^k * p(f) with a degree-6 polynomial; relative error < 2.5e-7 (float; 2.47e-7 measured over [-87, 0]).
//  In double builds std::exp keeps the reference exact. T: the lane type
//  (lanes.H), real unless a vector loop names it.
template<class T = real>
SPH_HD T expNegative(NoDeduce<T> x)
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
    const T kf = Lanes<T>::floor(x * log2e + 0.5f);
    const T f = x - kf * 0.693145751953125f - kf * 1.428606765330187e-06f;
    // Taylor/minimax on [-ln2/2, ln2/2]
    T p = 1.0f / 720.0f;
    p = p * f + 1.0f / 120.0f;
    p = p * f + 1.0f / 24.0f;
    p = p * f + 1.0f / 6.0f;
    p = p * f + 0.5f;
    p = p * f + 1.0f;
    p = p * f + 1.0f;
    // scale by 2^k (k >= -126 for x >= -87)
    return p * Lanes<T>::pow2(kf);
#endif
}

//- 1/x for the pair loop's one division. On the GPU in float, the SFU's
//  reciprocal (2 ulp) instead of the IEEE division's ~10-instruction sequence
//  with its slow-path branch; exact elsewhere. x > 0 and normal here.
template<class T = real>
SPH_HD T reciprocal(NoDeduce<T> x)
{
#if defined(__CUDA_ARCH__) && !defined(SPHFOAM_DOUBLE)
    return __fdividef(1.0f, x);
#else
    return T(1) / x;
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

template<class T = real>
SPH_HD T sqrtReal(NoDeduce<T> x)
{
#if defined(__CUDA_ARCH__)
    return sqrt(x);
#else
    using std::sqrt;   // the scalar's; a vector's by argument-dependent lookup
    return sqrt(x);
#endif
}
} // namespace sphFoam
