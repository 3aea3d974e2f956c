// The CUDA back end: the same physics as CpuBackend (every term from src/sph,
// SPH_HD), looped on the GPU. Included by the CudaBackend*.cu files only.
//
// Device data, structure of arrays, fluid by particle index:
//   x, x0 (double3 as dvec), U, v0, acc (float3 as rvec), rho, rho0, p, mass,
//   drho (float), id (int64), FluidPoint per particle (rebuilt each evaluation),
//   cell keys and indices (unsorted and sorted), per-particle DeviceLimits, one
//   scratch buffer for re-sorting; the static boundary (x, patch) sorted into its
//   cell order once at construction, with its cell starts.
//
// One force evaluation:
//   prepare       p = EOS(rho), FluidPoint, cell key (CellGrid::cellIndex), index
//   sort          CUB radix sort of (cell, index): stable, so the order within a
//                 cell is the index order, as CellList's counting sort
//   cellStarts    begin of each cell in the sorted order
//   evaluate      one thread per sorted position k (i = sorted[k], so a warp works
//                 on neighbouring particles): FluidPair::operator() over
//                 forEachNeighbourRange (full stencil, gather: no atomics), then
//                 gravity, Lennard-Jones and friction over the boundary cells, as
//                 CpuBackend::finishParticle; acc, drho and the limit terms
//   reduce        cub::DeviceReduce of the limit terms, copied to the host
// The update rules (sph/integrators/ParticleUpdates.H) run one thread per
// particle, then wrap periodic positions and move x0 by the same offset.
#pragma once

#include "CudaPrimitives.H"
#include "DeviceArray.H"

#include "solver/Backend.H"
#include "solver/SceneParameters.H"

#include "CellList.H"
#include "ParticleSet.H"

#include "sph/boundary/LennardJonesMonaghan1994.H"
#include "sph/eos/Tait.H"
#include "sph/friction/Friction.H"
#include "sph/integrators/ParticleUpdates.H"
#include "sph/pair/FluidPair.H"
#include "sph/viscosity/MonaghanArtificial.H"

#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

namespace sphFoam
{
namespace cudaKernels
{
constexpr int blockSize = 128;
inline unsigned blocks(int n) { return unsigned((n + blockSize - 1) / blockSize); }

//- The fluid state an update rule changes (device pointers).
struct FluidState
{
    dvec* x;
    rvec* U;
    real* rho;
    dvec* x0;
    rvec* v0;
    real* rho0;
    const rvec* acc;
    const real* drho;
};

static __global__ void prepareKernel(int n, CellGrid grid, TaitEquationOfState eos, const dvec* __restrict__ x,
                              const rvec* __restrict__ U, const real* __restrict__ rho, const real* __restrict__ mass,
                              real* __restrict__ p, FluidPoint* __restrict__ points, int* __restrict__ key,
                              int* __restrict__ index)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    const real r = rho[i];
    const real pr = eos.pressure(r);
    p[i] = pr;
    const real m = mass[i];
    points[i] = FluidPoint{U[i], r, pr / (r * r), eos.soundSpeed(r), m, m / r};
    key[i] = grid.cellIndex(x[i]);
    index[i] = i;
}

static __global__ void cellKeyKernel(int n, CellGrid grid, const dvec* __restrict__ x, int* __restrict__ key,
                              int* __restrict__ index)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    key[i] = grid.cellIndex(x[i]);
    index[i] = i;
}

template<class Pair, class Friction>
struct EvaluateArgs
{
    int n;
    CellGrid grid;
    Pair pair;
    Friction friction;
    rvec g;
    real ljRange2;
    const LennardJonesMonaghan1994* lj;
    const int* cellStart;        //!< fluid cells (this evaluation)
    const int* sorted;           //!< fluid indices in cell order
    const dvec* x;
    const FluidPoint* points;
    int nBoundary;
    const int* boundaryCellStart;
    const dvec* boundaryX;       //!< in cell order
    const int* boundaryPatch;
    rvec* acc;
    real* drho;
    DeviceLimits* limits;        //!< by sorted position
};

