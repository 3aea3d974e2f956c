// The CUDA back end: the same physics as CpuBackend (every term from src/sph,
// SPH_HD), looped on the GPU. Included by the CudaBackend*.cu files only. Its
// kernels: CudaKernels.cuh (layouts, the small per-particle ones),
// CudaEvaluateKernel.cuh (the force evaluation); the update rules are
// BackendUpdates.H's, as the CPU's.
//
// Device data, structure of arrays, fluid by particle index:
//   x (double3 as dvec), d0 = x0 - x, U, v0, acc (rvec), rho, rho0, mass, drho
//   (real), id (int64), the sorted order (int); two work arrays rebuilt in
//   cell order at every evaluation: pos (real4: the position relative to its
//   cell's corner, and the cell's x coordinate) and points (two real4: what a
//   neighbour's pair term reads). Between evaluations the work arrays double as
//   the sort's keys, indices and alternate buffers and the reorder's scratch,
//   so 148 bytes a fluid particle (float build) is all. The static boundary is
//   packed once, in its cell order, as pos (w = cx*32 + patch), with its cell starts.
//
// One force evaluation (5 launches + CUB's sort):
//   cellKey       cell key (CellGrid::cellIndex) and index of every particle
//   sort          CUB radix sort of (cell, index): stable, so the order within a
//                 cell is the index order, as CellList's counting sort
//   cellStarts    begin of each cell in the sorted order
//   gatherPoints  pos and points in cell order (k = sorted position)
//   evaluate      one thread per sorted position k (CudaEvaluateKernel.cuh):
//                 the fluid pairs, the walls, the step limits into one
//                 accumulator, which the host copies back (24 bytes).
// The update rules (sph/integrators/ParticleUpdates.H through
// BackendUpdates.H) run one thread per particle, then wrap periodic positions;
// x0 is kept as the offset d0 (SavedOffset).
// reorder() (every reorderInterval steps) permutes the state into cell order,
// so that the gathers above read nearly contiguous memory.
#pragma once

#include "CudaEvaluateKernel.cuh"
#include "CudaKernels.cuh"
#include "CudaOpenBoundary.H"
#include "CudaPrimitives.H"
#include "DeviceArray.H"
#include "TaggedId.H"

#include "BackendUpdates.H"
#include "PreviousState.H"
#include "CompiledOptions.H"
#include "WallTables.H"

#include "solver/Backend.H"
#include "case/SceneParameters.H"

#include "CellList.H"
#include "RowCursor.H"
#include "error/error.H"
#include "ParticleSet.H"

#include "sph/boundary/WallInteraction.H"
#include "sph/eos/Tait.H"
#include "sph/pair/FluidPair.H"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <type_traits>
#include <vector>

namespace sphFoam
{
template<int Dim, class Kernel, class Viscosity, class Diffusion, class Friction>
class CudaBackend final : public Backend
{
public:
    using Pair = FluidPair<Kernel, Viscosity, Diffusion>;

