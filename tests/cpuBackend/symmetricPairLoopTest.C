// The symmetric fluid-fluid loop (half stencil, each pair once, per-thread sums)
// and the vector loop (half the trimmed rows, W pairs a time: VectorPairLoop.H,
// where this processor runs one) against the gather loop (full stencil) on a
// disturbed lattice with random velocities and densities: 2-D and 3-D,
// periodic or not (then with a wall), each kernel, each density diffusion,
// each viscosity. The rates agree to float summation order, the pair counts
// exactly; again after a step has moved particles out of cell order, and with
// 1 and 3 threads (the per-thread sums and their reduction).
#include "CellList.H"
#include "CpuBackend.H"
#include "ParticleSet.H"

#include "sph/densityDiffusion/DensityDiffusion.H"
#include "sph/kernels/CubicSpline.H"
#include "sph/kernels/Gaussian.H"
#include "sph/kernels/WendlandC2.H"
#include "sph/kernels/WendlandC4.H"
#include "sph/viscosity/LaminarMorris1997.H"
#include "sph/viscosity/MonaghanArtificial.H"

#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

using namespace sphFoam;

namespace
{
SceneParameters scene(int dimension, bool periodic, const std::string& diffusion)
{
    SceneParameters s;
    s.dimension = dimension;
    s.dx = 0.02;
    s.dxc = 0.02;
    const int n = dimension == 2 ? 30 : 12;
    const double L = n * s.dx;
    // Periodic: the lattice tiles the period; otherwise a box with room around it.
    s.lower = periodic ? dvec(0, 0, 0) : dvec(-0.1, dimension == 3 ? -0.1 : 0.0, -0.1);
    s.upper = periodic ? dvec(L, dimension == 3 ? L : 0.0, L) : dvec(L + 0.1, dimension == 3 ? L + 0.1 : 0.0, L + 0.1);
    s.periodic = {periodic, periodic && dimension == 3, periodic};
    s.rho0 = 1000;
    s.cs = 20;
    s.alpha = 0.1;
    s.beta = 0.2;
    s.densityDiffusion = diffusion;
    s.g = dvec(0.5, 0, -9.81);
    if (!periodic)
    {
        BoundaryPatch wall;
        wall.name = "wall";
        wall.r0 = s.dx;
        s.patches.push_back(wall);
    }
    return s;
}

ParticleSet disturbedLattice(const SceneParameters& s, unsigned seed)
{
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = s.dimension == 2 ? 30 : 12;
    ParticleSet f("fluid");
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < (s.dimension == 3 ? n : 1); ++j)
            for (int i = 0; i < n; ++i)
            {
                Particle q;
                const double y = s.dimension == 3 ? (j + 0.5 + 0.25 * u(rng)) * s.dx : 0.0;
                q.x = dvec((i + 0.5 + 0.25 * u(rng)) * s.dx, y, (k + 0.5 + 0.25 * u(rng)) * s.dx);
                q.U = rvec(real(0.5 * u(rng)), real(s.dimension == 3 ? 0.5 * u(rng) : 0.0), real(0.5 * u(rng)));
                q.rho = real(s.rho0 + 3 * u(rng));
                q.mass = real(s.rho0 * std::pow(s.dx, s.dimension));
                q.id = std::int64_t(f.size());
                f.push_back(q);
            }
    return f;
}

//- A row (2-D) or layer (3-D) of wall particles just below the fluid.
ParticleSet wall(const SceneParameters& s)
{
    ParticleSet b("boundary");
    if (!s.patches.empty())
    {
        const int n = s.dimension == 2 ? 60 : 24;
        for (int j = 0; j < (s.dimension == 3 ? n : 1); ++j)
            for (int i = 0; i < n; ++i)
            {
                Particle q;
                q.x = dvec((i + 0.5) * 0.5 * s.dx, s.dimension == 3 ? (j + 0.5) * 0.5 * s.dx : 0.0, -0.5 * s.dx);
                q.patch = 0;
                b.push_back(q);
            }
    }
    return b;
}

double maxMag(const std::vector<rvec>& a)
{
    double m = 0;
    for (const rvec& v : a) m = std::max(m, std::sqrt(double(magSqr(v))));
    return m;
}

double maxAbs(const std::vector<real>& a)
{
    double m = 0;
    for (real v : a) m = std::max(m, std::abs(double(v)));
    return m;
}

