// The per-particle flags of the CUDA back end, carried in the id array (int64)
// instead of an array of their own:
//   ghost (ParticleSet::ghostPatch, parallel runs)   -(id + 1): negative
//   inlet buffer (ParticleSet::inflowPatch)          id + 2^62: at least inflowIdBit
// Persistent ids are far below 2^62, so both decode exactly.
#pragma once

#include "ParticleSet.H"

#include <cstdint>

namespace sphFoam
{
constexpr std::int64_t inflowIdBit = std::int64_t(1) << 62;

inline std::int64_t encodeId(std::int64_t id, int patch)
{
    if (patch == ParticleSet::ghostPatch) return -id - 1;
    if (patch == ParticleSet::inflowPatch) return id | inflowIdBit;
    return id;
}

inline void decodeId(std::int64_t& id, int& patch)
{
    if (id < 0) { id = -id - 1; patch = ParticleSet::ghostPatch; }
    else if (id >= inflowIdBit) { id &= ~inflowIdBit; patch = ParticleSet::inflowPatch; }
    else patch = ParticleSet::fluidPatch;
}
} // namespace sphFoam