    //- The terms from the scene (makePair, makeWallTables), as the CPU's.
    CudaBackend(const SceneParameters& scene, const ParticleSet& fluid, const ParticleSet& boundary)
        : pair_(makePair<Kernel, Viscosity, Diffusion>(scene)), eos_(scene.rho0, scene.cs, scene.gamma),
          g_(real(scene.g.x), real(scene.g.y), real(scene.g.z)), n_(int(fluid.size())), name_(fluid.name)
    {
        static_assert(std::is_trivially_copyable_v<Pair> && std::is_trivially_copyable_v<WallInteraction<Friction>>
                          && std::is_trivially_copyable_v<CellGrid> && std::is_trivially_copyable_v<TaitEquationOfState>,
                      "kernel arguments must be plain data");
        // Cells of R/2 with rows trimmed to the sphere (TrimmedRows.H: 2.6 x fewer
        // candidates in 3-D than cells of R) where every periodic axis keeps the
        // 2 reach + 1 cells that rule out meeting a neighbour through two images.
        const double R = scene.interactionRadius();
        reach_ = 2;
        for (int ax = 0; ax < 3; ++ax)
            if (scene.periodic[ax] && std::floor((scene.upper[ax] - scene.lower[ax]) / (R / reach_) * (1 - 1e-12)) < 2 * reach_ + 1)
                reach_ = 1;
        grid_ = CellGrid(scene.lower, scene.upper, R / reach_, scene.dimension, scene.periodic);
        fluidRadius_ = std::sqrt(double(pair_.kernel.support2())) * (1 + RowCursor::radiusMargin);
        nCells_ = grid_.nCells();
        keyBits_ = cudaPrimitives::keyBits(nCells_);

        const WallTables walls = makeWallTables(scene);
        checkBoundaryPatches(boundary, scene);
        boundaryRadius_ = std::sqrt(walls.template reach2<Friction>()) * (1 + RowCursor::radiusMargin);
        lj_.upload(walls.lj);
        wall_ = WallInteraction<Friction>{lj_.data(), walls.ljRange2, walls.template frictionTerm<Friction>()};
        packBoundary(boundary);

        cellStart_.resize(std::size_t(nCells_) + 1);
        SPH_CUDA(cudaStreamCreate(&stream_));
        const char* graphs = std::getenv("SPHFOAM_CUDA_GRAPHS");
        useGraphs_ = !(graphs && std::string(graphs) == "0");
        const char* deviceExchange = std::getenv("SPHFOAM_CUDA_DEVICE_EXCHANGE");
        deviceExchange_ = !(deviceExchange && std::string(deviceExchange) == "0");
        limits_.resize(1);
        SPH_CUDA(cudaMemset(limits_.data(), 0, limits_.bytes()));
        setFluid(fluid);
        std::cout << "cuda back end: " << n_ << " fluid and " << nBoundary_ << " boundary particles, " << nCells_
                  << " cells of R/" << reach_ << "; " << bytesPerParticle() << " bytes of device arrays a fluid particle" << std::endl;
    }

    ~CudaBackend() override
    {
        if (evaluationGraph_) cudaGraphExecDestroy(evaluationGraph_);
        if (stream_) cudaStreamDestroy(stream_);
    }

    CudaBackend(const CudaBackend&) = delete;
    CudaBackend& operator=(const CudaBackend&) = delete;

    std::string name() const override { return instantiationName<Dim, Kernel, Viscosity, Diffusion, Friction>("cuda"); }

    StepLimits evaluate() override
    {
        if (n_ == 0) return StepLimits();
        launchEvaluation();
        const cudaKernels::LimitAccumulator l = readLimits();
        const auto asFloat = [](unsigned bits) { float f; std::memcpy(&f, &bits, sizeof f); return double(f); };
        StepLimits limits;
        limits.maxAcc = std::sqrt(asFloat(l.acc2));
        limits.maxMu = asFloat(l.mu);
        limits.maxSpeed = std::sqrt(asFloat(l.speed2));
        limits.pairs = reportPairs(l);
        return limits;
    }

    //- No copy back, no synchronisation: the host goes on queueing the next
    //  stage while the device works (the pairs wait on the device's counter).
    void evaluateRates() override
    {
        if (n_ > 0) launchEvaluation();
    }

    unsigned long long takeUnreportedPairs() override
    {
        return n_ > 0 ? reportPairs(readLimits()) : 0;
    }

    //- The fluid part of the construction again; the grid, the static
    //  boundary (its packing and near-cell flags: the costly part of a
    //  construction), the stream and the pair counter stay. The evaluation
    //  graph holds the old arrays and count: it is captured again.
    //  OpenBoundaryBackend rebuilds through this every ~dx/U of flow.
    bool replaceFluid(const ParticleSet& fluid) override
    {
        dropGraph();
        setFluid(fluid);
        return true;
    }

    //- The inlet's and outlet's exchange on the device (CudaOpenBoundary.H),
    //  then the fluid's work arrays and order as setFluid leaves them.
    //  SPHFOAM_CUDA_DEVICE_EXCHANGE=0: declined (the host path, for comparison).
    bool exchangeOpenBoundaries(const OpenBoundaryRule& rule, long& entered, long& left) override
    {
        if (!deviceExchange_) return false;
        dropGraph();
        n_ = openBoundary_.apply(rule, n_, CudaFluidArrays{x_, U_, rho_, mass_, id_}, entered, left);
        prepareFluid();
        return true;
    }

