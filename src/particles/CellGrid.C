#include "CellGrid.H"

#include "error/error.H"

#include <climits>
#include <cmath>
#include <sstream>

namespace sphFoam
{
namespace
{
const char* axisName(int a)
{
    return a == 0 ? "x" : (a == 1 ? "y" : "z");
}

std::string str(double v)
{
    std::ostringstream os;
    os.precision(10);
    os << v;
    return os.str();
}

//- Cells along axis a of length L: as many as fit with a size >= radius
//  (at least one; at least 3 along a periodic axis, else FatalError).
long long cellsAlong(int a, double L, double radius, bool periodic)
{
    double nFloor = std::floor(L/radius);
    if (nFloor > double(INT_MAX/4))
    {
        throw FatalError(std::string("CellGrid: ") + str(nFloor) + " cells along " + axisName(a)
                         + " (length " + str(L) + " / radius " + str(radius)
                         + "): too many; enlarge the radius or shrink the box");
    }
    long long n = (long long)nFloor;
    // Round-off in L/radius must not give cells smaller than the radius.
    while (n > 1 && L/double(n) < radius)
    {
        --n;
    }

    if (periodic)
    {
        if (n < 3)
        {
            throw FatalError(std::string("CellGrid: periodic axis ") + axisName(a) + " has period "
                             + str(L) + ", which holds only " + std::to_string(n)
                             + " cell(s) of size >= the interaction radius " + str(radius)
                             + "; at least 3 are needed (otherwise a neighbour would be found"
                             + " twice, through two periodic images): lengthen the period to"
                             + " at least 3 radii");
        }
    }
    if (n < 1)
    {
        n = 1;
    }
    return n;
}
} // namespace

CellGrid::CellGrid()
{
    for (int a = 0; a < 3; ++a)
    {
        lo_[a] = 0;
        hi_[a] = 0;
        L_[a] = 0;
        cs_[a] = 0;
        inv_[a] = 0;
        nd_[a] = 1;
        n_[a] = 1;
        periodic_[a] = false;
    }
    dim_ = 3;
    radius_ = 0;
}

CellGrid::CellGrid(const dvec& lower, const dvec& upper, double radius, int dimension,
                   std::array<bool, 3> periodic)
    : CellGrid()
{
    if (dimension != 2 && dimension != 3)
    {
        throw FatalError("CellGrid: dimension must be 2 (x-z plane) or 3, got "
                         + std::to_string(dimension));
    }
    if (!(radius > 0) || !std::isfinite(radius))
    {
        throw FatalError("CellGrid: the interaction radius (kernel support) must be a positive number, got "
                         + str(radius));
    }
    if (dimension == 2 && periodic[1])
    {
        throw FatalError("CellGrid: a 2-D run lies in the x-z plane; the y axis cannot be periodic");
    }

    dim_ = dimension;
    radius_ = radius;

    long long total = 1;
    for (int a = 0; a < 3; ++a)
    {
        periodic_[a] = periodic[a];
        lo_[a] = lower[a];
        hi_[a] = upper[a];

        if (dimension == 2 && a == 1)
        {
            // One cell along y; y is ignored.
            L_[a] = 0;
            cs_[a] = 0;
            inv_[a] = 0;
            n_[a] = 1;
            nd_[a] = 1;
            continue;
        }

        if (!std::isfinite(lo_[a]) || !std::isfinite(hi_[a]) || hi_[a] < lo_[a])
        {
            throw FatalError(std::string("CellGrid: the box along ") + axisName(a) + " is ["
                             + str(lo_[a]) + ", " + str(hi_[a])
                             + "]: the upper corner must not lie below the lower one");
        }
        const double L = hi_[a] - lo_[a];
        L_[a] = L;

        const long long n = cellsAlong(a, L, radius, periodic_[a]);
        n_[a] = int(n);
        nd_[a] = double(n);
        if (n == 1)
        {
            cs_[a] = L > radius ? L : radius;
            inv_[a] = 0;   // every position maps to cell 0
        }
        else
        {
            cs_[a] = L/double(n);
            inv_[a] = double(n)/L;
        }
        total *= n;
        if (total > (long long)(INT_MAX) - 1)
        {
            throw FatalError("CellGrid: the box [" + str(lower.x) + " " + str(lower.y) + " "
                             + str(lower.z) + "] - [" + str(upper.x) + " " + str(upper.y) + " "
                             + str(upper.z) + "] with radius " + str(radius)
                             + " needs more than 2^31 cells; enlarge the radius or shrink the box");
        }
    }
}

void CellGrid::wrap(std::vector<dvec>& x) const
{
    if (!periodic_[0] && !periodic_[1] && !periodic_[2])
    {
        return;
    }
    const long n = long(x.size());
    dvec* px = x.data();
#pragma omp parallel for schedule(static) if (n > 100000)
    for (long i = 0; i < n; ++i)
    {
        wrap(px[i]);
    }
}

bool CellGrid::outside(const dvec& x) const
{
    for (int a = 0; a < 3; ++a)
    {
        if (periodic_[a] || (dim_ == 2 && a == 1))
        {
            continue;
        }
        const double xa = x[a];
        if (!(xa >= lo_[a] && xa <= hi_[a]))
        {
            return true;
        }
    }
    return false;
}

std::size_t CellGrid::countOutside(const std::vector<dvec>& x) const
{
    const long n = long(x.size());
    const dvec* px = x.data();
    long count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count) if (n > 100000)
    for (long i = 0; i < n; ++i)
    {
        count += outside(px[i]) ? 1 : 0;
    }
    return std::size_t(count);
}
} // namespace sphFoam
