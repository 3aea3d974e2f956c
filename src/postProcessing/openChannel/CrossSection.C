#include "CrossSection.H"

#include <algorithm>
#include <cmath>

namespace sphFoam
{
namespace
{
//- Where the particle columns sit: y = offset + k dx, offset in [0, dx), from
//  the circular mean of y/dx (a lattice's columns exactly; any phase when
//  the particles have lost their lattice).
double columnOffset(const ParticleSet& f, double dx)
{
    const double twoPi = 2 * std::acos(-1.0);
    double c = 0, s = 0;
    for (const auto& x : f.x)
    {
        c += std::cos(twoPi * x.y / dx);
        s += std::sin(twoPi * x.y / dx);
    }
    double phase = std::atan2(s, c) / twoPi;
    if (phase < 0) phase += 1;
    return phase * dx;
}
} // namespace

double volumeMeanY(const ParticleSet& f)
{
    double v = 0, vy = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const double V = double(f.mass[i]) / double(f.rho[i]);
        v += V;
        vy += V * f.x[i].y;
    }
    return v > 0 ? vy / v : 0;
}

ParticleSet centrelineBand(const ParticleSet& f, double yCentre, double halfWidth)
{
    ParticleSet out(f.name);
    for (std::size_t i = 0; i < f.size(); ++i)
        if (std::abs(f.x[i].y - yCentre) < halfWidth) out.push_back(f.particle(i));
    return out;
}

CrossSectionResult measureCrossSection(const ParticleSet& f, double length, double dx, double zEdge)
{
    CrossSectionResult r;
    r.yCentre = volumeMeanY(f);
    if (f.empty() || !(dx > 0 && length > 0)) return r;
    // Column k: [yEdge + k dx, yEdge + (k + 1) dx), centred on a particle column.
    double yEdge = columnOffset(f, dx) - 0.5 * dx, yMin = 1e300, yMax = -1e300, zMax = 0;
    for (const auto& x : f.x) { yMin = std::min(yMin, x.y); yMax = std::max(yMax, x.y); zMax = std::max(zMax, x.z); }
    yEdge += std::floor((yMin - yEdge) / dx) * dx;
    const int ny = int(std::floor((yMax - yEdge) / dx)) + 1;
    const int nz = std::max(1, int(std::floor((zMax - zEdge) / dx)) + 1);
    std::vector<double> vol(std::size_t(ny * nz), 0), mom(vol.size(), 0);
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const int j = std::clamp(int(std::floor((f.x[i].y - yEdge) / dx)), 0, ny - 1);
        const int k = std::clamp(int(std::floor((f.x[i].z - zEdge) / dx)), 0, nz - 1);
        const double V = double(f.mass[i]) / double(f.rho[i]);
        vol[std::size_t(j * nz + k)] += V;
        mom[std::size_t(j * nz + k)] += V * double(f.U[i].x);
    }
    for (int j = 0; j < ny; ++j)
    {
        const double y = yEdge + (j + 0.5) * dx;
        double v = 0, m = 0;
        for (int k = 0; k < nz; ++k)
        {
            const std::size_t c = std::size_t(j * nz + k);
            v += vol[c];
            m += mom[c];
            r.cells.push_back({y, zEdge + (k + 0.5) * dx, vol[c] > 0 ? mom[c] / vol[c] : 0, vol[c] / (length * dx * dx)});
        }
        const double h = v / (length * dx), q = m / (length * dx);
        r.width.push_back({y, h, q, h > 0 ? q / h : 0});
    }
    return r;
}
} // namespace sphFoam