    //- An update (BackendUpdates.H: the rule, the periodic wrap; x0 as the
    //  offset d0) as one kernel, one thread a particle.
    void update(const UpdateStep& step) override
    {
        if (n_ == 0) return;
        const ParticleStateView<SavedOffset> s{n_, x_.data(), U_.data(), rho_.data(), d0_.data(), v0_.data(),
                                               rho0_.data(), acc_.data(), drho_.data()};
        applyUpdate(step, s, grid_, [n = n_](const auto& updateParticle)
        {
            cudaKernels::forEachParticleKernel<<<cudaKernels::blocks(n), cudaKernels::blockSize>>>(n, updateParticle);
            SPH_CUDA_LAUNCHED("forEachParticleKernel (update)");
        });
    }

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
        cellKeyKernel<<<blocks(n_), blockSize>>>(n_, grid_, x_.data(), keyScratch(), indexScratch());
        SPH_CUDA_LAUNCHED("cellKeyKernel");
        sortByCell();
        permute(x_);
        permute(U_);
        permute(rho_);
        permute(mass_);
        permute(id_);
        permute(d0_);
        permute(v0_);
        permute(rho0_);
    }

    void download(ParticleSet& out) override
    {
        out = ParticleSet(name_);
        x_.download(out.x);
        U_.download(out.U);
        rho_.download(out.rho);
        out.p.resize(out.rho.size());   // the equation of state on the host (no device array for p)
        for (std::size_t i = 0; i < out.rho.size(); ++i) out.p[i] = eos_.pressure(out.rho[i]);
        mass_.download(out.mass);
        id_.download(out.id);
        out.patch.resize(std::size_t(n_));
        for (std::size_t i = 0; i < out.id.size(); ++i) decodeId(out.id[i], out.patch[i]);
    }

    //- x, U, rho from the host, in download()'s order (a parallel run's ghost refresh).
    void upload(const ParticleSet& in) override
    {
        if (in.size() != std::size_t(n_))
            throw FatalError("cuda back end upload: " + std::to_string(in.size()) + " particles for " + std::to_string(n_));
        x_.upload(in.x);
        U_.upload(in.U);
        rho_.upload(in.rho);
    }

    //- Verlet's previous state, in download()'s order (a Verlet time folder's
    //  Uprev, rhoPrev: a restart then steps as the run that went on).
    bool downloadPrevious(std::vector<rvec>& U0, std::vector<real>& rho0) override
    {
        v0_.download(U0);
        rho0_.download(rho0);
        return true;
    }

    bool uploadPrevious(const std::vector<std::int64_t>& id, const std::vector<rvec>& U0,
                        const std::vector<real>& rho0) override
    {
        std::vector<std::int64_t> ids;
        id_.download(ids);
        int patch = 0;
        for (auto& i : ids) decodeId(i, patch);   // the plain ids, as the time folder has them
        std::vector<rvec> u;
        std::vector<real> r;
        previousStateInOrder(ids, id, U0, rho0, u, r, "CudaBackend");
        v0_.upload(u);
        rho0_.upload(r);
        return true;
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
        // x; x0 - x, U, v0, acc; rho, rho0, mass, drho; id; sorted; the cell-ordered work arrays
        return sizeof(dvec) + sizeof(rvec) * 4 + sizeof(real) * 4 + sizeof(std::int64_t) + sizeof(int)
             + sizeof(cudaKernels::real4) + sizeof(cudaKernels::PackedPoint);
    }

private:
    //- The static boundary into its cell order, once (the visit then needs
    //  no indirection): packed positions, cell starts, near-cell flags.
    void packBoundary(const ParticleSet& boundary)
    {
        ParticleSet b = boundary;
        CellList cells;
        cells.build(b.x, grid_);
        b.applyPermutation(cells.order());
        nBoundary_ = int(b.size());
        DeviceArray<dvec> bx;
        DeviceArray<int> bp;
        bx.upload(b.x);
        bp.upload(b.patch);
        boundaryPos_.resize(b.size());
        if (nBoundary_ > 0)
        {
            cudaKernels::packBoundaryKernel<<<cudaKernels::blocks(nBoundary_), cudaKernels::blockSize>>>(
                nBoundary_, grid_, bx.data(), bp.data(), boundaryPos_.data());
            SPH_CUDA_LAUNCHED("packBoundaryKernel");
            SPH_CUDA(cudaDeviceSynchronize());
        }
        boundaryCellStart_.upload(cells.cellStart());
        boundaryNear_.upload(cellsNearBoundary(cells.cellStart()));
    }

