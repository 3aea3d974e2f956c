// postProcess's wall shear (src/postProcessing/openChannel/WallShear.H) is the
// friction force the solver applies: on a 3-D channel (bed patch 0, both side
// walls patch 1, periodic along x), the CPU back end's velocity change over
// one Euler stage with a patch's friction, less the same stage without any,
// is dt a_f on every particle; sum m a_f / L must equal WallShear's force on
// that patch, and the particles it leaves untouched must feel none.
#include "CpuBackendFactory.H"
#include "ParticleSet.H"
#include "WallShear.H"
#include "postProcessing/WallShearChannel.H"
#include "case/SceneParameters.H"
#include "solver/Backend.H"
#include "sph/integrators/UpdateStep.H"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

using namespace sphFoam;

namespace
{
using namespace test::wallShearChannel;
constexpr double dt = 0.05;

ParticleSet fluid(double jitter) { return test::wallShearChannel::fluid(jitter, false); }

SceneParameters channel(double CroughBed, double CroughWalls)
{
    SceneParameters s;
    s.dimension = 3;
    s.dx = dx;
    s.dxc = dxc;
    s.lower = dvec(0, -0.2, -0.2);
    s.upper = dvec(L, B + 0.2, 2 * H + 0.1);
    s.periodic = {true, false, false};
    s.rho0 = 1000;
    s.cs = 20;
    s.alpha = 0.01;
    s.g = dvec(0.0981, 0, -9.81);
    for (const auto& [name, C] : {std::pair<std::string, double>{"bed", CroughBed}, {"walls", CroughWalls}})
    {
        BoundaryPatch p;
        p.name = name;
        p.r0 = dx;
        p.d0 = 0;   // no Lennard-Jones push: dt a of the walls' (~1e4 m/s^2) would drown dt a_f in float rounding
        p.friction = C > 0;
        p.Crough = C;
        s.patches.push_back(p);
        s.patchNames.push_back(name);
    }
    return s;
}


//- U after one Euler stage (RK3's first: y + dt F) of the back end, by id.
std::map<std::int64_t, rvec> eulerStage(const SceneParameters& s, const ParticleSet& f, const ParticleSet& w)
{
    auto backend = makeCpuBackend(s, f, w);
    backend->update(UpdateStep::save());
    backend->evaluate();
    backend->update(UpdateStep::rk3Stage(1, dt));
    ParticleSet out("fluid");
    backend->download(out);
    std::map<std::int64_t, rvec> U;
    for (std::size_t i = 0; i < out.size(); ++i) U[out.id[i]] = out.U[i];
    return U;
}

//- The back end's friction on the fluid from patch `patch` (the other none), against WallShear's.
void expectBackendsForce(int patch, double jitter)
{
    const SceneParameters with = channel(patch == 0 ? 0.03 : 0, patch == 1 ? 0.02 : 0), without = channel(0, 0);
    const ParticleSet f = fluid(jitter), w = walls();
    const auto U1 = eulerStage(with, f, w), U0 = eulerStage(without, f, w);
    dvec F(0, 0, 0);
    int felt = 0;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
        const dvec dU = dvec(U1.at(f.id[i])) - dvec(U0.at(f.id[i]));
        // Float rounding of U + dt a (|U| ~ 2, dt |a| ~ 0.5): 1e-6; a_f dt >= 1e-2 where felt.
        if (std::sqrt(magSqr(dU)) > 1e-5) ++felt;
        F += (double(f.mass[i]) / (dt * L)) * dU;
    }
    const WallShearResult r = WallShear(with, w).evaluate(f, L);
    ASSERT_EQ(r.patches.size(), 1u);
    const PatchShear& p = r.patches.front();
    EXPECT_EQ(p.patch, patch);
    EXPECT_NEAR(double(felt), p.particles, 0.0) << "the particles that feel the friction";
    EXPECT_NEAR(F.x, p.force.x, 1e-5 * std::abs(p.force.x));
    EXPECT_NEAR(F.y, p.force.y, 1e-5 * std::abs(p.force.x));
    EXPECT_NEAR(F.z, p.force.z, 1e-5 * std::abs(p.force.x));
}
} // namespace

TEST(WallShearAgainstBackend, bedFrictionIsTheBackendsForce)
{
    expectBackendsForce(0, 0);
    expectBackendsForce(0, 0.5);
}

TEST(WallShearAgainstBackend, wallFrictionIsTheBackendsForce)
{
    expectBackendsForce(1, 0);
    expectBackendsForce(1, 0.5);
}