template<class Pair, class Friction>
__global__ void __launch_bounds__(blockSize) evaluateKernel(const EvaluateArgs<Pair, Friction> a)
{
    const int k = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (k >= a.n) return;
    const int i = a.sorted[k];
    const dvec xi = a.x[i];
    const FluidPoint A = a.points[i];
    const real support2 = a.pair.kernel.support2();

    FluidRates rates;
    forEachNeighbourRange(a.grid, a.cellStart, xi, [&](int begin, int end, const dvec& shift) {
        const dvec xs = xi - shift;
        for (int m = begin; m < end; ++m)
        {
            const int j = a.sorted[m];
            const rvec r(xs - a.x[j]);
            const real r2 = magSqr(r);
            if (r2 < support2 && j != i) a.pair(A, a.points[j], r, r2, rates);
        }
    });

    // Gravity and the boundary (CpuBackend::finishParticle).
    rvec acc = rates.acc + a.g;
    unsigned touched = 0;   // friction patches this particle interacts with
    if (a.nBoundary > 0)
        forEachNeighbourRange(a.grid, a.boundaryCellStart, xi, [&](int begin, int end, const dvec& shift) {
            const dvec xs = xi - shift;
            for (int j = begin; j < end; ++j)
            {
                const rvec r(xs - a.boundaryX[j]);
                const real r2 = magSqr(r);
                const int patch = a.boundaryPatch[j];
                if (r2 < a.ljRange2) acc += a.lj[patch].factor(r2) * r;
                if constexpr (Friction::enabled)
                    if (a.friction.touches(patch, r2)) touched |= 1u << patch;
            }
        });
    if constexpr (Friction::enabled)
        if (touched) acc += a.friction.acceleration(A.v, touched);

    a.acc[i] = acc;
    a.drho[i] = rates.drho;
    DeviceLimits l;
    l.acc2 = magSqr(acc);
    l.mu = rates.muMax;
    l.speed2 = magSqr(A.v);
    l.pairs = rates.pairs;
    a.limits[k] = l;
}

//- An update rule over every fluid particle, then the periodic wrap; x0 moves
//  with its wrapped particle (the RK3 stages combine x and x0).
template<class Rule>
__global__ void updateKernel(int n, CellGrid grid, Rule rule, FluidState s)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    rule(i, s);
    const dvec before = s.x[i];
    grid.wrap(s.x[i]);
    s.x0[i] += s.x[i] - before;
}

struct Rk3Rule
{
    double c, dt;
    __device__ void operator()(int i, const FluidState& s) const
    {
        rk3Stage(s.x[i], s.U[i], s.rho[i], s.x0[i], s.v0[i], s.rho0[i], s.acc[i], s.drho[i], c, dt);
    }
};

struct SymplecticPredictRule
{
    double dt;
    __device__ void operator()(int i, const FluidState& s) const
    {
        symplecticPredict(s.x[i], s.U[i], s.rho[i], s.x0[i], s.v0[i], s.rho0[i], s.acc[i], s.drho[i], dt);
    }
};

struct SymplecticCorrectRule
{
    double dt;
    __device__ void operator()(int i, const FluidState& s) const
    {
        symplecticCorrect(s.x[i], s.U[i], s.rho[i], s.x0[i], s.v0[i], s.rho0[i], s.acc[i], s.drho[i], dt);
    }
};

struct VerletRule
{
    double dt;
    bool euler;
    __device__ void operator()(int i, const FluidState& s) const
    {
        verletStep(s.x[i], s.U[i], s.rho[i], s.x0[i], s.v0[i], s.rho0[i], s.acc[i], s.drho[i], dt, euler);
    }
};

