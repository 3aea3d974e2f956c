// Cubic spline kernel, support 2h (Monaghan & Lattanzio 1985):
//   W = sigma { 1 - 3/2 q^2 + 3/4 q^3   (0 <= q < 1)
//             { 1/4 (2 - q)^3           (1 <= q < 2)
//   sigma_2 = 10/(7 pi h^2), sigma_3 = 1/(pi h^3).
//   dW/dr = sigma/h { -3 q + 9/4 q^2 ;  -3/4 (2 - q)^2 }. Contract: see Gaussian.H.
#pragma once

#include "sph/math/fastMath.H"

namespace sphFoam
{
template<int Dim>
struct CubicSplineKernel
{
    static constexpr const char* name = "cubicSpline";
    static constexpr double supportInH = 2.0;

    real invH, sigma, gradScale, support2_;

    explicit CubicSplineKernel(double h)
    {
        const double pi = 3.14159265358979323846;
        invH = real(1.0 / h);
        sigma = real(Dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h));
        gradScale = sigma * real(1.0 / (h * h));   // (1/h dW/dq) / r = sigma/h^2 (dW/dq)/q
        support2_ = real(4.0 * h * h);
    }

    SPH_HD real support2() const { return support2_; }
    SPH_HD real W(real r2) const
    {
        const real q = sqrtReal(r2) * invH;
        if (q < 1) return sigma * (real(1) - real(1.5) * q * q + real(0.75) * q * q * q);
        if (q < 2) { const real t = real(2) - q; return sigma * real(0.25) * t * t * t; }
        return 0;
    }
    //- T: the lane type (sph/math/lanes.H), real unless a vector loop names it.
    //  Both pieces are computed and one selected (q = 0 lies in the inner one,
    //  so the outer one's 1/q never reaches a result).
    template<class T = real>
    SPH_HD T gradFactor(NoDeduce<T> r2) const
    {
        const T q = sqrtReal<T>(r2) * invH;
        const T t = real(2) - q;
        const T inner = gradScale * (real(-3) + real(2.25) * q);
        const T outer = gradScale * real(-0.75) * t * t / Lanes<T>::select(q > 0, q, T(1));
        return Lanes<T>::select(q < 1, inner, Lanes<T>::select(q < 2, outer, T(0)));
    }
};
} // namespace sphFoam
