#include "WallShear.H"

#include "sph/boundary/WallInteraction.H"

#include <algorithm>
#include <cmath>
#include <map>

namespace sphFoam
{
namespace
{
//- The friction patch the analysis calls the bed: the one named `bed`, else
//  the first (the patch openChannel takes the bed's C_rough from).
int findBedPatch(const SceneParameters& s, const std::vector<int>& friction)
{
    for (const int p : friction)
        if (s.patches[std::size_t(p)].name == "bed") return p;
    return friction.empty() ? -1 : friction.front();
}

//- The principal axis of points (y, z) in the y-z plane, its larger
//  component positive: along the bed y, up a wall z.
dvec principalAxis(const std::vector<double>& y, const std::vector<double>& z)
{
    const double n = double(y.size());
    double my = 0, mz = 0;
    for (std::size_t i = 0; i < y.size(); ++i) { my += y[i] / n; mz += z[i] / n; }
    double cyy = 0, czz = 0, cyz = 0;
    for (std::size_t i = 0; i < y.size(); ++i)
    {
        cyy += (y[i] - my) * (y[i] - my);
        czz += (z[i] - mz) * (z[i] - mz);
        cyz += (y[i] - my) * (z[i] - mz);
    }
    const double theta = 0.5 * std::atan2(2 * cyz, cyy - czz);
    dvec t(0, std::cos(theta), std::sin(theta));
    if ((std::abs(t.y) >= std::abs(t.z) ? t.y : t.z) < 0) t = -t;
    return t;
}
//- Where points s sit on a grid of dx: offset in [0, dx), the circular mean
//  of s/dx (a lattice's lines exactly).
double latticePhase(const std::vector<double>& s, double dx)
{
    const double twoPi = 2 * std::acos(-1.0);
    double c = 0, n = 0;
    for (const double v : s) { c += std::cos(twoPi * v / dx); n += std::sin(twoPi * v / dx); }
    const double phase = std::atan2(n, c) / twoPi;
    return (phase < 0 ? phase + 1 : phase) * dx;
}
} // namespace

WallShear::WallShear(const SceneParameters& scene, const ParticleSet& boundary)
    : scene_(scene), tables_(makeWallTables(scene)), bx_(boundary.x), bpatch_(boundary.patch)
{
    checkBoundaryPatches(boundary, scene);
    for (std::size_t p = 0; p < scene.patches.size(); ++p)
        if (scene.patches[p].friction) frictionPatches_.push_back(int(p));
    bedPatch_ = findBedPatch(scene, frictionPatches_);
    // The back ends' grid, wide enough for the friction's reach.
    const double radius = std::max(scene.interactionRadius(), std::sqrt(tables_.reach2<BoundaryFrictionForce>()));
    grid_ = CellGrid(scene.lower, scene.upper, radius, scene.dimension, scene.periodic);
    cells_.build(bx_, grid_);
}

std::vector<WallShear::Touch> WallShear::touches(const ParticleSet& f, WallShearResult& r, double length) const
{
    const WallInteraction<BoundaryFrictionForce> wall{tables_.lj.data(), tables_.ljRange2, tables_.friction};
    std::vector<dvec> force(scene_.patches.size(), dvec(0, 0, 0));
    std::vector<Touch> out;
    double weight = 0, volume = 0, axis = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
        if (f.patch[i] == ParticleSet::fluidPatch)
        {
            volume += double(f.mass[i]) / double(f.rho[i]);
            axis += double(f.mass[i]) / double(f.rho[i]) * f.x[i].y;
        }
    axis = volume > 0 ? axis / volume : 0;
    r.axis = axis;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        if (f.patch[i] != ParticleSet::fluidPatch) continue;
        const dvec xi = f.x[i];
        weight += double(f.mass[i]) * scene_.g.x;
        WallSum s;
        cells_.forEachNeighbour(xi, [&](int j, const dvec& shift) {
            const rvec rij(xi - shift - bx_[std::size_t(j)]);
            wall.add(s, rij, magSqr(rij), bpatch_[std::size_t(j)]);
        });
        for (int p = 0; p < BoundaryFrictionForce::maxPatches && (s.touched >> p); ++p)
        {
            if (!((s.touched >> p) & 1u)) continue;
            const dvec a(tables_.friction.acceleration(f.U[i], 1u << p));
            const dvec F = double(f.mass[i]) * a;
            force[std::size_t(p)] += F;
            out.push_back({p, scene_.dimension == 3 && xi.y >= axis ? 1 : 0, xi.y, xi.z, F.x});
        }
    }
    for (const int p : frictionPatches_)
    {
        PatchShear ps;
        ps.name = scene_.patches[std::size_t(p)].name;
        ps.patch = p;
        ps.Crough = scene_.patches[std::size_t(p)].Crough;
        ps.force = (1 / length) * force[std::size_t(p)];
        ps.drag = 0.0 - ps.force.x;   // +0 when no particle touches it
        r.drag += ps.drag;
        r.patches.push_back(ps);
    }
    r.weight = weight / length;
    return out;
}

