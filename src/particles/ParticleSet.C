#include "ParticleSet.H"

#include <string>

namespace sphFoam
{
namespace
{
// new[k] = old[order[k]], through a scratch buffer that keeps its capacity.
template<class T>
void gather(std::vector<T>& a, std::vector<T>& scratch, const std::vector<int>& order)
{
    const long n = long(order.size());
    scratch.resize(order.size());
    const T* src = a.data();
    T* dst = scratch.data();
    const int* o = order.data();
#pragma omp parallel for schedule(static) if (n > 200000)
    for (long k = 0; k < n; ++k)
    {
        dst[k] = src[o[k]];
    }
    a.swap(scratch);
}
} // namespace

void ParticleSet::resize(std::size_t n, const Particle& q)
{
    x.resize(n, q.x);
    U.resize(n, q.U);
    rho.resize(n, q.rho);
    p.resize(n, q.p);
    mass.resize(n, q.mass);
    patch.resize(n, q.patch);
    id.resize(n, q.id);
}

void ParticleSet::reserve(std::size_t n)
{
    x.reserve(n);
    U.reserve(n);
    rho.reserve(n);
    p.reserve(n);
    mass.reserve(n);
    patch.reserve(n);
    id.reserve(n);
}

void ParticleSet::clear()
{
    x.clear();
    U.clear();
    rho.clear();
    p.clear();
    mass.clear();
    patch.clear();
    id.clear();
}

void ParticleSet::push_back(const dvec& xi, const rvec& Ui, real rhoi, real pi, real massi,
                            int patchi, std::int64_t idi)
{
    x.push_back(xi);
    U.push_back(Ui);
    rho.push_back(rhoi);
    p.push_back(pi);
    mass.push_back(massi);
    patch.push_back(patchi);
    id.push_back(idi);
}

void ParticleSet::push_back(const Particle& q)
{
    push_back(q.x, q.U, q.rho, q.p, q.mass, q.patch, q.id);
}

Particle ParticleSet::particle(std::size_t i) const
{
    Particle q;
    q.x = x[i];
    q.U = U[i];
    q.rho = rho[i];
    q.p = p[i];
    q.mass = mass[i];
    q.patch = patch[i];
    q.id = id[i];
    return q;
}

void ParticleSet::set(std::size_t i, const Particle& q)
{
    x[i] = q.x;
    U[i] = q.U;
    rho[i] = q.rho;
    p[i] = q.p;
    mass[i] = q.mass;
    patch[i] = q.patch;
    id[i] = q.id;
}

bool ParticleSet::consistent() const
{
    const std::size_t n = x.size();
    return U.size() == n && rho.size() == n && p.size() == n && mass.size() == n
        && patch.size() == n && id.size() == n;
}

bool ParticleSet::isPermutation(const std::vector<int>& order, std::size_t n)
{
    if (order.size() != n)
    {
        return false;
    }
    std::vector<char> seen(n, 0);
    for (const int k : order)
    {
        if (k < 0 || std::size_t(k) >= n || seen[k])
        {
            return false;
        }
        seen[k] = 1;
    }
    return true;
}

void ParticleSet::applyPermutation(const std::vector<int>& order)
{
    const std::string who = name.empty() ? std::string("particle set") : "particle set '" + name + "'";
    if (!consistent())
    {
        throw FatalError("ParticleSet::applyPermutation: the arrays of " + who
                         + " have different sizes");
    }
    if (order.size() != size())
    {
        throw FatalError("ParticleSet::applyPermutation: order has " + std::to_string(order.size())
                         + " entries but " + who + " has " + std::to_string(size()) + " particles");
    }
    const int n = int(order.size());
    for (const int k : order)
    {
        if (k < 0 || k >= n)
        {
            throw FatalError("ParticleSet::applyPermutation: index " + std::to_string(k)
                             + " out of range 0.." + std::to_string(n - 1) + " for " + who);
        }
    }

    gather(x, scratchD_, order);
    gather(U, scratchR_, order);
    gather(rho, scratchS_, order);
    gather(p, scratchS_, order);
    gather(mass, scratchS_, order);
    gather(patch, scratchI_, order);
    gather(id, scratchL_, order);
}
} // namespace sphFoam
