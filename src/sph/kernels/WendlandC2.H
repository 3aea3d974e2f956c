// Wendland C2 kernel, support 2h (Wendland 1995; as in DualSPHysics):
//   W = sigma (1 - q/2)^4 (2q + 1),  q = r/h,
//   sigma_2 = 7/(4 pi h^2),  sigma_3 = 21/(16 pi h^3).
//   dW/dr = sigma (-5 q / h) (1 - q/2)^3, so gradFactor = -5 sigma/h^2 (1 - q/2)^3.
// Compact and cheaper than the Gaussian (one sqrt, no exp). Contract: see Gaussian.H.
#pragma once

#include "sph/math/fastMath.H"

#include <cmath>

namespace sphFoam
{
template<int Dim>
struct WendlandC2Kernel
{
    static constexpr const char* name = "wendlandC2";
    static constexpr double supportInH = 2.0;

    real invH, sigma, gradScale, support2_;

    explicit WendlandC2Kernel(double h)
    {
        const double pi = 3.14159265358979323846;
        invH = real(1.0 / h);
        sigma = real(Dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h));
        gradScale = real(-5.0 / (h * h)) * sigma;
        support2_ = real(4.0 * h * h);
    }

    SPH_HD real support2() const { return support2_; }
    SPH_HD real W(real r2) const
    {
        const real q = sqrtReal(r2) * invH;
        const real t = real(1) - real(0.5) * q;
        if (t <= 0) return 0;
        const real t2 = t * t;
        return sigma * t2 * t2 * (real(2) * q + real(1));
    }
    //- T: the lane type (sph/math/lanes.H), real unless a vector loop names it.
    template<class T = real>
    SPH_HD T gradFactor(NoDeduce<T> r2) const
    {
        const T t = real(1) - real(0.5) * sqrtReal<T>(r2) * invH;
        return Lanes<T>::select(t > 0, gradScale * t * t * t, T(0));
    }
};
} // namespace sphFoam
