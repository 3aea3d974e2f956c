// CUDA runtime errors as FatalError (file, line, the call and the runtime's words).
#pragma once

#include "error/error.H"

#include <cuda_runtime.h>

#include <string>

namespace sphFoam
{
inline void cudaCheck(cudaError_t e, const char* what, const char* file, int line)
{
    if (e != cudaSuccess)
        throw FatalError(std::string("CUDA error at ") + file + ":" + std::to_string(line) + " in " + what + ": "
                         + cudaGetErrorName(e) + " (" + cudaGetErrorString(e) + ")");
}
} // namespace sphFoam

#define SPH_CUDA(call) ::sphFoam::cudaCheck((call), #call, __FILE__, __LINE__)
//- After a kernel launch: launch errors now (execution errors surface at the next synchronising call).
#define SPH_CUDA_LAUNCHED(name) ::sphFoam::cudaCheck(cudaGetLastError(), name, __FILE__, __LINE__)
