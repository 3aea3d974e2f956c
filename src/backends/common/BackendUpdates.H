// Backend::update written once for both back ends: an UpdateStep
// (sph/integrators/UpdateStep.H) over a view of the fluid state. A back end
// makes the view of its arrays and says how it loops (an OpenMP loop, a CUDA
// kernel); the rule, the periodic wrap and the saved position's bookkeeping
// are here, SPH_HD, so the two back ends cannot drift apart.
#pragma once

#include "CellGrid.H"
#include "primitives/Vec3.H"
#include "sph/integrators/UpdateStep.H"

#include <type_traits>

//- UpdateParticle's body must be inlined into each back end's loop: GCC
//  kept it a call per particle (callgrind: the update loops +30 %).
#if defined(__CUDACC__)
#define SPH_UPDATE_INLINE __host__ __device__ __forceinline__
#else
#define SPH_UPDATE_INLINE inline __attribute__((always_inline))
#endif

namespace sphFoam
{
//- How a back end keeps the saved (start-of-step, or Verlet's previous)
//  position x0. Its wrap: the RK3 stages combine x and x0, so x0 must stay on
//  the same side of a periodic seam as its particle.
//  SavedAbsolute  x0 itself (CpuBackend): moved by the wrap's shift.
//  SavedOffset    d0 = x0 - x in real (CudaBackend: x0 is at most a few dt |v|
//                 away, so float keeps it to ~1e-8 dx in 12 bytes, not 24): the
//                 wrap moves x and x0 together, d0 stays.
struct SavedAbsolute
{
    using type = dvec;
    SPH_HD static dvec position(const dvec& /*x*/, const dvec& saved) { return saved; }
    SPH_HD static dvec stored(const dvec& x0, const dvec& /*x*/) { return x0; }
    SPH_HD static void shift(dvec& saved, const dvec& by) { saved += by; }
};

struct SavedOffset
{
    using type = rvec;
    SPH_HD static dvec position(const dvec& x, const rvec& d0) { return x + dvec(d0); }
    SPH_HD static rvec stored(const dvec& x0, const dvec& x) { return rvec(x0 - x); }
    SPH_HD static void shift(rvec&, const dvec&) {}
};

//- The fluid state an update reads and writes, by particle index: pointers
//  into a back end's arrays (host or device), trivially copyable.
template<class Saved>
struct ParticleStateView
{
    int n;
    dvec* x;
    rvec* U;
    real* rho;
    typename Saved::type* x0;
    rvec* U0;
    real* rho0;
    const rvec* acc;
    const real* drho;
};

//- One rule on particle i, then (a rule that moves it) the periodic wrap.
//  Saving y0 moves nothing and is not wrapped: y is left to the bit.
template<class Saved, class Rule>
struct UpdateParticle
{
    ParticleStateView<Saved> s;
    CellGrid grid;
    Rule rule;

    SPH_UPDATE_INLINE void operator()(int i) const
    {
        dvec x = s.x[i];
        dvec x0 = Saved::position(x, s.x0[i]);
        rule(x, s.U[i], s.rho[i], x0, s.U0[i], s.rho0[i], s.acc[i], s.drho[i]);
        typename Saved::type saved = Saved::stored(x0, x);
        if constexpr (!std::is_same_v<Rule, SaveRule>)
        {
            const dvec unwrapped = x;
            grid.wrap(x);
            Saved::shift(saved, x - unwrapped);
            s.x[i] = x;
        }
        s.x0[i] = saved;
    }
};

//- step on every particle of s: forEach(f) calls f(i) for i < s.n (the back
//  end's loop), compiled once for each rule (visitRule).
template<class Saved, class ForEach>
void applyUpdate(const UpdateStep& step, const ParticleStateView<Saved>& s, const CellGrid& grid, ForEach&& forEach)
{
    visitRule(step, [&](const auto& rule)
    {
        using Rule = std::decay_t<decltype(rule)>;
        forEach(UpdateParticle<Saved, Rule>{s, grid, rule});
    });
}
} // namespace sphFoam
