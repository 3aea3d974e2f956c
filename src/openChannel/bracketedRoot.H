// Robust 1-D root finding for the design's monotone relations (normal depth,
// effective distance d_e): bisection on a bracket, geometric where it spans decades.
#pragma once

#include <functional>

namespace sphFoam
{
namespace openChannel
{
//- Root of f on [lo, hi] with f(lo) < 0 < f(hi) (0 < lo < hi), to relative
//  tolerance relTol in x. Throws FatalError (naming what) when f does not change
//  sign on the bracket or is not finite at its ends.
double bracketedRoot(const std::function<double(double)>& f, double lo, double hi, const char* what,
                     double relTol = 1e-13);

//- Root of a function increasing through zero somewhere in (0, inf): the bracket
//  grows from guess by factors of 2 both ways (up to 2^200) until f changes sign.
double increasingRoot(const std::function<double(double)>& f, double guess, const char* what);
} // namespace openChannel
} // namespace sphFoam
