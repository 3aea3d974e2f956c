// Lanes (sph/math/lanes.H) for std::experimental::simd vectors of float: the
// operations a term needs beyond + - * / and comparisons, lane by lane, for
// the CPU back end's vector pair loop. Host only: never include it in a .cu
// file.
#pragma once

#include "sph/math/lanes.H"

#include <cstdint>
#include <experimental/simd>

namespace sphFoam
{
namespace stdx = std::experimental;

template<class Abi>
struct Lanes<stdx::simd<float, Abi>>
{
    using V = stdx::simd<float, Abi>;
    using Mask = typename V::mask_type;
    static V select(const Mask& c, const V& a, const V& b)
    {
        V r = b;
        stdx::where(c, r) = a;
        return r;
    }
    static V max(const V& a, const V& b) { return stdx::max(a, b); }
    static V abs(const V& a) { return stdx::abs(a); }
    static V floor(const V& x) { return stdx::floor(x); }
    //- 2^k for whole-numbered k in [-126, 127], through the exponent bits.
    static V pow2(const V& k)
    {
        using I = stdx::rebind_simd_t<std::int32_t, V>;
        const I bits = (stdx::static_simd_cast<I>(k) + 127) << 23;
        return stdx::__proposed::simd_bit_cast<V>(bits);
    }
};
} // namespace sphFoam