//- The vector loop against the gather loop's rates and limits.
template<class Backend>
void compareVector(Backend& b, const StepLimits& g, const std::vector<rvec>& accG, const std::vector<real>& drhoG,
                   double aScale, double dScale)
{
    const StepLimits v = b.evaluate(Backend::PairLoop::vector);
    const std::vector<rvec>& accV = b.acceleration();
    const std::vector<real>& drhoV = b.densityRate();
    EXPECT_EQ(v.pairs, g.pairs) << "vector loop: neighbours within the support";
    double aErr = 0, dErr = 0;
    for (std::size_t i = 0; i < accG.size(); ++i)
    {
        aErr = std::max(aErr, std::sqrt(double(magSqr(accV[i] - accG[i]))));
        dErr = std::max(dErr, std::abs(double(drhoV[i]) - double(drhoG[i])));
    }
    std::printf("[vector (%s) vs gather] max |diff| / max |value|: acc %.2e, drho %.2e\n",
                vectorIsaName(b.vectorIsa()).c_str(), aErr / aScale, dErr / dScale);
    EXPECT_LT(aErr, 1e-5 * aScale) << "vector loop: acceleration, scale " << aScale;
    EXPECT_LT(dErr, 1e-5 * dScale) << "vector loop: density rate, scale " << dScale;
    EXPECT_NEAR(v.maxAcc, g.maxAcc, 1e-5 * g.maxAcc);
    EXPECT_NEAR(v.maxMu, g.maxMu, 1e-5 * g.maxMu);
    EXPECT_EQ(v.maxSpeed, g.maxSpeed);
}

template<class Backend>
void compareLoops(Backend& b)
{
    using Loop = typename Backend::PairLoop;
    for (int threads : {1, 3})
    {
        SCOPED_TRACE(std::to_string(threads) + " threads");
        omp_set_num_threads(threads);
        const StepLimits g = b.evaluate(Loop::gather);
        const std::vector<rvec> accG = b.acceleration();
        const std::vector<real> drhoG = b.densityRate();
        const StepLimits sym = b.evaluate(Loop::symmetric);
        const std::vector<rvec>& accS = b.acceleration();
        const std::vector<real>& drhoS = b.densityRate();

        EXPECT_GT(g.pairs, 0u);
        EXPECT_EQ(sym.pairs, g.pairs) << "neighbours within the support, summed over the particles";
        const double aScale = maxMag(accG), dScale = maxAbs(drhoG);
        ASSERT_GT(aScale, 0.0);
        ASSERT_GT(dScale, 0.0);
        double aErr = 0, dErr = 0;
        for (std::size_t i = 0; i < accG.size(); ++i)
        {
            aErr = std::max(aErr, std::sqrt(double(magSqr(accS[i] - accG[i]))));
            dErr = std::max(dErr, std::abs(double(drhoS[i]) - double(drhoG[i])));
        }
        std::printf("[symmetric vs gather] %d threads: max |diff| / max |value|: acc %.2e, drho %.2e\n", threads,
                    aErr / aScale, dErr / dScale);
        EXPECT_LT(aErr, 1e-5 * aScale) << "acceleration, scale " << aScale;
        EXPECT_LT(dErr, 1e-5 * dScale) << "density rate, scale " << dScale;
        EXPECT_NEAR(sym.maxAcc, g.maxAcc, 1e-5 * g.maxAcc);
        EXPECT_NEAR(sym.maxMu, g.maxMu, 1e-5 * g.maxMu);
        EXPECT_EQ(sym.maxSpeed, g.maxSpeed);
        if (b.vectorIsa() != VectorIsa::none) compareVector(b, g, accG, drhoG, aScale, dScale);
    }
    omp_set_num_threads(omp_get_num_procs());
}

template<int Dim, class Kernel, class Diffusion, class Viscosity = MonaghanArtificialViscosity>
void check(bool periodic, const std::string& diffusionName, const Diffusion&)
{
    SCOPED_TRACE(std::to_string(Dim) + "-D, " + (periodic ? "periodic, " : "walled, ") + diffusionName + ", "
                 + Viscosity::name);
    SceneParameters s = scene(Dim, periodic, diffusionName);
    s.viscosity = Viscosity::name;
    s.nu = 1e-2;   // laminar: |a| ~ nu |v| / dx^2 ~ 10 m/s^2, a fifth of the pressure term here
    using B = CpuBackend<Dim, Kernel, Viscosity, Diffusion, NoFriction>;
    B backend(s, disturbedLattice(s, 11u + Dim), wall(s));
    compareLoops(backend);

    // One Euler step moves particles by up to ~dx: the set is no longer in cell
    // order (sorted() is a permutation), and periodic ones cross the seams.
    backend.evaluate();
    backend.update(UpdateStep::save());
    backend.update(UpdateStep::verlet(0.03, true));
    ParticleSet moved;
    backend.download(moved);
    CellList cl;
    cl.build(moved.x, CellGrid(s.lower, s.upper, s.interactionRadius(), Dim, s.periodic));
    EXPECT_FALSE(cl.inCellOrder());
    SCOPED_TRACE("after a step");
    compareLoops(backend);
}

