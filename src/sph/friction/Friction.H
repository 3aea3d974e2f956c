// Wall friction slot of the fluid-boundary interaction.
//
// The Boundary Friction Force method (physics.md Eq. 9, the open-channel issue)
// fills this slot: a fluid particle within r0 of a friction patch's boundary
// particle gets a_f = -(C_rough/dx) |v| v. Until then the only model is
// NoFriction, whose `enabled = false` removes the bookkeeping from the loop.
#pragma once

#include "primitives/Vec3.H"

namespace sphFoam
{
struct NoFriction
{
    static constexpr bool enabled = false;
    static constexpr const char* name = "none";
};
} // namespace sphFoam
