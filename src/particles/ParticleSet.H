// ParticleSet: the particles of one set (the fluid, or one static boundary set),
// stored as a structure of arrays.
//
// Fields (all arrays have size()):
//   x     positions, always double (dvec): a particle stays resolved to 1e-6 dx
//         anywhere in a 2 km channel, whatever `real` is
//   U     velocity (rvec)
//   rho   density, p pressure, mass (real)
//   patch patch id: fluidPatch (-1) for fluid particles, >= 0 the index of the
//         boundary patch (named boundary group) a boundary particle belongs to;
//         ghostPatch (-2) for a parallel run's copies of another rank's fluid
//         particles (neighbours only: their own rates and limits are not used)
//   id    persistent particle id (int64), kept through re-sorting and restarts
//
// applyPermutation(order) reorders every array together so that the solver can
// keep particles sorted by cell (CellList::order()) for memory locality.
#pragma once

#include "error/error.H"
#include "primitives/Vec3.H"

#include <cstdint>
#include <string>
#include <vector>

namespace sphFoam
{
//- One particle, by value: for generators, tests and I/O, not for hot loops.
struct Particle
{
    dvec x;
    rvec U;
    real rho = 0;
    real p = 0;
    real mass = 0;
    int patch = -1;
    std::int64_t id = 0;
};

class ParticleSet
{
public:
    //- The patch id fluid particles carry.
    static constexpr int fluidPatch = -1;
    //- The patch id of ghost fluid particles (parallel runs: ParallelBackend).
    static constexpr int ghostPatch = -2;
    //- The patch id of an inlet's buffer particles (OpenBoundaryBackend).
    static constexpr int inflowPatch = -3;

    std::string name;                //!< "fluid", "boundary", ... (for messages)

    std::vector<dvec> x;             //!< positions [m], double always
    std::vector<rvec> U;             //!< velocity [m/s]
    std::vector<real> rho;           //!< density [kg/m3]
    std::vector<real> p;             //!< pressure [Pa]
    std::vector<real> mass;          //!< mass [kg]
    std::vector<int> patch;          //!< fluidPatch (-1) or boundary patch index
    std::vector<std::int64_t> id;    //!< persistent particle id

    ParticleSet() = default;
    explicit ParticleSet(std::string setName) : name(std::move(setName)) {}

    std::size_t size() const { return x.size(); }
    bool empty() const { return x.empty(); }

    //- Resize every array; new particles are copies of the prototype
    //  (default: zero fields, patch fluidPatch, id 0).
    void resize(std::size_t n, const Particle& prototype = Particle());
    void reserve(std::size_t n);
    void clear();

    void push_back(const dvec& xi, const rvec& Ui, real rhoi, real pi, real massi,
                   int patchi, std::int64_t idi);
    void push_back(const Particle& q);

    //- Particle i by value.
    Particle particle(std::size_t i) const;
    void set(std::size_t i, const Particle& q);

    //- Reorder every array: new[k] = old[order[k]].
    //  order must be a permutation of 0..size()-1 (size and range are checked:
    //  FatalError otherwise). Scratch buffers are kept, so repeated calls do not
    //  reallocate.
    void applyPermutation(const std::vector<int>& order);

    //- True when every array has the same size.
    bool consistent() const;

    //- True when order is a permutation of 0..n-1.
    static bool isPermutation(const std::vector<int>& order, std::size_t n);

private:
    std::vector<dvec> scratchD_;
    std::vector<rvec> scratchR_;
    std::vector<real> scratchS_;
    std::vector<int> scratchI_;
    std::vector<std::int64_t> scratchL_;
};
} // namespace sphFoam
