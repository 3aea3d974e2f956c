#include "bracketedRoot.H"

#include "error/error.H"

#include <cmath>
#include <string>

namespace sphFoam
{
namespace openChannel
{
double bracketedRoot(const std::function<double(double)>& f, double lo, double hi, const char* what,
                     double relTol)
{
    double flo = f(lo), fhi = f(hi);
    if (!(lo > 0 && hi > lo) || !std::isfinite(flo) || !std::isfinite(fhi) || !(flo < 0 && fhi > 0))
        throw FatalError(std::string("cannot solve for ") + what + ": no sign change on the bracket");
    for (int i = 0; i < 400 && hi - lo > relTol * hi; ++i)
    {
        // Geometric midpoint while the bracket spans more than a decade, then arithmetic.
        const double mid = hi > 10 * lo ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
        const double fm = f(mid);
        if (!std::isfinite(fm))
            throw FatalError(std::string("cannot solve for ") + what + ": not finite at " + std::to_string(mid));
        if (fm < 0) lo = mid;
        else hi = mid;
    }
    return 0.5 * (lo + hi);
}

double increasingRoot(const std::function<double(double)>& f, double guess, const char* what)
{
    if (!(guess > 0) || !std::isfinite(guess)) guess = 1;
    double lo = guess, hi = guess;
    for (int i = 0; i < 200 && !(f(lo) < 0); ++i) lo *= 0.5;
    for (int i = 0; i < 200 && !(f(hi) > 0); ++i) hi *= 2;
    if (lo == hi) hi *= 1 + 1e-12;
    return bracketedRoot(f, lo, hi, what);
}
} // namespace openChannel
} // namespace sphFoam
