// Small scenes built in code for the CPU-vs-GPU comparisons (and the CPU
// back end's own tests): a 2-D dam break, a hydrostatic tank, a periodic
// channel with a friction bed, an inflow/outflow channel, and a jittered
// random state for any instantiation. Fluid densities start hydrostatic.
#pragma once

#include "ParticleSet.H"
#include "case/SceneParameters.H"
#include "sph/eos/Tait.H"

#include <cmath>
#include <random>
#include <string>

namespace sphFoam::gpuTest
{
inline SceneParameters baseScene(int dimension, double dx)
{
    SceneParameters s;
    s.dimension = dimension;
    s.dx = dx;
    s.dxc = 0.4 * dx;
    s.rho0 = 1000;
    s.cs = 20;
    s.gamma = 7;
    s.g = dvec(0, 0, -9.81);
    s.alpha = 0.1;
    s.kernel = "gaussian";
    s.densityDiffusion = "fourtakas";
    s.delta = 0.1;
    return s;
}

inline void addPatch(SceneParameters& s, const std::string& name, double d0, bool friction = false, double Crough = 0)
{
    BoundaryPatch p;
    p.name = name;
    p.d0 = d0;
    p.r0 = s.dx;
    p.friction = friction;
    p.Crough = Crough;
    p.frictionRange = "kernel";
    s.patches.push_back(p);
    s.patchNames.push_back(name);
}

//- Boundary particles every dxc along the segment a -> b (both ends included).
inline void addLine(ParticleSet& b, const dvec& a, const dvec& c, double dxc, int patch)
{
    const dvec d = c - a;
    const double L = std::sqrt(magSqr(d));
    const int n = std::max(1, int(std::round(L / dxc)));
    for (int k = 0; k <= n; ++k)
        b.push_back(a + d * (double(k) / n), rvec(), real(0), real(0), real(0), patch, std::int64_t(b.size()));
}

//- Boundary particles on the plane z = z0 over [x0, x1] x [y0, y1] (3-D).
inline void addPlaneZ(ParticleSet& b, double x0, double x1, double y0, double y1, double z0, double dxc, int patch,
                      bool periodicX, bool periodicY)
{
    const int nx = int(std::round((x1 - x0) / dxc)), ny = int(std::round((y1 - y0) / dxc));
    for (int j = 0; j < (periodicY ? ny : ny + 1); ++j)
        for (int i = 0; i < (periodicX ? nx : nx + 1); ++i)
            b.push_back(dvec(x0 + i * (x1 - x0) / nx, y0 + j * (y1 - y0) / ny, z0), rvec(), real(0), real(0), real(0),
                        patch, std::int64_t(b.size()));
}

//- A lattice block of fluid [lo, hi) at spacing dx (cell-centred), hydrostatic
//  density for a free surface at zSurface (along -g's z component), optional
//  jitter (fraction of dx) and random velocity (m/s).
inline void addBlock(ParticleSet& f, const SceneParameters& s, const dvec& lo, const dvec& hi, double zSurface,
                     double jitter = 0, double speed = 0, const rvec& U = rvec(), unsigned seed = 1)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const TaitEquationOfState eos(s.rho0, s.cs, s.gamma);
    const double dx = s.dx;
    const int nx = int(std::round((hi.x - lo.x) / dx));
    const int ny = s.dimension == 3 ? int(std::round((hi.y - lo.y) / dx)) : 1;
    const int nz = int(std::round((hi.z - lo.z) / dx));
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
            {
                dvec x(lo.x + (i + 0.5) * dx, s.dimension == 3 ? lo.y + (j + 0.5) * dx : 0.0, lo.z + (k + 0.5) * dx);
                x.x += jitter * dx * u(gen);
                if (s.dimension == 3) x.y += jitter * dx * u(gen);
                x.z += jitter * dx * u(gen);
                const double p = s.rho0 * std::abs(s.g.z) * std::max(0.0, zSurface - x.z);
                const real rho = real(eos.density(p) * (1 + 1e-3 * jitter * u(gen)));
                rvec v = U;
                if (speed > 0)
                    v += rvec(real(speed * u(gen)), real(s.dimension == 3 ? speed * u(gen) : 0.0), real(speed * u(gen)));
                f.push_back(x, v, rho, real(0), real(s.rho0 * std::pow(dx, s.dimension)), ParticleSet::fluidPatch,
                            std::int64_t(f.size()));
            }
}

