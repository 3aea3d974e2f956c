// Verlet's previous velocity and density as a restart gives them (by particle
// id: the time folder's Uprev and rhoPrev, in its own order) put into a back
// end's particle order. Both back ends' uploadPrevious use it.
#pragma once

#include "error/error.H"
#include "primitives/Vec3.H"

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace sphFoam
{
//- U0, rho0 given for the particles id[k]; the result for the back end's
//  particles order[i] (plain ids). FatalError naming who where a particle of
//  the back end has no previous state.
inline void previousStateInOrder(const std::vector<std::int64_t>& order, const std::vector<std::int64_t>& id,
                                 const std::vector<rvec>& U0, const std::vector<real>& rho0, std::vector<rvec>& U0Out,
                                 std::vector<real>& rho0Out, const std::string& who)
{
    std::unordered_map<std::int64_t, std::size_t> where;
    where.reserve(id.size());
    for (std::size_t k = 0; k < id.size(); ++k) where[id[k]] = k;
    U0Out.resize(order.size());
    rho0Out.resize(order.size());
    for (std::size_t i = 0; i < order.size(); ++i)
    {
        const auto it = where.find(order[i]);
        if (it == where.end())
            throw FatalError(who + "::uploadPrevious: no previous state for fluid particle " + std::to_string(order[i]));
        U0Out[i] = U0[it->second];
        rho0Out[i] = rho0[it->second];
    }
}
} // namespace sphFoam
