// A run to 2T against a run to T restarted to 2T, byte for byte: what every
// restart test asks (the integrators' state, the inlet's schedule and buffer,
// the time record all travel through the time folder).
#pragma once

#include "CaseRunner.H"

#include <functional>
#include <string>

namespace sphFoam::test
{
//- Two copies of a tutorial (prepare: the case edits, for both; then
//  blockParticles): one run to twoT, one to T then restarted to twoT, sphFoam
//  with sphFoamArgs (e.g. "-backend cuda"). Their fluid fields and time record
//  at twoT must be the same bytes. OMP_NUM_THREADS as the caller set it.
void expectRestartBitForBit(const std::string& tutorial, const std::string& name, const std::string& T,
                            const std::string& twoT, const std::function<void(const CaseRunner&)>& prepare,
                            const std::string& sphFoamArgs = "");
} // namespace sphFoam::test