struct Scene
{
    SceneParameters scene;
    ParticleSet fluid{"fluid"}, boundary{"boundary"};
};

//- 2-D dam break: a 0.3 x 0.3 m column in a 1 m tank (walls at x = 0, 1 and z = 0).
inline Scene damBreak2D(double dx = 0.01)
{
    Scene c;
    SceneParameters& s = c.scene;
    s = baseScene(2, dx);
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(1, 0, 0.6);
    addPatch(s, "walls", 9.81 * 0.3 * 2);
    addLine(c.boundary, dvec(0, 0, 0.6), dvec(0, 0, 0), s.dxc, 0);
    addLine(c.boundary, dvec(s.dxc, 0, 0), dvec(1 - s.dxc, 0, 0), s.dxc, 0);
    addLine(c.boundary, dvec(1, 0, 0), dvec(1, 0, 0.6), s.dxc, 0);
    addBlock(c.fluid, s, dvec(0.5 * dx, 0, 0.5 * dx), dvec(0.3 + 0.5 * dx, 0, 0.3 + 0.5 * dx), 0.3 + 0.5 * dx);
    return c;
}

//- 2-D hydrostatic tank, 0.4 m wide, 0.3 m deep (Wendland C2, no diffusion).
inline Scene hydrostaticTank2D(double dx = 0.01)
{
    Scene c;
    SceneParameters& s = c.scene;
    s = baseScene(2, dx);
    s.kernel = "wendlandC2";
    s.hdx = 1.3;
    s.densityDiffusion = "none";
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(0.4, 0, 0.5);
    addPatch(s, "walls", 9.81 * 0.3 * 2);
    addLine(c.boundary, dvec(0, 0, 0.5), dvec(0, 0, 0), s.dxc, 0);
    addLine(c.boundary, dvec(s.dxc, 0, 0), dvec(0.4 - s.dxc, 0, 0), s.dxc, 0);
    addLine(c.boundary, dvec(0.4, 0, 0), dvec(0.4, 0, 0.5), s.dxc, 0);
    addBlock(c.fluid, s, dvec(0.5 * dx, 0, 0.5 * dx), dvec(0.4 - 0.5 * dx, 0, 0.3 + 0.5 * dx), 0.3 + 0.5 * dx);
    return c;
}

//- 2-D periodic channel (x periodic, 0.4 m long), 0.1 m deep at 1 m/s over a
//  friction bed, gravity tilted by a slope of 0.01.
inline Scene periodicChannel2D(double dx = 0.01)
{
    Scene c;
    SceneParameters& s = c.scene;
    s = baseScene(2, dx);
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(0.4, 0, 0.3);
    s.periodic = {true, false, false};
    s.g = dvec(9.81 * 0.01, 0, -9.81 * std::sqrt(1 - 1e-4));
    addPatch(s, "bed", 9.81 * 0.1 * 2, true, 0.004);
    addLine(c.boundary, dvec(0, 0, 0), dvec(0.4 - s.dxc, 0, 0), s.dxc, 0);
    // Jittered by 0.1 dx: on the exact lattice, pairs sit exactly at the support
    // radius and first-layer particles exactly r0 above a bed particle, where the
    // last float ulp (FMA contraction on the GPU, not in g++) switches a pair or
    // the friction on or off; off the lattice both back ends see the same pairs.
    addBlock(c.fluid, s, dvec(0, 0, 0.5 * dx), dvec(0.4, 0, 0.1 + 0.5 * dx), 0.1 + 0.5 * dx, 0.1, 0, rvec(1, 0, 0), 7u);
    return c;
}

