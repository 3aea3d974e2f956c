// Wendland C4 kernel, support 2h (Wendland 1995; normalised as Dehnen & Aly 2012),
// doc/physics.md §2.4, Eq. (K4):
//   W = sigma (1 - q/2)^6 (1 + 3 q + 35/12 q^2),  q = r/h,
//   sigma_2 = 9/(4 pi h^2),  sigma_3 = 495/(256 pi h^3).
//   dW/dr = -14/3 sigma/h q (1 + 5/2 q) (1 - q/2)^5,
//   so gradFactor = -14/3 sigma/h^2 (1 + 5/2 q) (1 - q/2)^5.
// Smoother than C2 (no pairing instability at large h/dx; Dehnen & Aly), one
// sqrt and no exp. Contract: see Gaussian.H.
#pragma once

#include "sph/math/fastMath.H"

namespace sphFoam
{
template<int Dim>
struct WendlandC4Kernel
{
    static constexpr const char* name = "wendlandC4";
    static constexpr double supportInH = 2.0;

    real invH, sigma, gradScale, support2_;

    explicit WendlandC4Kernel(double h)
    {
        const double pi = 3.14159265358979323846;
        invH = real(1.0 / h);
        sigma = real(Dim == 2 ? 9.0 / (4.0 * pi * h * h) : 495.0 / (256.0 * pi * h * h * h));
        gradScale = real(-14.0 / 3.0 / (h * h)) * sigma;
        support2_ = real(4.0 * h * h);
    }

    SPH_HD real support2() const { return support2_; }
    SPH_HD real W(real r2) const
    {
        const real q = sqrtReal(r2) * invH;
        const real t = real(1) - real(0.5) * q;
        if (t <= 0) return 0;
        const real t2 = t * t;
        return sigma * t2 * t2 * t2 * (real(1) + q * (real(3) + real(35.0 / 12.0) * q));
    }
    //- T: the lane type (sph/math/lanes.H), real unless a vector loop names it.
    template<class T = real>
    SPH_HD T gradFactor(NoDeduce<T> r2) const
    {
        const T q = sqrtReal<T>(r2) * invH;
        const T t = real(1) - real(0.5) * q;
        const T t2 = t * t;
        return Lanes<T>::select(t > 0, gradScale * t2 * t2 * t * (real(1) + real(2.5) * q), T(0));
    }
};
} // namespace sphFoam
