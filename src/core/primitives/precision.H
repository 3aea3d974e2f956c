// Precision and the host/device marker shared by every physics term.
//
// `real` is the computation precision: float by default, double for reference
// builds (CMake option SPHFOAM_DOUBLE). Positions are always stored in double
// (see particles/), so a particle stays resolved to 1e-6 dx anywhere in a 2 km
// channel whatever `real` is; pair distances are formed in double and then
// rounded to `real`.
#pragma once

#if defined(__CUDACC__)
#define SPH_HD __host__ __device__ inline
#else
#define SPH_HD inline
#endif

namespace sphFoam
{
#ifdef SPHFOAM_DOUBLE
using real = double;
#else
using real = float;
#endif

//- Name of the computation precision, for the log.
inline const char* realName()
{
    return sizeof(real) == sizeof(double) ? "double" : "float";
}
} // namespace sphFoam