    //- The fluid's arrays from the host (wrapped as CpuBackend does), then
    //  into cell order; the start-of-step state and rates zeroed.
    void setFluid(const ParticleSet& fluid)
    {
        n_ = int(fluid.size());
        name_ = fluid.name;
        std::vector<dvec> x = fluid.x;
        grid_.wrap(x);
        x_.upload(x);
        U_.upload(fluid.U);
        rho_.upload(fluid.rho);
        mass_.upload(fluid.mass);
        // The ghost and inflow flags travel in the id (encodeId): no array of their own.
        std::vector<std::int64_t> ids(fluid.size());
        for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = encodeId(fluid.id[i], fluid.patch[i]);
        id_.upload(ids);
        prepareFluid();
    }

    //- The evaluation graph holds the old arrays and count: captured again
    //  at the next evaluation.
    void dropGraph()
    {
        SPH_CUDA(cudaDeviceSynchronize());
        if (evaluationGraph_)
        {
            SPH_CUDA(cudaGraphExecDestroy(evaluationGraph_));
            evaluationGraph_ = nullptr;
        }
        evaluations_ = 0;
    }

    //- With x, U, rho, mass and id of n_ particles in place: the other
    //  arrays sized, the start-of-step state and rates zeroed, cell order.
    void prepareFluid()
    {
        const std::size_t n = std::size_t(n_);
        d0_.resize(n); v0_.resize(n); rho0_.resize(n);
        acc_.resize(n); drho_.resize(n); points_.resize(n); pos_.resize(n);
        sorted_.resize(n);
        static_assert(sizeof(cudaKernels::PackedPoint) >= sizeof(dvec) && sizeof(cudaKernels::PackedPoint) >= 2 * sizeof(int)
                          && sizeof(cudaKernels::real4) >= sizeof(int),
                      "the work arrays double as the sort's and the permutation's scratch");
        // Defined start-of-step state and rates (as the CPU's value-initialised vectors).
        SPH_CUDA(cudaMemset(d0_.data(), 0, d0_.bytes()));
        SPH_CUDA(cudaMemset(v0_.data(), 0, v0_.bytes()));
        SPH_CUDA(cudaMemset(rho0_.data(), 0, rho0_.bytes()));
        SPH_CUDA(cudaMemset(acc_.data(), 0, acc_.bytes()));
        SPH_CUDA(cudaMemset(drho_.data(), 0, drho_.bytes()));
        reorder();
        SPH_CUDA(cudaDeviceSynchronize());
    }

