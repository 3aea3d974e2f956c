// Random configurations for the neighbour-search tests (shared by the gather and
// the half-stencil tests): boxes 2-D/3-D, periodic or not, 3-cell periodic axes,
// and positions on, near and outside the faces; brute force with minimum image.
#pragma once

#include "CellGrid.H"

#include <array>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace neighbourCases
{
using namespace sphFoam;

struct Case
{
    std::string name;
    dvec lower, upper;
    double radius;
    int dimension;
    std::array<bool, 3> periodic;
    int n;
};

inline std::ostream& operator<<(std::ostream& os, const Case& c)
{
    return os << c.name;
}

inline bool usedAxis(const Case& c, int a)
{
    return !(c.dimension == 2 && a == 1);
}

// Random positions, many of them on or near the box faces; along non-periodic
// axes some lie outside the box (slightly, or far).
inline std::vector<dvec> randomPositions(const Case& c, int n, std::mt19937& rng)
{
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<dvec> x(n);
    for (dvec& xi : x)
    {
        for (int a = 0; a < 3; ++a)
        {
            double& v = a == 0 ? xi.x : (a == 1 ? xi.y : xi.z);
            if (!usedAxis(c, a))
            {
                v = 0;
                continue;
            }
            const double lo = c.lower[a], hi = c.upper[a], L = hi - lo;
            const double pick = u(rng);
            if (pick < 0.06)
            {
                v = lo;
            }
            else if (pick < 0.12)
            {
                v = c.periodic[a] ? std::nextafter(hi, lo) : hi;
            }
            else if (pick < 0.16)
            {
                v = lo + 1e-3*c.radius*u(rng);
            }
            else if (pick < 0.20)
            {
                v = hi - 1e-3*c.radius*u(rng);
            }
            else if (pick < 0.21 && c.periodic[a])
            {
                v = hi;   // only through round-off of wrap, but allowed
            }
            else if (pick < 0.26 && !c.periodic[a])
            {
                // Outside: within a cell, or far.
                const double d = (u(rng) < 0.7 ? 0.8 : 5.0)*c.radius*u(rng);
                v = u(rng) < 0.5 ? lo - d : hi + d;
            }
            else
            {
                v = lo + L*u(rng);
                if (c.periodic[a] && v >= hi) v = lo;
            }
        }
    }
    return x;
}

using PairSet = std::vector<std::pair<int, int>>;

// Brute force with minimum image: the pairs (i, j) within radius, and the shift.
inline PairSet brutePairs(const Case& c, const std::vector<dvec>& xq, const std::vector<dvec>& x, bool sameSet,
                   std::vector<dvec>* shifts = nullptr)
{
    PairSet pairs;
    const double r2 = c.radius*c.radius;
    for (int i = 0; i < int(xq.size()); ++i)
    {
        for (int j = 0; j < int(x.size()); ++j)
        {
            if (sameSet && i == j) continue;
            const dvec d = xq[i] - x[j];
            dvec shift;
            for (int a = 0; a < 3; ++a)
            {
                if (!c.periodic[a]) continue;
                const double L = c.upper[a] - c.lower[a];
                double& s = a == 0 ? shift.x : (a == 1 ? shift.y : shift.z);
                if (d[a] > 0.5*L) s = L;
                else if (d[a] < -0.5*L) s = -L;
            }
            if (magSqr(xq[i] - (x[j] + shift)) < r2)
            {
                pairs.emplace_back(i, j);
                if (shifts) shifts->push_back(shift);
            }
        }
    }
    return pairs;
}

inline const std::vector<Case>& cases()
{
    const std::array<bool, 3> none{false, false, false}, px{true, false, false},
        pxz{true, false, true}, pxy{true, true, false}, all{true, true, true};
    static const std::vector<Case> list = {
        {"2D_nonPeriodic", dvec(0, 0, 0), dvec(2, 0, 1), 0.1, 2, none, 1500},
        {"2D_nonPeriodic_radiusEqualsCell", dvec(0, 0, 0), dvec(1, 0, 0.5), 0.125, 2, none, 1200},
        {"2D_nonPeriodic_boxBelowRadius", dvec(0, 0, 0), dvec(1, 0, 0.05), 0.125, 2, none, 800},
        {"2D_periodicX", dvec(0, 0, 0), dvec(1, 0, 0.5), 0.1, 2, px, 1500},
        {"2D_periodicX_radiusEqualsCell", dvec(0, 0, 0), dvec(1, 0, 0.5), 0.125, 2, px, 1500},
        {"2D_periodicX_radiusJustBelowCell", dvec(0, 0, 0), dvec(1, 0, 0.5), 0.125*(1 - 1e-9), 2, px, 1500},
        {"2D_periodicX_threeCells", dvec(0, 0, 0), dvec(0.75, 0, 1), 0.25, 2, px, 800},
        {"2D_periodicX_threeCells_justBelow", dvec(-0.3, 0, -1), dvec(0.45, 0, 0), 0.2499, 2, px, 800},
        {"2D_periodicXZ", dvec(-1.5, 0, 0.25), dvec(-0.5, 0, 1.0), 0.25, 2, pxz, 1000},
        {"2D_periodicX_2km", dvec(0, 0, 0), dvec(2000, 0, 0.3), 0.03, 2, px, 1000},
        {"3D_nonPeriodic", dvec(-0.5, -0.25, 0), dvec(1, 0.5, 0.6), 0.15, 3, none, 1500},
        {"3D_nonPeriodic_radiusEqualsCell", dvec(0, 0, 0), dvec(1, 0.5, 0.75), 0.25, 3, none, 1000},
        {"3D_periodicXY", dvec(0, 0, 0), dvec(1, 0.75, 0.5), 0.25, 3, pxy, 1200},
        {"3D_periodicXY_justBelow", dvec(0.1, -0.2, 0), dvec(1.3, 0.7, 0.5), 0.2999, 3, pxy, 1200},
        {"3D_fullyPeriodic", dvec(0, 0, 0), dvec(1, 0.9, 0.8), 0.2, 3, all, 1200},
        {"3D_fullyPeriodic_threeCells", dvec(0, 0, 0), dvec(0.75, 0.75, 0.75), 0.25, 3, all, 800},
    };
    return list;
}
} // namespace neighbourCases
