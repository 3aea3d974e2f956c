// Gaussian kernel truncated at 3h (doc/physics.md §2.4, the paper's kernel):
//   W(r, h) = sigma_d exp(-(r/h)^2),  sigma_2 = 1/(pi h^2),  sigma_3 = 1/(pi^{3/2} h^3)
// Kernel contract (every kernel struct): constructed on the host from h;
//   support2()      squared support radius
//   W(r2)           kernel value at squared distance r2
//   gradFactor(r2)  F with grad_A W_AB = F * r_AB  (r_AB = r_A - r_B; F <= 0)
#pragma once

#include "sph/math/fastMath.H"

namespace sphFoam
{
template<int Dim>
struct GaussianKernel
{
    static constexpr const char* name = "gaussian";
    static constexpr double supportInH = 3.0;

    real invH2, sigma, gradScale, support2_;

    explicit GaussianKernel(double h)
    {
        const double pi = 3.14159265358979323846;
        invH2 = real(1.0 / (h * h));
        sigma = real(Dim == 2 ? 1.0 / (pi * h * h) : 1.0 / (pi * std::sqrt(pi) * h * h * h));
        gradScale = real(-2.0 / (h * h)) * sigma;
        support2_ = real(supportInH * supportInH * h * h);
    }

    SPH_HD real support2() const { return support2_; }
    SPH_HD real W(real r2) const { return sigma * expNegative(-r2 * invH2); }
    //- dW/dr / r = -2/h^2 W
    //- T: the lane type (sph/math/lanes.H), real unless a vector loop names it.
    template<class T = real>
    SPH_HD T gradFactor(NoDeduce<T> r2) const { return gradScale * expNegative<T>(-r2 * invH2); }
};
} // namespace sphFoam
