// Lane-wise operations for the physics terms, so that one definition of a
// term runs on a scalar (real: both back ends' reference loops, the GPU) and on
// a SIMD vector of reals (the CPU back end's vector pair loop, simdLanes.H).
//
// A term written for a lane type T uses +, -, *, / and comparisons as usual,
// and Lanes<T> for what a branch would do on a scalar: select, max, abs,
// floor, 2^k. The scalar Lanes below is the primary template; simdLanes.H
// specialises it for std::experimental::simd (host only, never in .cu files).
//
// Scalar callers never name T: a term's template parameter defaults to real
// and its arguments are NoDeduce<T>, so k.gradFactor(0.5) still converts its
// argument to real as before; the vector loop asks for gradFactor<V>(r2).
#pragma once

#include "primitives/precision.H"

#include <cstdint>
#include <cstring>

namespace sphFoam
{
template<class T>
struct TypeIdentity
{
    using type = T;
};
//- A parameter of type T that does not take part in deducing T.
template<class T>
using NoDeduce = typename TypeIdentity<T>::type;

//- Scalar lanes (one lane). Mask: the type a comparison of two T gives.
template<class T>
struct Lanes
{
    using Mask = bool;
    static SPH_HD T select(bool c, T a, T b) { return c ? a : b; }
    static SPH_HD T max(T a, T b) { return a > b ? a : b; }
    static SPH_HD T abs(T a) { return a < 0 ? -a : a; }
    static SPH_HD T floor(T x)
    {
        if constexpr (sizeof(T) == sizeof(float)) return __builtin_floorf(x);
        else return __builtin_floor(x);
    }
    //- 2^k for a whole-numbered k in [-126, 127], through the exponent bits
    //  (float only: the float exp's last step).
    static SPH_HD T pow2(T k)
    {
        const std::int32_t bits = (std::int32_t(k) + 127) << 23;
        float scale;
        std::memcpy(&scale, &bits, sizeof scale);
        return scale;
    }
};
} // namespace sphFoam
