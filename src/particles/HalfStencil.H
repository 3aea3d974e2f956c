// The half-stencil neighbour visit: every unordered pair of a set once.
//
// A symmetric pair loop (Newton's third law: evaluate a pair once, add to both
// particles) must see each unordered pair {i, j} within the radius exactly
// once. For the particle at position k of sorted() (cell order, CellList.H),
// in cell (ix, iy, iz), the visit gives:
//   - its own x-row: the particles after k up to the end of cell ix+1 (one
//     contiguous range of sorted(), two when a periodic wrap splits it);
//   - the "upper" half of the cells around it, full cells ix-1..ix+1 of the rows
//       (iy+1, iz) and (iy-1..iy+1, iz+1)
//     (in 2-D, ny = 1: only the row iz+1).
// The lower half (the row (iy-1, iz), the rows at iz-1, and cell ix-1 of the
// own row) is the upper half seen from the other particle of the pair. Cells
// off a non-periodic axis do not exist; along a periodic axis (at least 3
// cells, CellGrid) the offsets -1, 0, +1 reach 3 distinct cells, each once,
// so a pair of rows (or cells) of a 3-cell period is still met from one side
// only. As in forEachNeighbourRange, shift is the periodic image offset to ADD
// to x_j (fixed per range), and no distance filter is applied.
//
// The 13 neighbour cells (3-D; 4 in 2-D) and half the own cell instead of 27
// (9): half the candidates of the gather visit.
#pragma once

#include "CellGrid.H"

namespace sphFoam
{
namespace halfStencil
{
//- The cell at offset d (-1, 0, +1) from cell c along axis a, and the periodic
//  shift of its particles; false when there is none (off a non-periodic axis).
SPH_HD bool offsetCell(const CellGrid& g, int a, int c, int d, int& cell, double& shift)
{
    const int n = g.n_[a];
    cell = c + d;
    shift = 0;
    if (cell >= 0 && cell < n) return true;
    if (!g.periodic_[a]) return false;
    if (cell < 0) { cell += n; shift = -g.L_[a]; }
    else { cell -= n; shift = g.L_[a]; }
    return true;
}

//- Visit the non-empty range [begin, end) of sorted positions.
template<class Visit>
SPH_HD void visitRange(int begin, int end, const dvec& shift, Visit& visit)
{
    if (begin < end) visit(begin, end, shift);
}

//- The cells ix-1..ix+1 of the row starting at cell index row, with the row's
//  y and z shifts: one merged range, plus one per cell wrapped along x.
template<class Visit>
SPH_HD void visitRowOfThree(const CellGrid& g, const int* cellStart, int row, int ix, double sy, double sz,
                            Visit& visit)
{
    int left, right;
    double sl, sr;
    const bool hasLeft = offsetCell(g, 0, ix, -1, left, sl);
    const bool hasRight = offsetCell(g, 0, ix, +1, right, sr);
    const int first = hasLeft && sl == 0 ? left : ix;
    const int last = hasRight && sr == 0 ? right : ix;
    visitRange(cellStart[row + first], cellStart[row + last + 1], dvec(0, sy, sz), visit);
    if (hasLeft && sl != 0) visitRange(cellStart[row + left], cellStart[row + left + 1], dvec(sl, sy, sz), visit);
    if (hasRight && sr != 0) visitRange(cellStart[row + right], cellStart[row + right + 1], dvec(sr, sy, sz), visit);
}

//- The row at offsets (dy, dz) from cell c, if it exists.
template<class Visit>
SPH_HD void visitUpperRow(const CellGrid& g, const int* cellStart, const int c[3], int dy, int dz, Visit& visit)
{
    int cy, cz;
    double sy, sz;
    if (!offsetCell(g, 1, c[1], dy, cy, sy) || !offsetCell(g, 2, c[2], dz, cz, sz)) return;
    visitRowOfThree(g, cellStart, g.n_[0]*(cy + g.n_[1]*cz), c[0], sy, sz, visit);
}
} // namespace halfStencil

//- Visit the candidates j to pair with the particle at position k of the sorted
//  order (position xi, built into cellStart with grid g) so that, over all k,
//  each unordered pair of cell neighbours is visited exactly once:
//  visit(begin, end, shift) over sorted positions [begin, end), pair vector
//  xi - (x_j + shift). k itself is never visited. SPH_HD (device kernels).
template<class Visit>
SPH_HD void forEachHalfNeighbourRange(const CellGrid& g, const int* cellStart, const dvec& xi, int k, Visit&& visit)
{
    using namespace halfStencil;
    int c[3];
    g.cellCoords(xi, c);

    // Own row: after k in its cell, then cell ix+1 (merged unless it wraps).
    const int row = g.n_[0]*(c[1] + g.n_[1]*c[2]);
    int right;
    double sr;
    const bool hasRight = offsetCell(g, 0, c[0], +1, right, sr);
    const int last = hasRight && sr == 0 ? right : c[0];
    visitRange(k + 1, cellStart[row + last + 1], dvec(0, 0, 0), visit);
    if (hasRight && sr != 0) visitRange(cellStart[row + right], cellStart[row + right + 1], dvec(sr, 0, 0), visit);

    // Upper half: the row (iy+1, iz), and the three rows (iy-1..iy+1, iz+1).
    visitUpperRow(g, cellStart, c, +1, 0, visit);
    for (int dy = -1; dy <= 1; ++dy) visitUpperRow(g, cellStart, c, dy, +1, visit);
}
} // namespace sphFoam