template<int Dim, class Kernel>
void checkAll(bool periodic)
{
    const SceneParameters s = scene(Dim, periodic, "none");
    check<Dim, Kernel>(periodic, "none", NoDensityDiffusion());
    check<Dim, Kernel>(periodic, "molteniColagrossi", DensityDiffusionMolteniColagrossi2009(s.delta, s.h(), s.cs));
    check<Dim, Kernel>(periodic, "fourtakas", DensityDiffusionFourtakas2019(s.delta, s.h(), s.cs, s.rho0, s.g));
    check<Dim, Kernel, NoDensityDiffusion, LaminarViscosityMorris1997>(periodic, "none", NoDensityDiffusion());
    check<Dim, Kernel, DensityDiffusionFourtakas2019, LaminarViscosityMorris1997>(
        periodic, "fourtakas", DensityDiffusionFourtakas2019(s.delta, s.h(), s.cs, s.rho0, s.g));
}
} // namespace

TEST(SymmetricPairLoop, matchesGather2D)
{
    checkAll<2, GaussianKernel<2>>(false);
    checkAll<2, GaussianKernel<2>>(true);
}

TEST(SymmetricPairLoop, matchesGather3D)
{
    checkAll<3, WendlandC2Kernel<3>>(false);
    checkAll<3, WendlandC2Kernel<3>>(true);
}

TEST(SymmetricPairLoop, matchesGatherWendlandC4)
{
    checkAll<2, WendlandC4Kernel<2>>(false);
    checkAll<3, WendlandC4Kernel<3>>(true);
}

TEST(SymmetricPairLoop, matchesGatherCubicSpline)
{
    checkAll<2, CubicSplineKernel<2>>(true);
    checkAll<3, CubicSplineKernel<3>>(false);
}

TEST(SymmetricPairLoop, vectorLoopIsThisProcessorsBest)
{
    // The run's loop is the vector one wherever the processor has AVX2 (every
    // x86-64-v3 machine this build runs on): a silent fall-back to the scalar
    // loop would pass every comparison above and cost the speed.
    if (std::getenv("SPHFOAM_CPU_VECTOR")) GTEST_SKIP() << "SPHFOAM_CPU_VECTOR is set";
#if defined(SPHFOAM_DOUBLE)
    GTEST_SKIP() << "double build: scalar loop";
#else
    const SceneParameters s = scene(2, true, "none");
    CpuBackend<2, GaussianKernel<2>, MonaghanArtificialViscosity, NoDensityDiffusion, NoFriction> b(
        s, disturbedLattice(s, 3u), wall(s));
    const VectorIsa expected = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw")
                                       && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl")
                                       && __builtin_cpu_supports("avx512cd")
                                   ? VectorIsa::avx512
                                   : VectorIsa::avx2;
    EXPECT_EQ(vectorIsaName(b.vectorIsa()), vectorIsaName(expected));
#endif
}

TEST(SymmetricPairLoop, vectorRatesDoNotDependOnTheThreadCount)
{
    // The vector loop's sums are per block, added in block order: 1, 2 and 3
    // threads give the same bits (what lets ThreadTuner change the count in
    // a run, restarts staying bit-identical). The scalar loop's do not.
    for (int dim : {2, 3})
    {
        const SceneParameters s = scene(dim, dim == 3, "fourtakas");
        std::vector<std::vector<rvec>> acc;
        std::vector<std::vector<real>> drho;
        const auto run = [&](auto& b)
        {
            if (b.vectorIsa() == VectorIsa::none) GTEST_SKIP() << "no vector loop on this processor";
            ASSERT_TRUE(b.threadCountFree());
            for (int threads : {1, 2, 3})
            {
                omp_set_num_threads(threads);
                b.evaluate();
                acc.push_back(b.acceleration());
                drho.push_back(b.densityRate());
            }
        };
        if (dim == 2)
        {
            CpuBackend<2, GaussianKernel<2>, MonaghanArtificialViscosity, DensityDiffusionFourtakas2019, NoFriction> b(
                s, disturbedLattice(s, 5u), wall(s));
            run(b);
        }
        else
        {
            CpuBackend<3, WendlandC2Kernel<3>, MonaghanArtificialViscosity, DensityDiffusionFourtakas2019, NoFriction> b(
                s, disturbedLattice(s, 5u), wall(s));
            run(b);
        }
        for (std::size_t t = 1; t < acc.size(); ++t)
            for (std::size_t i = 0; i < acc[0].size(); ++i)
            {
                ASSERT_EQ(acc[t][i].x, acc[0][i].x) << dim << "-D, particle " << i << ", run " << t;
                ASSERT_EQ(acc[t][i].y, acc[0][i].y) << dim << "-D, particle " << i << ", run " << t;
                ASSERT_EQ(acc[t][i].z, acc[0][i].z) << dim << "-D, particle " << i << ", run " << t;
                ASSERT_EQ(drho[t][i], drho[0][i]) << dim << "-D, particle " << i << ", run " << t;
            }
    }
    omp_set_num_threads(omp_get_num_procs());
}
