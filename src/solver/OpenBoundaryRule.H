// What the inlet and outlet do to one fluid particle at a rebuild (see
// OpenBoundaryBackend.H), written once for the host's exchange and a back
// end's own (CudaBackend does it on the device, without a copy of the fluid
// to the host and back):
//   a buffer particle past the inlet plane: 2 out (a new buffer particle
//     shift upstream with id + idStep, first; then itself as fluid)
//   a fluid particle past the outlet plane: 0 out (it leaves)
//   any other: 1 out (itself)
#pragma once

#include "core/primitives/precision.H"

#include <cstdint>

namespace sphFoam
{
struct OpenBoundaryRule
{
    double inletX = 0;          //!< the inlet plane (x)
    double shift = 0;           //!< nb dx: where a crossing buffer particle's successor starts
    std::int64_t idStep = 0;    //!< the buffer's size: a lattice line's next id
    bool hasInlet = false, hasOutlet = false;
    double outletX = 0;         //!< the outlet plane (x)

    //- Particles this one becomes (0, 1 or 2; see above).
    SPH_HD int outputs(double x, bool inflow) const
    {
        if (inflow) return hasInlet && x >= inletX ? 2 : 1;
        return hasOutlet && x > outletX ? 0 : 1;
    }
};
} // namespace sphFoam
