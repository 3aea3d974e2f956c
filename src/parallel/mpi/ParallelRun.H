// sphFoam -parallel: each MPI rank runs processor<rank>/ of a case that
// decomposePar split (a complete case: system/, constant/ with the
// decomposition, its time folders) through the serial time loop, with a
// ParallelBackend around the CPU back end. Rank 0 logs; the others are quiet.
#pragma once

namespace sphFoam
{
class ArgList;

//- Run the case of args on the MPI ranks (MPI initialised by the caller).
int runParallel(const ArgList& args);
} // namespace sphFoam