    //- By cell: 1 where a boundary particle lies within reach_ cells along
    //  every axis (periodic axes wrapped), i.e. where the boundary rows can
    //  hold one. Far from the walls the boundary pass then costs one load,
    //  not the 25 rows' set-up (3-D).
    std::vector<unsigned char> cellsNearBoundary(const std::vector<int>& cellStart) const
    {
        std::vector<unsigned char> near(std::size_t(nCells_), 0);
        int n[3];
        for (int ax = 0; ax < 3; ++ax) n[ax] = grid_.nCells(ax);
        const auto axisRange = [&](int ax, int c, int d, int& k) {
            k = c + d;
            if (n[ax] == 1) { k = 0; return d == 0; }
            if (grid_.periodic(ax)) { k = (k % n[ax] + n[ax]) % n[ax]; return true; }
            return k >= 0 && k < n[ax];
        };
        for (int cz = 0; cz < n[2]; ++cz)
            for (int cy = 0; cy < n[1]; ++cy)
                for (int cx = 0; cx < n[0]; ++cx)
                {
                    const int cell = grid_.cellIndex(cx, cy, cz);
                    if (cellStart[std::size_t(cell)] == cellStart[std::size_t(cell) + 1]) continue;
                    for (int dz = -reach_; dz <= reach_; ++dz)
                        for (int dy = -reach_; dy <= reach_; ++dy)
                            for (int dx = -reach_; dx <= reach_; ++dx)
                            {
                                int kx, ky, kz;
                                if (axisRange(0, cx, dx, kx) && axisRange(1, cy, dy, ky) && axisRange(2, cz, dz, kz))
                                    near[std::size_t(grid_.cellIndex(kx, ky, kz))] = 1;
                            }
                }
        return near;
    }

    //- One evaluation's launches (cell keys, sort, cell starts, points,
    //  limits reset, pair loop) on stream_. From the second evaluation on
    //  they are replayed as one CUDA graph: a small case is launch-bound
    //  (~8 launches an evaluation, each a few microseconds of host time), and
    //  nothing in them changes between evaluations (the same arrays, n and
    //  sort buffers; the first evaluation sized CUB's scratch). The update
    //  kernels stay on the legacy default stream, which orders itself with
    //  stream_ (a blocking stream). SPHFOAM_CUDA_GRAPHS=0 launches plainly.
    void launchEvaluation()
    {
        if (evaluationGraph_)
        {
            SPH_CUDA(cudaGraphLaunch(evaluationGraph_, stream_));
            return;
        }
        if (!useGraphs_ || evaluations_++ == 0)
        {
            enqueueEvaluation();
            return;
        }
        cudaGraph_t graph = nullptr;
        SPH_CUDA(cudaStreamBeginCapture(stream_, cudaStreamCaptureModeThreadLocal));
        enqueueEvaluation();
        SPH_CUDA(cudaStreamEndCapture(stream_, &graph));
        SPH_CUDA(cudaGraphInstantiate(&evaluationGraph_, graph, 0));
        SPH_CUDA(cudaGraphDestroy(graph));
        SPH_CUDA(cudaGraphLaunch(evaluationGraph_, stream_));
    }

    void enqueueEvaluation()
    {
        using namespace cudaKernels;
        cellKeyKernel<<<blocks(n_), blockSize, 0, stream_>>>(n_, grid_, x_.data(), keyScratch(), indexScratch());
        SPH_CUDA_LAUNCHED("cellKeyKernel");
        sortByCell(stream_);
        gatherPointsKernel<<<blocks(n_), blockSize, 0, stream_>>>(n_, grid_, eos_, sorted_.data(), x_.data(), U_.data(),
                                                                  rho_.data(), mass_.data(), pos_.data(), points_.data());
        SPH_CUDA_LAUNCHED("gatherPointsKernel");

        // The maxima start again; the pair counter runs on (reportPairs).
        SPH_CUDA(cudaMemsetAsync(limits_.data(), 0, offsetof(LimitAccumulator, pairs), stream_));
        const EvaluateArgs<Pair, Friction> a{n_, grid_, pair_, wall_, g_, RowGrid(grid_), reach_,
                                             float(fluidRadius_), float(boundaryRadius_), cellStart_.data(), sorted_.data(), x_.data(), id_.data(), pos_.data(),
                                             points_.data(), nBoundary_, boundaryCellStart_.data(), boundaryNear_.data(),
                                             boundaryPos_.data(), acc_.data(), drho_.data(), limits_.data()};
        evaluateKernel<Pair, Friction><<<blocks(n_), blockSize, 0, stream_>>>(a);
        SPH_CUDA_LAUNCHED("evaluateKernel");
    }

    cudaKernels::LimitAccumulator readLimits() const
    {
        cudaKernels::LimitAccumulator l;
        SPH_CUDA(cudaMemcpy(&l, limits_.data(), sizeof l, cudaMemcpyDeviceToHost));
        return l;
    }

