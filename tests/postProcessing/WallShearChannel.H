// The synthetic 3-D channel of the wall-shear tests (wallShearTest.C, and
// tests/cpuBackend/wallShearAgainstBackendTest.C): a bed (patch 0) and two
// side walls (patch 1) of boundary particles, periodic along x, and a lattice
// of fluid inside, u along x growing with z and a small cross flow.
#pragma once

#include "ParticleSet.H"

#include <cmath>
#include <cstdint>

namespace sphFoam::test::wallShearChannel
{
constexpr double L = 0.6, B = 0.5, H = 0.3, dx = 0.05, dxc = 0.02;

inline ParticleSet walls()
{
    ParticleSet w("boundary");
    const int nx = int(std::lround(L / dxc));
    for (int i = 0; i < nx; ++i)
    {
        const double x = i * dxc;
        for (int j = 0; j <= int(std::lround(B / dxc)); ++j) w.push_back(dvec(x, j * dxc, 0), rvec(), 1000, 0, 0, 0, 0);
        for (int k = 1; k <= int(std::lround(2 * H / dxc)); ++k)
            for (const double y : {0.0, B}) w.push_back(dvec(x, y, k * dxc), rvec(), 1000, 0, 0, 1, 0);
    }
    return w;
}

//- The fluid lattice; jitter: each particle off its lattice point by up to
//  that many dx; varyMass: masses 0.125 (1 + 0.1 (i mod 3)), so that m_i
//  counts (else 0.125 each).
inline ParticleSet fluid(double jitter, bool varyMass)
{
    ParticleSet f("fluid");
    for (int i = 0; i < int(std::lround(L / dx)); ++i)
        for (int j = 0; j < int(std::lround(B / dx)); ++j)
            for (int k = 0; k < int(std::lround(H / dx)); ++k)
            {
                // Off the lattice (0.5 dx: the layers' distances to the walls
                // fill [0, 2 dx], most near the ends, so a range off by 2 %
                // changes who touches them).
                const auto off = [&](int axis) { return jitter * dx * std::sin(12.9898 * (i + 31 * j + 977 * k) + 78.233 * axis); };
                const dvec x((i + 0.5) * dx + off(0), (j + 0.5) * dx + off(1), (k + 0.5) * dx + off(2));
                const rvec U(real(1 + 3 * x.z + 0.5 * x.y), real(0.1 * std::sin(7 * x.x)), real(0.05 * (j - 4.5)));
                const real m = varyMass ? real(0.125 * (1 + 0.1 * (i % 3))) : real(0.125);
                f.push_back(x, U, 1000, 0, m, ParticleSet::fluidPatch, std::int64_t(f.size()));
            }
    return f;
}
} // namespace sphFoam::test::wallShearChannel