void WallShear::bin(PatchShear& ps, int side, const std::vector<Touch>& t, double length, int snapshots) const
{
    const double dx = scene_.dx;
    std::vector<double> y, z, fx;
    for (const Touch& q : t)
        if (q.patch == ps.patch && (side < 0 || q.side == side)) { y.push_back(q.y); z.push_back(q.z); fx.push_back(q.fx); }
    if (y.empty()) return;
    const bool section = scene_.dimension == 3;
    const dvec direction = section ? principalAxis(y, z) : dvec(0, 0, 0);
    std::vector<double> s(y.size(), 0.0);
    for (std::size_t k = 0; k < y.size(); ++k) s[k] = direction.y * y[k] + direction.z * z[k];
    // Bins of dx centred on the particles' lines (a lattice's columns or
    // layers: the phase of s/dx, their circular mean), as the profile's layers.
    const double s0 = latticePhase(s, dx) - 0.5 * dx;
    std::map<long, ShearBin> bins;
    for (std::size_t k = 0; k < s.size(); ++k)
    {
        ShearBin& b = bins[section ? long(std::floor((s[k] - s0) / dx)) : 0];
        b.y += y[k];
        b.z += z[k];
        b.tau -= fx[k];
        b.particles += 1;
    }
    const double ds = section ? dx : 1.0;
    for (auto& [k, b] : bins)
    {
        b.side = std::max(side, 0);
        b.s = section ? s0 + (double(k) + 0.5) * dx : 0;
        b.y /= b.particles;
        b.z /= b.particles;
        b.tau /= length * ds;
        b.particles /= snapshots;
        ps.bins.push_back(b);
    }
    // The wetted length: the span of the bins (a bin without a touching
    // particle in this state is still wall).
    ps.perimeter += section ? double(bins.rbegin()->first - bins.begin()->first + 1) * dx : 1.0;
}

void WallShear::distribute(WallShearResult& r, const std::vector<Touch>& t, double length, int snapshots) const
{
    for (PatchShear& ps : r.patches)
    {
        // A patch that reaches the axis (a bed) is binned whole; one that
        // does not (the side walls, maybe both in one patch) side by side.
        bool spansAxis = scene_.dimension != 3;
        for (const Touch& q : t)
            if (q.patch == ps.patch)
            {
                ps.particles += 1.0 / snapshots;
                spansAxis = spansAxis || std::abs(q.y - r.axis) < scene_.dx;
            }
        if (spansAxis) bin(ps, -1, t, length, snapshots);
        else for (int side = 0; side < 2; ++side) bin(ps, side, t, length, snapshots);
    }
}

WallShearResult WallShear::evaluate(const ParticleSet& fluid, double length, int snapshots) const
{
    WallShearResult r;
    r.bedPatch = bedPatch_;
    const std::vector<Touch> t = touches(fluid, r, length);
    distribute(r, t, length, std::max(snapshots, 1));
    r.balance = r.weight != 0 ? r.drag / r.weight : 0;
    for (PatchShear& ps : r.patches)
    {
        ps.share = r.drag != 0 ? ps.drag / r.drag : 0;
        if (ps.patch == bedPatch_) r.bedShare = ps.share;
    }
    return r;
}
} // namespace sphFoam