    //- Pairs counted on the device since the last report.
    unsigned long long reportPairs(const cudaKernels::LimitAccumulator& l)
    {
        const unsigned long long p = l.pairs - reportedPairs_;
        reportedPairs_ = l.pairs;
        return p;
    }

    //- The sort's input indices live in the points array (free until gatherPoints).
    int* indexScratch() { return reinterpret_cast<int*>(points_.data()); }
    //- And the cell keys right after them (points_ holds 8 ints a particle).
    int* keyScratch() { return reinterpret_cast<int*>(points_.data()) + n_; }

    //- Cell keys in keyScratch(), indices in indexScratch() -> sorted_ and cellStart_.
    //  CUB's double-buffer sort: the alternate keys live in pos_ (free until
    //  gatherPoints), so the sort needs no array of its own.
    void sortByCell(cudaStream_t stream = 0)
    {
        const cudaPrimitives::SortedPairs r = cudaPrimitives::sortPairs(
            keyScratch(), reinterpret_cast<int*>(pos_.data()), indexScratch(), sorted_.data(), n_, keyBits_, cubTemp_,
            stream);
        if (r.values != sorted_.data())
            SPH_CUDA(cudaMemcpyAsync(sorted_.data(), r.values, sizeof(int) * std::size_t(n_), cudaMemcpyDeviceToDevice,
                                     stream));
        cudaPrimitives::cellStarts(r.keys, n_, nCells_, cellStart_.data(), stream);
    }

    //- a <- a[sorted_] through the points array (free outside evaluate()).
    template<class T>
    void permute(DeviceArray<T>& a)
    {
        T* tmp = reinterpret_cast<T*>(points_.data());
        cudaKernels::gatherKernel<T><<<cudaKernels::blocks(n_), cudaKernels::blockSize>>>(n_, sorted_.data(), a.data(), tmp);
        SPH_CUDA_LAUNCHED("gatherKernel");
        SPH_CUDA(cudaMemcpy(a.data(), tmp, a.bytes(), cudaMemcpyDeviceToDevice));
    }

    Pair pair_;
    WallInteraction<Friction> wall_{};   //!< lj_ is its table
    TaitEquationOfState eos_;
    rvec g_;
    CellGrid grid_;
    int nCells_ = 0, keyBits_ = 1;
    int reach_ = 1;
    double fluidRadius_ = 0, boundaryRadius_ = 0;
    int n_ = 0, nBoundary_ = 0;
    std::string name_;

    DeviceArray<LennardJonesMonaghan1994> lj_;
    DeviceArray<cudaKernels::real4> boundaryPos_;
    DeviceArray<int> boundaryCellStart_;
    DeviceArray<unsigned char> boundaryNear_;

    DeviceArray<dvec> x_;
    DeviceArray<rvec> d0_, U_, v0_, acc_;
    DeviceArray<real> rho_, rho0_, mass_, drho_;
    DeviceArray<std::int64_t> id_;
    DeviceArray<cudaKernels::real4> pos_;             //!< cell order, rebuilt each evaluation
    DeviceArray<cudaKernels::PackedPoint> points_;    //!< cell order, rebuilt each evaluation
    DeviceArray<int> sorted_, cellStart_;
    DeviceArray<cudaKernels::LimitAccumulator> limits_;
    cudaStream_t stream_ = nullptr;               //!< the evaluation's (blocking: ordered with stream 0)
    cudaGraphExec_t evaluationGraph_ = nullptr;
    bool useGraphs_ = true;
    bool deviceExchange_ = true;   //!< exchangeOpenBoundaries on the device (SPHFOAM_CUDA_DEVICE_EXCHANGE)
    int evaluations_ = 0;
    unsigned long long reportedPairs_ = 0;   //!< the device's pair counter at the last report
    DeviceArray<unsigned char> cubTemp_;
    CudaOpenBoundaryExchange openBoundary_;   //!< its arrays are allocated only in a run with an inlet or outlet
    mutable std::vector<dvec> hostX_;
};
} // namespace sphFoam
