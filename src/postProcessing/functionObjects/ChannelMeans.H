// Whole-domain means of a streamwise-periodic channel (flow along x, bed z = 0):
//   depth     H = sum_i V_i / (L B)          (V_i = m_i / rho_i; B = 1 in 2-D)
//   discharge q = sum_i V_i u_x,i / (L B)    per unit width (m^2/s)
//   velocity  V = q / H
// The volume average is robust: no free-surface detection is needed in a
// periodic channel, whose depth is fixed by the particles placed.
#pragma once

#include "ParticleSet.H"

namespace sphFoam
{
struct ChannelMeans
{
    double H = 0, q = 0, V = 0;
};

//- length L of the period along x, width B along y (1 in 2-D).
ChannelMeans channelMeans(const ParticleSet& fluid, double length, double width);
} // namespace sphFoam
