// CellGrid: the cells of the cell-linked neighbour search.
//
// An axis-aligned box [lower, upper] cut into cells no smaller than the
// interaction radius (the kernel support), so that every neighbour of a particle
// lies in its own cell or in one of the cells around it.
//
// Dimension: 3, or 2 (runs in the x-z plane, y = 0: one cell along y, y ignored).
//
// Cells per axis (L = upper - lower along the axis):
//   periodic axis      n = floor(L / radius) cells of size L/n >= radius, tiling
//                      the period exactly; n >= 3 is required (with fewer, a
//                      neighbour would be found twice, through two images) -> FatalError
//   non-periodic axis  n = max(1, floor(L / radius)), size L/n >= radius
//                      (n is lowered by one where round-off in L/radius would
//                      give cells a hair below the radius, on either kind of axis).
//                      A particle outside the box is clamped into the edge cell.
//                      The neighbour search stays exact whatever the distance to
//                      the box (clamping cannot move two particles less than a cell
//                      apart into cells more than one apart); only the edge cells
//                      fill up. countOutside() reports such particles (leaving the
//                      domain). Along periodic axes positions must be wrapped
//                      (wrap()) before the cell list is built.
//
// Linear cell index, x fastest, then y, then z:
//   cell = ix + nx*(iy + ny*iz)
// so that a row of cells along x (the channel's long direction) is contiguous in
// the sorted order; in 2-D (ny = 1) cell = ix + nx*iz.
//
// The class is plain data (trivially copyable); the member functions used per
// particle are SPH_HD, so the CUDA back end may copy a grid to the device.
#pragma once

#include "primitives/Vec3.H"

#include <array>
#include <cstddef>
#include <vector>

namespace sphFoam
{
class CellGrid
{
public:
    //- An empty grid (one cell); use the constructor below.
    CellGrid();

    //- lower/upper: the box corners; radius: interaction radius (> 0);
    //  dimension: 2 (x-z plane) or 3; periodic: per axis x, y, z (y may not be
    //  periodic in 2-D). Impossible requests throw FatalError.
    CellGrid(const dvec& lower, const dvec& upper, double radius, int dimension,
             std::array<bool, 3> periodic = {false, false, false});

    // -- Access
    int dimension() const { return dim_; }
    dvec lower() const { return dvec(lo_[0], lo_[1], lo_[2]); }
    dvec upper() const { return dvec(hi_[0], hi_[1], hi_[2]); }
    double radius() const { return radius_; }
    SPH_HD bool periodic(int a) const { return periodic_[a]; }
    //- Period (upper - lower) along an axis.
    SPH_HD double period(int a) const { return L_[a]; }
    //- Number of cells along an axis.
    SPH_HD int nCells(int a) const { return n_[a]; }
    //- Total number of cells.
    SPH_HD int nCells() const { return n_[0]*n_[1]*n_[2]; }
    //- Cell size along an axis (>= radius; 0 along y in 2-D).
    SPH_HD double cellSize(int a) const { return cs_[a]; }

    // -- Cells

    //- Cell coordinate along axis a (clamped into 0..n-1; NaN -> 0).
    SPH_HD int axisCell(double xa, int a) const
    {
        const double t = (xa - lo_[a])*inv_[a];
        return t >= 0 ? (t < nd_[a] ? int(t) : n_[a] - 1) : 0;
    }

    SPH_HD void cellCoords(const dvec& x, int c[3]) const
    {
        c[0] = axisCell(x.x, 0);
        c[1] = axisCell(x.y, 1);
        c[2] = axisCell(x.z, 2);
    }

    SPH_HD int cellIndex(int ix, int iy, int iz) const { return ix + n_[0]*(iy + n_[1]*iz); }

    SPH_HD int cellIndex(const dvec& x) const
    {
        return cellIndex(axisCell(x.x, 0), axisCell(x.y, 1), axisCell(x.z, 2));
    }

    // -- Periodicity

    //- Put a position back into the period along periodic axes: one compare and
    //  one add/subtract per axis (positions move less than a period per step).
    //  The result lies in [lower, upper] (upper only through round-off).
    SPH_HD void wrap(dvec& x) const
    {
        if (periodic_[0]) { if (x.x < lo_[0]) x.x += L_[0]; else if (x.x >= hi_[0]) x.x -= L_[0]; }
        if (periodic_[1]) { if (x.y < lo_[1]) x.y += L_[1]; else if (x.y >= hi_[1]) x.y -= L_[1]; }
        if (periodic_[2]) { if (x.z < lo_[2]) x.z += L_[2]; else if (x.z >= hi_[2]) x.z -= L_[2]; }
    }

    //- Wrap every position (OpenMP).
    void wrap(std::vector<dvec>& x) const;

    //- Minimum image of a separation vector along periodic axes (|d_a| <= L/2).
    //  For tests and post-processing; the pair loop uses the shifts of the
    //  neighbour visit instead.
    SPH_HD dvec minimumImage(dvec d) const
    {
        for (int a = 0; a < 3; ++a)
        {
            if (!periodic_[a]) continue;
            double& da = a == 0 ? d.x : (a == 1 ? d.y : d.z);
            if (da > 0.5*L_[a]) da -= L_[a];
            else if (da < -0.5*L_[a]) da += L_[a];
        }
        return d;
    }

    // -- Leaving the domain

    //- True when x lies outside [lower, upper] along a non-periodic axis (y is
    //  ignored in 2-D), or is not finite there.
    bool outside(const dvec& x) const;

    //- Number of positions outside the box along non-periodic axes (OpenMP).
    std::size_t countOutside(const std::vector<dvec>& x) const;

    // Plain data (public for device copies; do not modify: use the constructor).
    double lo_[3], hi_[3];   //!< box corners
    double L_[3];            //!< upper - lower
    double cs_[3];           //!< cell size
    double inv_[3];          //!< 1/cell size (0 along an axis of one cell)
    double nd_[3];           //!< cells per axis, as double
    int n_[3];               //!< cells per axis
    bool periodic_[3];
    int dim_;
    double radius_;
};
} // namespace sphFoam
