#include "ParallelBackend.H"

#include "Mpi.H"

#include "error/error.H"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <unordered_map>

namespace sphFoam
{
namespace
{
//- One particle on the wire (plain bytes: every rank runs the same build).
struct WireParticle
{
    double x[3];
    real U[3];
    real rho, p, mass;
    real U0[3], rho0;     //!< Verlet's previous velocity and density (travel with the particle)
    std::int64_t id;
    std::int32_t patch;   //!< fluidPatch or inflowPatch (an inlet's buffer)
};

void pack(const ParticleSet& s, std::size_t i, std::vector<char>& out,
          const ParallelBackend::PreviousMap* previous = nullptr)
{
    WireParticle w;
    for (int a = 0; a < 3; ++a) { w.x[a] = s.x[i][a]; w.U[a] = s.U[i][a]; }
    const auto it = previous ? previous->find(s.id[i]) : ParallelBackend::PreviousMap::const_iterator();
    const bool known = previous && it != previous->end();
    for (int a = 0; a < 3; ++a) w.U0[a] = known ? it->second.first[a] : s.U[i][a];
    w.rho0 = known ? it->second.second : s.rho[i];
    w.rho = s.rho[i];
    w.p = s.p[i];
    w.mass = s.mass[i];
    w.id = s.id[i];
    w.patch = s.patch[i];
    const std::size_t at = out.size();
    out.resize(at + sizeof w);
    std::memcpy(out.data() + at, &w, sizeof w);
}

WireParticle unpack(const std::vector<char>& in, std::size_t k)
{
    WireParticle w;
    std::memcpy(&w, in.data() + k * sizeof w, sizeof w);
    return w;
}

std::size_t wireCount(const std::vector<char>& in) { return in.size() / sizeof(WireParticle); }

void append(ParticleSet& s, const WireParticle& w, int patch)
{
    s.push_back(dvec(w.x[0], w.x[1], w.x[2]), rvec(w.U[0], w.U[1], w.U[2]), w.rho, w.p, w.mass, patch, w.id);
}
} // namespace

ParallelBackend::ParallelBackend(const SceneParameters& scene, const Decomposition& decomposition, const ParticleSet& owned,
                                 const ParticleSet& boundary, BackendFactory localFactory)
    : scene_(scene), decomposition_(decomposition), boundary_(boundary), localFactory_(std::move(localFactory)),
      rank_(mpi::rank()), scratch_("fluid"), verlet_(scene.integrator == "verlet")
{
    if (decomposition_.numberOfSubdomains != mpi::size())
        throw FatalError("sphFoam -parallel: the case is decomposed into " + std::to_string(decomposition_.numberOfSubdomains)
                         + " subdomains but runs on " + std::to_string(mpi::size()) + " ranks (mpirun -np "
                         + std::to_string(decomposition_.numberOfSubdomains) + ")");
    decomposition_.box(rank_, lo_, hi_);
    skin_ = scene.dx;
    W_ = scene.interactionRadius() + skin_;
    // On a restart a processor's particles are those it owned when it wrote:
    // by cuts a rebalance may have moved since, and up to the skin outside
    // its box; migrating first makes the drift bound start from zero truly.
    rebuild(migrate(owned));
}

ParticleSet ParallelBackend::migrate(const ParticleSet& owned)
{
    // Every rank's emigrants to every rank; each keeps its own (and, for
    // Verlet, their previous velocity and density: previous_).
    std::vector<char> leaving;
    ParticleSet staying(owned.name);
    const PreviousMap* previous = verlet_ ? &previous_ : nullptr;
    for (std::size_t i = 0; i < owned.size(); ++i)
    {
        if (decomposition_.owner(owned.x[i]) == rank_)
            staying.push_back(owned.x[i], owned.U[i], owned.rho[i], owned.p[i], owned.mass[i], owned.patch[i],
                              owned.id[i]);
        else
            pack(owned, i, leaving, previous);
    }
    const std::vector<char> all = mpi::allGather(leaving);
    for (std::size_t k = 0; k < wireCount(all); ++k)
    {
        const WireParticle w = unpack(all, k);
        if (decomposition_.owner(dvec(w.x[0], w.x[1], w.x[2])) != rank_) continue;
        append(staying, w, w.patch);
        if (verlet_) previous_[w.id] = {rvec(w.U0[0], w.U0[1], w.U0[2]), w.rho0};
    }
    return staying;
}

void ParallelBackend::capturePrevious()
{
    if (!verlet_ || !local_) return;
    std::vector<rvec> U0;
    std::vector<real> rho0;
    local_->download(scratch_);
    if (!local_->downloadPrevious(U0, rho0)) return;
    previous_.clear();
    for (std::size_t i = 0; i < scratch_.size(); ++i)
        if (scratch_.patch[i] != ParticleSet::ghostPatch) previous_[scratch_.id[i]] = {U0[i], rho0[i]};
}

bool ParallelBackend::applyPrevious()
{
    // Every local particle: the owned ones' from previous_, the ghosts' their
    // current state (a ghost's step is overwritten by the next refresh).
    std::vector<std::int64_t> id(scratch_.size());
    std::vector<rvec> U0(scratch_.size());
    std::vector<real> rho0(scratch_.size());
    for (std::size_t i = 0; i < scratch_.size(); ++i)
    {
        id[i] = scratch_.id[i];
        const auto it = previous_.find(id[i]);
        const bool known = scratch_.patch[i] != ParticleSet::ghostPatch && it != previous_.end();
        U0[i] = known ? it->second.first : scratch_.U[i];
        rho0[i] = known ? it->second.second : scratch_.rho[i];
    }
    return local_->uploadPrevious(id, U0, rho0);
}

bool ParallelBackend::downloadPrevious(std::vector<rvec>& U0, std::vector<real>& rho0)
{
    // In download()'s order: the local back end's without the ghosts.
    std::vector<rvec> u;
    std::vector<real> r;
    local_->download(scratch_);
    if (!local_->downloadPrevious(u, r)) return false;
    U0.clear();
    rho0.clear();
    for (std::size_t i = 0; i < scratch_.size(); ++i)
        if (scratch_.patch[i] != ParticleSet::ghostPatch)
        {
            U0.push_back(u[i]);
            rho0.push_back(r[i]);
        }
    return true;
}

bool ParallelBackend::uploadPrevious(const std::vector<std::int64_t>& id, const std::vector<rvec>& U0,
                                     const std::vector<real>& rho0)
{
    // A restart: this rank's particles as its processor folder has them.
    previous_.clear();
    for (std::size_t k = 0; k < id.size(); ++k) previous_[id[k]] = {U0[k], rho0[k]};
    local_->download(scratch_);
    return applyPrevious();
}

void ParallelBackend::rebalanceIfDrifted(const ParticleSet& owned)
{
    const int a = decomposition_.cutAxis();
    if (decomposition_.rebalance <= 0 || a < 0) return;
    const double largest = mpi::allReduceMax(double(owned.size()));
    const double mean = double(mpi::allReduceSum(owned.size())) / mpi::size();
    if (largest <= (1 + decomposition_.rebalance) * mean) return;
    // Every rank the same coordinates in the same order: the same new cuts.
    std::vector<char> mine(owned.size() * sizeof(double));
    for (std::size_t i = 0; i < owned.size(); ++i)
    {
        const double c = owned.x[i][a];
        std::memcpy(mine.data() + i * sizeof(double), &c, sizeof(double));
    }
    const std::vector<char> all = mpi::allGather(mine);
    std::vector<double> coordinates(all.size() / sizeof(double));
    if (!coordinates.empty()) std::memcpy(coordinates.data(), all.data(), coordinates.size() * sizeof(double));
    decomposition_.balanceAlong(std::move(coordinates));
    decomposition_.box(rank_, lo_, hi_);
    ++rebalances_;
    if (rank_ == 0)
    {
        std::cout << "Parallel: rebalanced at step " << steps_ << " (the largest rank held " << std::setprecision(3)
                  << 100 * (largest / mean - 1) << " % more fluid than the mean): " << "xyz"[a] << "Cuts (";
        for (std::size_t i = 0; i < decomposition_.cuts[a].size(); ++i)
            std::cout << (i ? " " : "") << std::setprecision(8) << decomposition_.cuts[a][i];
        std::cout << ")" << std::setprecision(6) << std::endl;
    }
}

ParallelBackend::~ParallelBackend()
{
    std::cout << "Parallel: halo rebuilt " << rebuilds_ << " times in " << steps_ << " steps (skin " << skin_ << " m), "
              << "rebalanced " << rebalances_ << " times" << std::endl;
}

std::string ParallelBackend::name() const
{
    return "parallel(" + std::to_string(mpi::size()) + " ranks)<" + local_->name() + ">";
}

bool ParallelBackend::inHalo(const dvec& x) const
{
    for (int a = 0; a < 3; ++a)
    {
        double gap = x[a] < lo_[a] ? lo_[a] - x[a] : (x[a] > hi_[a] ? x[a] - hi_[a] : 0.0);
        if (scene_.periodic[a] && gap > 0)
        {
            // The nearest image of x across the seam.
            const double L = scene_.upper[a] - scene_.lower[a];
            const double xi = x[a] < lo_[a] ? x[a] + L : x[a] - L;
            const double g2 = xi < lo_[a] ? lo_[a] - xi : (xi > hi_[a] ? xi - hi_[a] : 0.0);
            gap = std::min(gap, g2);
        }
        if (gap >= W_) return false;
    }
    return true;
}

bool ParallelBackend::onBorder(const dvec& x) const
{
    for (int a = 0; a < 3; ++a)
    {
        // One box along a: no other rank there (periodic images of its own
        // particles are the local back end's business).
        if (decomposition_.n[a] == 1) continue;
        const bool lowerShared = lo_[a] > scene_.lower[a] || scene_.periodic[a];
        const bool upperShared = hi_[a] < scene_.upper[a] || scene_.periodic[a];
        if ((lowerShared && x[a] - lo_[a] < W_) || (upperShared && hi_[a] - x[a] < W_)) return true;
    }
    return false;
}

void ParallelBackend::rebuild(const ParticleSet& owned)
{
    nOwned_ = owned.size();
    // The border particles of every rank, gathered in rank order.
    std::vector<char> mine;
    std::vector<std::int64_t> borderIds;
    for (std::size_t i = 0; i < owned.size(); ++i)
        if (onBorder(owned.x[i]))
        {
            pack(owned, i, mine);
            borderIds.push_back(owned.id[i]);
        }
    std::vector<int> counts;
    const std::vector<char> all = mpi::allGather(mine, &counts);
    std::size_t myBegin = 0;
    for (int r = 0; r < rank_; ++r) myBegin += std::size_t(counts[std::size_t(r)]) / sizeof(WireParticle);
    const std::size_t myEnd = myBegin + borderIds.size();

    ParticleSet local = owned;   // fluid and buffer particles keep their patch; ghosts get ghostPatch
    ghostSource_.clear();
    std::vector<std::int64_t> ghostIds;
    for (std::size_t k = 0; k < wireCount(all); ++k)
    {
        if (k >= myBegin && k < myEnd) continue;
        const WireParticle w = unpack(all, k);
        if (!inHalo(dvec(w.x[0], w.x[1], w.x[2]))) continue;
        append(local, w, ParticleSet::ghostPatch);
        ghostSource_.push_back(int(k));
        ghostIds.push_back(w.id);
    }
    local_ = localFactory_(scene_, local, boundary_);

    // Where the local back end keeps them (it sorts by cell on construction).
    local_->download(scratch_);
    if (verlet_) applyPrevious();
    std::unordered_map<std::int64_t, int> where;
    where.reserve(scratch_.size());
    for (std::size_t i = 0; i < scratch_.size(); ++i) where[scratch_.id[i]] = int(i);
    borderLocal_.clear();
    for (const auto id : borderIds) borderLocal_.push_back(where.at(id));
    ghostLocal_.clear();
    for (const auto id : ghostIds) ghostLocal_.push_back(where.at(id));
    ghostsFresh_ = true;
}

void ParallelBackend::refreshGhosts()
{
    local_->download(scratch_);
    std::vector<char> mine;
    for (const int i : borderLocal_) pack(scratch_, std::size_t(i), mine);
    const std::vector<char> all = mpi::allGather(mine);
    for (std::size_t g = 0; g < ghostLocal_.size(); ++g)
    {
        const WireParticle w = unpack(all, std::size_t(ghostSource_[g]));
        const std::size_t i = std::size_t(ghostLocal_[g]);
        scratch_.x[i] = dvec(w.x[0], w.x[1], w.x[2]);
        scratch_.U[i] = rvec(w.U[0], w.U[1], w.U[2]);
        scratch_.rho[i] = w.rho;
    }
    local_->upload(scratch_);
}

StepLimits ParallelBackend::evaluate()
{
    if (!ghostsFresh_) refreshGhosts();
    ghostsFresh_ = false;
    StepLimits l = local_->evaluate();
    l.maxAcc = mpi::allReduceMax(l.maxAcc);
    l.maxMu = mpi::allReduceMax(l.maxMu);
    l.maxSpeed = mpi::allReduceMax(l.maxSpeed);
    l.pairs = mpi::allReduceSum(l.pairs);
    if (firstOfStep_) last_ = l;
    firstOfStep_ = false;
    return l;
}

void ParallelBackend::download(ParticleSet& out)
{
    local_->download(scratch_);
    out = ParticleSet(scratch_.name);
    for (std::size_t i = 0; i < scratch_.size(); ++i)
        if (scratch_.patch[i] != ParticleSet::ghostPatch)
            out.push_back(scratch_.x[i], scratch_.U[i], scratch_.rho[i], scratch_.p[i], scratch_.mass[i],
                          scratch_.patch[i], scratch_.id[i]);
}

std::size_t ParallelBackend::countOutside() const
{
    ParticleSet s;
    local_->download(s);
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
        if (s.patch[i] == ParticleSet::ghostPatch) continue;
        for (int a = 0; a < 3; ++a)
            if (!scene_.periodic[a] && (s.x[i][a] < scene_.lower[a] || s.x[i][a] > scene_.upper[a])) { ++n; break; }
    }
    return n;
}

bool ParallelBackend::replaceFluid(const ParticleSet& owned)
{
    // Collective (every rank at the same step: OpenBoundaryBackend decides
    // from the global limits). The new particles may lie in another box.
    drift_ = 0;
    ++rebuilds_;
    capturePrevious();
    rebuild(migrate(owned));
    return true;
}

void ParallelBackend::beginStep()
{
    // The step just done moved every particle by at most (|v| + |a| dt) dt with
    // the global maxima of its start; twice that, and the rates' growth within
    // a step is covered too.
    drift_ += 2 * (last_.maxSpeed + last_.maxAcc * lastDt_) * lastDt_;
    firstOfStep_ = true;
    ++steps_;
    // The coming step: within the skin if it stays like the last one.
    if (2 * (drift_ + 2 * (last_.maxSpeed + last_.maxAcc * lastDt_) * lastDt_) < skin_) return;
    drift_ = 0;
    ++rebuilds_;
    ParticleSet owned;
    download(owned);
    capturePrevious();
    rebalanceIfDrifted(owned);
    rebuild(migrate(owned));
}
} // namespace sphFoam
