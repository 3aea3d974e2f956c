// The trimmed-row visit of forEachTrimmedRow (TrimmedRows.H) as a
// cursor that hands out one contiguous range of candidates at a time, in the
// same order (rows by dz, then dy; within a row the image below the lower x
// face, the image above the upper one, then the main range), and in float.
//
// Why a cursor: the force kernel's lanes scan their candidates in a warp-wide
// loop and queue their neighbours (evaluateKernel), so each lane must be able
// to stop and resume its visit. Why float: the trimming's double arithmetic
// (sqrt, floor and a division per row, 2 x 25 rows a particle in 3-D) cost
// more than the pair loop's FP32 work per particle on sm_90. Exactness is kept
// by the margin on the radius (RowCursor::radiusMargin): the float rounding of
// gap, d^2, R^2 - d^2, w and (l -+ w)/cs is a few ulps of R, far inside it,
// so every cell that meets the true sphere is still visited; a cell too many
// only adds candidates that fail the pair loop's r^2 test. SPH_HD: the CUDA
// back end's kernel uses it, tests/particles checks it against brute force.
#pragma once

#include "CellGrid.H"

#include <cmath>

namespace sphFoam
{
//- Pair vector x_A - x_B from cell-relative positions: B in a row dy, dz cells
//  away, along x cxB + xWrap - cxA cells away.
struct RowOffset
{
    real oy, oz;       //!< dy cs_y, dz cs_z
    int xWrapMinusA;   //!< xWrap - cxA
    real csx;
    template<class P>
    SPH_HD rvec pairVector(const P& A, const P& B, int cxB) const
    {
        return rvec(A.x - B.x - real(cxB + xWrapMinusA) * csx, A.y - B.y - oy, A.z - B.z - oz);
    }
};

//- The grid as the cursor needs it, in float (built once on the host).
struct RowGrid
{
    int n[3];
    bool periodic[3];
    float cs[3];
    double csD[3];   //!< the pair vector's offsets from these, as before (real(d cs))
    float invCsx;

    explicit RowGrid(const CellGrid& g)
    {
        for (int a = 0; a < 3; ++a)
        {
            n[a] = g.nCells(a);
            periodic[a] = g.periodic(a);
            cs[a] = float(g.cellSize(a));
            csD[a] = g.cellSize(a);
        }
        invCsx = float(1.0 / g.cellSize(0));
    }
};

struct RowCursor
{
    //- Relative margin on the trimming radius (float rounding stays ~1e-7 R).
    static constexpr double radiusMargin = 1e-5;

    // The query: its cell, its position relative to the cell's corner, R^2, reach.
    int c[3];
    float l[3];
    float R2;
    int reach;
    // Where the visit stands: row counter t over (2 reach + 1)^2 rows, the
    // current row's cells [a, b] along x (beyond 0 .. nx-1 on a periodic x),
    // its first cell index and offsets, the next segment (0 below, 1 above, 2 main).
    int t, seg, a, b, rowBase;
    real oy, oz;
    //- The current range of candidates [m, end) and its pair-vector offsets.
    int m, end;
    RowOffset off;

    //- Start at the query's first non-empty range; false when it has none.
    SPH_HD bool start(const RowGrid& g, const int* cellStart, const int cell[3], const float rel[3], float radius,
                      int reach_)
    {
        for (int i = 0; i < 3; ++i) { c[i] = cell[i]; l[i] = rel[i]; }
        R2 = radius * radius;
        reach = reach_;
        t = -1;
        seg = 3;
        return next(g, cellStart);
    }

    //- To the next non-empty range; false when the visit is over.
    SPH_HD bool next(const RowGrid& g, const int* cellStart)
    {
        const int side = 2 * reach + 1;
        const int nx = g.n[0];
        for (;;)
        {
            if (seg > 2)
            {
                if (++t >= side * side) return false;
                if (!setRow(g, t / side - reach, t % side - reach)) continue;
                seg = 0;
            }
            const int s = seg++;
            int ca, cb, wrap;
            if (s == 0)        // the image below the lower face: cells a + nx .. nx - 1
            {
                if (a >= 0) continue;
                ca = a + nx; cb = nx - 1; wrap = -nx;
            }
            else if (s == 1)   // the image above the upper face: cells 0 .. b - nx
            {
                if (b <= nx - 1) continue;
                ca = 0; cb = b - nx; wrap = nx;
            }
            else
            {
                ca = a < 0 ? 0 : a; cb = b > nx - 1 ? nx - 1 : b; wrap = 0;
            }
            m = cellStart[rowBase + ca];
            end = cellStart[rowBase + cb + 1];
            if (m < end)
            {
                off = RowOffset{oy, oz, wrap - c[0], real(g.csD[0])};
                return true;
            }
        }
    }

private:
    //- Distance from l to the slab of the cell d cells away (cells of size cs), >= 0.
    SPH_HD static float gap(float l, int d, float cs)
    {
        const float e = d > 0 ? float(d) * cs - l : (d < 0 ? l - float(d + 1) * cs : 0.0f);
        return e > 0 ? e : 0.0f;
    }

    //- Cell d cells from c along axis ax (wrapped on a periodic axis); false when none.
    SPH_HD static bool neighbourCell(const RowGrid& g, int ax, int c, int d, int& k)
    {
        const int n = g.n[ax];
        if (n == 1) { k = 0; return d == 0; }
        k = c + d;
        if (g.periodic[ax]) { k += k < 0 ? n : (k >= n ? -n : 0); return true; }
        return k >= 0 && k < n;
    }

    //- The row dz, dy away: false when it does not exist or misses the sphere.
    SPH_HD bool setRow(const RowGrid& g, int dz, int dy)
    {
        int kz, ky;
        if (!neighbourCell(g, 2, c[2], dz, kz) || !neighbourCell(g, 1, c[1], dy, ky)) return false;
        const float ez = gap(l[2], dz, g.cs[2]), ey = gap(l[1], dy, g.cs[1]);
        const float d2 = ey * ey + ez * ez;
        if (d2 >= R2) return false;
        const float w = sqrtf(R2 - d2);
        // Cells along x that meet [x - w, x + w], always the query's own.
        int lo = int(floorf((l[0] - w) * g.invCsx)), hi = int(floorf((l[0] + w) * g.invCsx));
        lo = lo < -reach ? -reach : (lo > 0 ? 0 : lo);
        hi = hi > reach ? reach : (hi < 0 ? 0 : hi);
        a = c[0] + lo;
        b = c[0] + hi;
        if (!g.periodic[0])
        {
            a = a < 0 ? 0 : a;
            b = b > g.n[0] - 1 ? g.n[0] - 1 : b;
        }
        rowBase = g.n[0] * (ky + g.n[1] * kz);
        oy = real(dy * g.csD[1]);
        oz = real(dz * g.csD[2]);
        return true;
    }
};
} // namespace sphFoam