static __global__ void saveStateKernel(int n, const dvec* __restrict__ x, const rvec* __restrict__ U,
                                const real* __restrict__ rho, dvec* __restrict__ x0, rvec* __restrict__ v0,
                                real* __restrict__ rho0)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    x0[i] = x[i];
    v0[i] = U[i];
    rho0[i] = rho[i];
}

static __global__ void scaleVelocityKernel(int n, real f, rvec* __restrict__ U, rvec* __restrict__ v0)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    U[i] *= f;
    v0[i] *= f;
}

static __global__ void pressureKernel(int n, TaitEquationOfState eos, const real* __restrict__ rho, real* __restrict__ p)
{
    const int i = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (i >= n) return;
    p[i] = eos.pressure(rho[i]);
}

template<class T>
__global__ void gatherKernel(int n, const int* __restrict__ order, const T* __restrict__ in, T* __restrict__ out)
{
    const int k = int(blockIdx.x * blockDim.x + threadIdx.x);
    if (k >= n) return;
    out[k] = in[order[k]];
}
} // namespace cudaKernels

template<int Dim, class Kernel, class Diffusion, class Friction>
class CudaBackend final : public Backend
{
public:
    using Pair = FluidPair<Kernel, MonaghanArtificialViscosity, Diffusion>;

    CudaBackend(const SceneParameters& scene, const Pair& pair, const Friction& friction, const ParticleSet& fluid,
                const ParticleSet& boundary)
        : pair_(pair), friction_(friction), eos_(scene.rho0, scene.cs, scene.gamma),
          g_(real(scene.g.x), real(scene.g.y), real(scene.g.z)), n_(int(fluid.size())), name_(fluid.name)
    {
        static_assert(std::is_trivially_copyable_v<Pair> && std::is_trivially_copyable_v<Friction>
                          && std::is_trivially_copyable_v<CellGrid> && std::is_trivially_copyable_v<TaitEquationOfState>,
                      "kernel arguments must be plain data");
        grid_ = CellGrid(scene.lower, scene.upper, scene.interactionRadius(), scene.dimension, scene.periodic);
        nCells_ = grid_.nCells();
        keyBits_ = cudaPrimitives::keyBits(nCells_);

        std::vector<LennardJonesMonaghan1994> lj;
        for (const auto& p : scene.patches)
        {
            lj.emplace_back(p.d0, p.r0, p.p1, p.p2);
            ljRange2_ = std::max(ljRange2_, real(p.r0 * p.r0));
        }
        lj_.upload(lj);

        // Static boundary: into its cell order once (the visit then needs no indirection).
        {
            ParticleSet b = boundary;
            CellList cells;
            cells.build(b.x, grid_);
            b.applyPermutation(cells.order());
            nBoundary_ = int(b.size());
            boundaryX_.upload(b.x);
            boundaryPatch_.upload(b.patch);
            boundaryCellStart_.upload(cells.cellStart());
        }

        // Fluid: wrapped as CpuBackend does, then into cell order.
        std::vector<dvec> x = fluid.x;
        grid_.wrap(x);
        x_.upload(x);
        U_.upload(fluid.U);
        rho_.upload(fluid.rho);
        p_.upload(fluid.p);
        mass_.upload(fluid.mass);
        id_.upload(fluid.id);
        const std::size_t n = std::size_t(n_);
        x0_.resize(n); v0_.resize(n); rho0_.resize(n);
        acc_.resize(n); drho_.resize(n); points_.resize(n);
        key_.resize(n); keySorted_.resize(n); index_.resize(n); sorted_.resize(n);
        limits_.resize(n); scratch_.resize(n * sizeof(dvec));
        cellStart_.resize(std::size_t(nCells_) + 1);
        limitsOut_.resize(1);
        // Defined start-of-step state and rates (as the CPU's value-initialised vectors).
        SPH_CUDA(cudaMemset(x0_.data(), 0, x0_.bytes()));
        SPH_CUDA(cudaMemset(v0_.data(), 0, v0_.bytes()));
        SPH_CUDA(cudaMemset(rho0_.data(), 0, rho0_.bytes()));
        SPH_CUDA(cudaMemset(acc_.data(), 0, acc_.bytes()));
        SPH_CUDA(cudaMemset(drho_.data(), 0, drho_.bytes()));
        reorder();
        SPH_CUDA(cudaDeviceSynchronize());
        std::cout << "cuda back end: " << n_ << " fluid and " << nBoundary_ << " boundary particles, " << nCells_
                  << " cells; " << bytesPerParticle() << " bytes of device arrays a fluid particle" << std::endl;
    }

