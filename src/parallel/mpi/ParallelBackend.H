// A rank's share of a parallel run: a local back end (the CPU one) holding the
// fluid particles this rank owns (Decomposition::owner) plus ghosts, copies of
// the other ranks' particles within the halo width W of this rank's box, which
// take part as neighbours only (ParticleSet::ghostPatch: their own rates and
// limits are not used). The local back end works in the global domain's cell
// grid, periodic images included, so a ghost needs no shift across a seam.
//
// Rebuild (beginStep, when due): the owned particles that left the box migrate
// to their new owners, the border particles (within W of a face shared with
// another box) are gathered by every rank, each keeps those within W of its
// box as ghosts, and the local back end is rebuilt from owned + ghosts. Before
// every later force evaluation the ghosts' x, U, rho are refreshed from their
// owners, in the same order. The step limits are reduced over the ranks, so
// every rank takes the same dt.
//
// W = interaction radius R + a skin of dx. Between rebuilds an owned particle
// may drift out of its box and a particle beyond the halo in, each by at most
// d, the displacement bound summed over the steps since the rebuild,
// (max|v| + max|a| dt) dt a step: every neighbour of an owned particle stays a
// ghost while 2 d < skin. The rebuild comes when the next step could break
// that (every ~50 steps in the channel), not every step.
//
// Rebalance: at a rebuild, when the largest rank holds more than
// Decomposition::rebalance (default 0.1 for method balanced) above the mean
// fluid count, every rank gathers all positions along the cut axis and cuts
// it again at equal counts (the same cuts everywhere), then the migration
// moves the particles. The new cuts live in memory only; a restart migrates
// its particles to the written cuts first, then rebalances again if needed.
//
// Exchanges are all-gathers: simple and exact for a few ranks (the CPU runs
// here); a neighbour-to-neighbour exchange is the next step for many ranks.
// Verlet is refused (its previous velocity does not migrate yet).
#pragma once

#include "Decomposition.H"

#include "ParticleSet.H"
#include "solver/BackendDecorator.H"
#include "case/SceneParameters.H"
#include "solver/BackendFactory.H"

#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

namespace sphFoam
{
class ParallelBackend final : public BackendDecorator
{
public:
    ParallelBackend(const SceneParameters& scene, const Decomposition& decomposition, const ParticleSet& owned,
                    const ParticleSet& boundary, BackendFactory localFactory);
    //- Logs how often the halo was rebuilt.
    ~ParallelBackend() override;

    std::string name() const override;
    //- Refreshes the ghosts first, reduces the limits over the ranks.
    StepLimits evaluate() override;
    //- Through evaluate() (the ghosts and the global pair count; Backend's form).
    void evaluateRates() override { Backend::evaluateRates(); }
    unsigned long long takeUnreportedPairs() override { return Backend::takeUnreportedPairs(); }
    //- Not offered: download() gives the owned particles only.
    void upload(const ParticleSet& fluid) override { Backend::upload(fluid); }
    //- Nothing: the local back end is rebuilt (and so sorted by cell) every step.
    void reorder() override {}
    //- The owned particles only.
    void download(ParticleSet& fluid) override;
    //- Owned particles outside the domain, on this rank (no communication: the
    //  time loop asks at wall-clock intervals, which differ between ranks).
    std::size_t countOutside() const override;
    //- When the drift bound nears the skin: migrate, gather the ghosts, rebuild
    //  the local back end.
    void beginStep() override;
    //- Migrate the given owned particles and rebuild the halo (collective).
    bool replaceFluid(const ParticleSet& owned) override;
    bool downloadPrevious(std::vector<rvec>& U0, std::vector<real>& rho0) override;
    bool uploadPrevious(const std::vector<std::int64_t>& id, const std::vector<rvec>& U0,
                        const std::vector<real>& rho0) override;

    //- Verlet's previous velocity and density by particle id.
    using PreviousMap = std::unordered_map<std::int64_t, std::pair<rvec, real>>;
    long rebuilds() const { return rebuilds_; }

    std::size_t ownedCount() const { return nOwned_; }
    std::size_t ghostCount() const { return ghostLocal_.size(); }

private:
    void rebuild(const ParticleSet& owned);
    //- The particles this rank owns after every rank's emigrants have moved (collective).
    ParticleSet migrate(const ParticleSet& owned);
    //- Verlet: the owned particles' previous state from the local back end
    //  into previous_ (before a rebuild), and from previous_ into the new one.
    void capturePrevious();
    bool applyPrevious();
    //- Where the decomposition allows it (one cut axis, rebalance > 0) and the
    //  largest rank's count exceeds the mean by more than that fraction: new
    //  cuts at equal counts, before the migration (collective).
    void rebalanceIfDrifted(const ParticleSet& owned);
    void refreshGhosts();
    //- Does x lie within W of this rank's box (periodic axes by their nearest image)?
    bool inHalo(const dvec& x) const;
    //- Is owned x within W of a face this box shares with another box?
    bool onBorder(const dvec& x) const;

    SceneParameters scene_;
    Decomposition decomposition_;
    ParticleSet boundary_;
    BackendFactory localFactory_;
    int rank_ = 0;
    dvec lo_, hi_;
    double W_ = 0, skin_ = 0;
    double drift_ = 0;     //!< bound of any particle's displacement since the last rebuild
    StepLimits last_;      //!< of the last step's first evaluation (global)
    bool firstOfStep_ = true;
    long rebuilds_ = 0, steps_ = 0, rebalances_ = 0;

    std::size_t nOwned_ = 0;
    std::vector<int> borderLocal_;   //!< local indices of this rank's border particles, in the gathered order
    std::vector<int> ghostLocal_;    //!< local indices of the ghosts
    std::vector<int> ghostSource_;   //!< their positions in the gathered border list
    bool ghostsFresh_ = false;       //!< the ghosts are current (right after a rebuild)
    ParticleSet scratch_;
    bool verlet_ = false;            //!< the integrator keeps the previous step's state
    PreviousMap previous_;
};
} // namespace sphFoam