//- An inflow/outflow channel on a friction bed, gravity tilted by 0.01: the
//  inlet at x = 0 feeds the layers of depth H at 1 m/s (across the width W in
//  3-D, periodic there), the outlet at x = 0.3 m; the domain leaves room for
//  OpenBoundaryBackend's buffer upstream. The fluid starts jittered as
//  periodicChannel2D's (the buffer itself is an exact lattice).
inline Scene inflowChannel(int dimension, double dx, double H, double W, double lowerX, unsigned seed)
{
    Scene c;
    SceneParameters& s = c.scene;
    s = baseScene(dimension, dx);
    s.lower = dvec(lowerX, 0, 0);
    s.upper = dvec(0.4, dimension == 3 ? W : 0.0, 0.3);
    s.periodic = {false, dimension == 3, false};
    s.g = dvec(9.81 * 0.01, 0, -9.81 * std::sqrt(1 - 1e-4));
    addPatch(s, "bed", 9.81 * H * 2, true, 0.004);
    if (dimension == 2) addLine(c.boundary, dvec(lowerX, 0, 0), dvec(0.4, 0, 0), s.dxc, 0);
    else addPlaneZ(c.boundary, lowerX, 0.4, 0, W, 0, s.dxc, 0, false, true);
    s.hasInlet = s.hasOutlet = true;
    s.inlet.x = 0;
    s.inlet.zMin = 0.5 * dx;
    s.inlet.zMax = H + 0.5 * dx;
    s.inlet.yMin = 0;
    s.inlet.yMax = dimension == 3 ? W : 0.0;
    s.inlet.velocity = 1;
    s.outlet.x = 0.3;
    addBlock(c.fluid, s, dvec(0, 0, 0.5 * dx), dvec(0.3, s.upper.y, H + 0.5 * dx), H + 0.5 * dx, 0.1, 0, rvec(1, 0, 0),
             seed);
    return c;
}

//- 2-D: 10 layers at dx 0.01 m (q = 0.1 m^2/s).
inline Scene inflowChannel2D() { return inflowChannel(2, 0.01, 0.1, 0, -0.1, 7u); }

//- 3-D, 0.2 m wide: 3 layers x 10 across at dx 0.02 m (the period holds the 3
//  interaction radii a periodic axis needs).
inline Scene inflowChannel3D() { return inflowChannel(3, 0.02, 0.06, 0.2, -0.14, 9u); }

//- A jittered, randomly moving layer between a (friction) bed and a lid,
//  periodic in x (and y in 3-D); for any instantiation.
inline Scene randomState(int dimension, const std::string& kernel, const std::string& diffusion, bool friction,
                         unsigned seed, double L = 0.24, const std::string& viscosity = "artificial")
{
    Scene c;
    SceneParameters& s = c.scene;
    const double dx = 0.02;
    s = baseScene(dimension, dx);
    s.kernel = kernel;
    s.viscosity = viscosity;
    s.nu = 1e-3;   // laminar: |a| ~ nu |v| / dx^2 ~ 1 m/s^2 on the random velocities
    s.hdx = kernel == "gaussian" ? 1.0 : 1.3;
    s.densityDiffusion = diffusion;
    s.lower = dvec(0, 0, 0);
    s.upper = dvec(L, dimension == 3 ? L : 0.0, 0.3);
    s.periodic = {true, dimension == 3, false};
    addPatch(s, "bed", 9.81 * 0.1 * 2, friction, 0.004);
    addPatch(s, "lid", 9.81 * 0.1 * 2, false);
    if (dimension == 2)
    {
        addLine(c.boundary, dvec(0, 0, 0), dvec(L - s.dxc, 0, 0), s.dxc, 0);
        addLine(c.boundary, dvec(0, 0, 0.3), dvec(L - s.dxc, 0, 0.3), s.dxc, 1);
    }
    else
    {
        addPlaneZ(c.boundary, 0, L, 0, L, 0, s.dxc, 0, true, true);
        addPlaneZ(c.boundary, 0, L, 0, L, 0.3, s.dxc, 1, true, true);
    }
    addBlock(c.fluid, s, dvec(0, 0, 0.5 * dx), dvec(L, dimension == 3 ? L : 0.0, 0.12 + 0.5 * dx), 0.12 + 0.5 * dx,
             0.15, 0.5, rvec(0.8, 0, 0), seed);
    return c;
}
} // namespace sphFoam::gpuTest