    std::string name() const override
    {
        return std::string("cuda<") + std::to_string(Dim) + "D," + Kernel::name + ",artificial," + Diffusion::name
             + "," + Friction::name + ">";
    }

    StepLimits evaluate() override
    {
        using namespace cudaKernels;
        if (n_ == 0) return StepLimits();
        prepareKernel<<<blocks(n_), blockSize>>>(n_, grid_, eos_, x_.data(), U_.data(), rho_.data(), mass_.data(),
                                                 p_.data(), points_.data(), key_.data(), index_.data());
        SPH_CUDA_LAUNCHED("prepareKernel");
        sortByCell();

        const EvaluateArgs<Pair, Friction> a{n_, grid_, pair_, friction_, g_, ljRange2_, lj_.data(),
                                             cellStart_.data(), sorted_.data(), x_.data(), points_.data(),
                                             nBoundary_, boundaryCellStart_.data(), boundaryX_.data(),
                                             boundaryPatch_.data(), acc_.data(), drho_.data(), limits_.data()};
        evaluateKernel<Pair, Friction><<<blocks(n_), blockSize>>>(a);
        SPH_CUDA_LAUNCHED("evaluateKernel");

        cudaPrimitives::reduceLimits(limits_.data(), n_, limitsOut_.data(), cubTemp_);
        DeviceLimits l;
        SPH_CUDA(cudaMemcpy(&l, limitsOut_.data(), sizeof l, cudaMemcpyDeviceToHost));
        StepLimits limits;
        limits.maxAcc = std::sqrt(double(l.acc2));
        limits.maxMu = double(l.mu);
        limits.maxSpeed = std::sqrt(double(l.speed2));
        limits.pairs = l.pairs;
        return limits;
    }

    void saveState() override
    {
        if (n_ == 0) return;
        cudaKernels::saveStateKernel<<<cudaKernels::blocks(n_), cudaKernels::blockSize>>>(
            n_, x_.data(), U_.data(), rho_.data(), x0_.data(), v0_.data(), rho0_.data());
        SPH_CUDA_LAUNCHED("saveStateKernel");
    }

    void rk3Stage(double c, double dt) override { update(cudaKernels::Rk3Rule{c, dt}); }
    void symplecticPredict(double dt) override { update(cudaKernels::SymplecticPredictRule{dt}); }
    void symplecticCorrect(double dt) override { update(cudaKernels::SymplecticCorrectRule{dt}); }
    void verletStep(double dt, bool euler) override { update(cudaKernels::VerletRule{dt, euler}); }

    void scaleVelocity(double factor) override
    {
        if (n_ == 0) return;
        cudaKernels::scaleVelocityKernel<<<cudaKernels::blocks(n_), cudaKernels::blockSize>>>(
            n_, real(factor), U_.data(), v0_.data());
        SPH_CUDA_LAUNCHED("scaleVelocityKernel");
    }

    //- Gather every per-particle array into cell order (the sort is stable:
    //  the same permutation as CellList's).
    void reorder() override
    {
        using namespace cudaKernels;
        if (n_ == 0) return;
        cellKeyKernel<<<blocks(n_), blockSize>>>(n_, grid_, x_.data(), key_.data(), index_.data());
        SPH_CUDA_LAUNCHED("cellKeyKernel");
        cudaPrimitives::sortPairs(key_.data(), keySorted_.data(), index_.data(), sorted_.data(), n_, keyBits_, cubTemp_);
        permute(x_);
        permute(U_);
        permute(rho_);
        permute(p_);
        permute(mass_);
        permute(id_);
        permute(x0_);
        permute(v0_);
        permute(rho0_);
    }

