// The inlet's and outlet's exchange on the device (OpenBoundaryRule, the same
// rule as OpenBoundaryBackend's host exchange): a count per particle (0, 1 or
// 2), CUB's exclusive sum of the counts, and a scatter into the alternate
// arrays, which then swap with the fluid's. The host reads 8 bytes (the
// tallies); no copy of the fluid leaves the device. A rebuild of the paper's
// channel comes every ~50 steps, so the fluid's download and upload at each
// (~10 MB each way at 2x10^5 particles) would weigh on the run.
// Memory: the alternates and the counts are 60 bytes a fluid particle, taken
// only in a run with an inlet or outlet (the 2-D paper case: 12 MB); not in
// CudaBackend::bytesPerParticle, which is the stepping's.
// Compiled once (CudaOpenBoundary.cu): no instantiation depends on it.
#pragma once

#include "DeviceArray.H"

#include "core/primitives/Vec3.H"
#include "core/primitives/precision.H"
#include "solver/OpenBoundaryRule.H"

#include <cstdint>

namespace sphFoam
{
//- The fluid arrays an exchange rewrites (what a particle carries between
//  steps; the start-of-step state and the rates are the caller's to reset).
struct CudaFluidArrays
{
    DeviceArray<dvec>& x;
    DeviceArray<rvec>& U;
    DeviceArray<real>& rho;
    DeviceArray<real>& mass;
    DeviceArray<std::int64_t>& id;   //!< tagged (TaggedId.H)
};

class CudaOpenBoundaryExchange
{
public:
    //- Applies rule to the n particles of fluid, in their order (a crossing
    //  buffer particle's successor just before it, as the host's exchange);
    //  returns the new count. entered, left: as Backend::exchangeOpenBoundaries.
    int apply(const OpenBoundaryRule& rule, int n, CudaFluidArrays fluid, long& entered, long& left);

private:
    DeviceArray<int> count_, offset_, tally_;
    DeviceArray<unsigned char> scanTemp_;
    DeviceArray<dvec> x_;
    DeviceArray<rvec> U_;
    DeviceArray<real> rho_, mass_;
    DeviceArray<std::int64_t> id_;
};
} // namespace sphFoam
