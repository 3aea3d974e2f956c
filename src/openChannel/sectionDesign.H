// The 3-D sections' part of the design (doc/physics.md §4.9, §6.2): the
// section's inputs checked, its normal depth with the Horton–Einstein composite
// n, the bed's and walls' friction chains and the check that the particles
// across the width resolve the walls' friction layers. Used by designChannel.
#pragma once

#include "ChannelDesign.H"

namespace sphFoam
{
namespace openChannel
{
//- The section designed: wide with a width is rectangular.
SectionShape effectiveSection(const DesignInputs& in);
Section sectionOf(const DesignInputs& in);

//- DesignError for a section's bad input: width missing or not positive for a
//  3-D section, width given to a wide one, sideSlope negative or given to
//  another section than trapezoidal, Q to a wide section, both Q and q or
//  neither, walls' roughness given twice or to a wide section, logLaw with ks.
void checkSectionInputs(const DesignInputs& in);

//- Step 1 for a 3-D section: Q, q, each part's n and ks, n_c (Eq. H6), H, R_h,
//  A, P, top width, V = Q/A, v*, Fr = V/sqrt(g A/T), the parts' R_i and shares.
void sectionHydraulics(const DesignInputs& in, ChannelDesign& d);

//- Step 4 for a 3-D section, after the discretisation: C_rough of the bed and of
//  the walls (Eq. 25 with the part's R_i for the depth); Crough is the bed's.
void sectionFriction(const DesignInputs& in, ChannelDesign& d);

//- The walls' friction layers against the width: DesignError where no fluid is
//  left between them, a warning where less than two kernel supports are.
void checkWallResolution(const DesignInputs& in, ChannelDesign& d);
} // namespace openChannel
} // namespace sphFoam