    void download(ParticleSet& out) override
    {
        if (n_ > 0)
        {
            cudaKernels::pressureKernel<<<cudaKernels::blocks(n_), cudaKernels::blockSize>>>(n_, eos_, rho_.data(), p_.data());
            SPH_CUDA_LAUNCHED("pressureKernel");
        }
        out = ParticleSet(name_);
        x_.download(out.x);
        U_.download(out.U);
        rho_.download(out.rho);
        p_.download(out.p);
        mass_.download(out.mass);
        id_.download(out.id);
        out.patch.assign(std::size_t(n_), ParticleSet::fluidPatch);
    }

    std::size_t countOutside() const override
    {
        x_.download(hostX_);
        return grid_.countOutside(hostX_);
    }

    //- Device memory per fluid particle (bytes), and in all (with the boundary,
    //  cells and CUB's scratch).
    std::size_t bytesPerParticle() const
    {
        return sizeof(dvec) * 2 + sizeof(rvec) * 3 + sizeof(real) * 5 + sizeof(std::int64_t) + sizeof(FluidPoint)
             + sizeof(int) * 4 + sizeof(DeviceLimits) + sizeof(dvec);
    }

private:
    template<class Rule>
    void update(const Rule& rule)
    {
        if (n_ == 0) return;
        const cudaKernels::FluidState s{x_.data(), U_.data(), rho_.data(), x0_.data(), v0_.data(), rho0_.data(),
                                        acc_.data(), drho_.data()};
        cudaKernels::updateKernel<<<cudaKernels::blocks(n_), cudaKernels::blockSize>>>(n_, grid_, rule, s);
        SPH_CUDA_LAUNCHED("updateKernel");
    }

    //- Cell keys in key_, indices in index_ -> sorted_ and cellStart_.
    void sortByCell()
    {
        cudaPrimitives::sortPairs(key_.data(), keySorted_.data(), index_.data(), sorted_.data(), n_, keyBits_, cubTemp_);
        cudaPrimitives::cellStarts(keySorted_.data(), n_, nCells_, cellStart_.data());
    }

    //- a <- a[sorted_] through the scratch buffer.
    template<class T>
    void permute(DeviceArray<T>& a)
    {
        T* tmp = reinterpret_cast<T*>(scratch_.data());
        cudaKernels::gatherKernel<T><<<cudaKernels::blocks(n_), cudaKernels::blockSize>>>(n_, sorted_.data(), a.data(), tmp);
        SPH_CUDA_LAUNCHED("gatherKernel");
        SPH_CUDA(cudaMemcpy(a.data(), tmp, a.bytes(), cudaMemcpyDeviceToDevice));
    }

    Pair pair_;
    Friction friction_;
    TaitEquationOfState eos_;
    rvec g_;
    CellGrid grid_;
    int nCells_ = 0, keyBits_ = 1;
    real ljRange2_ = 0;
    int n_ = 0, nBoundary_ = 0;
    std::string name_;

    DeviceArray<LennardJonesMonaghan1994> lj_;
    DeviceArray<dvec> boundaryX_;
    DeviceArray<int> boundaryPatch_, boundaryCellStart_;

    DeviceArray<dvec> x_, x0_;
    DeviceArray<rvec> U_, v0_, acc_;
    DeviceArray<real> rho_, rho0_, p_, mass_, drho_;
    DeviceArray<std::int64_t> id_;
    DeviceArray<FluidPoint> points_;
    DeviceArray<int> key_, keySorted_, index_, sorted_, cellStart_;
    DeviceArray<DeviceLimits> limits_, limitsOut_;
    DeviceArray<unsigned char> scratch_, cubTemp_;
    mutable std::vector<dvec> hostX_;
};
} // namespace sphFoam
