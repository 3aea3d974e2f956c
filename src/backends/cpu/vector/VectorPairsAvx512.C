// The vector pair loop (VectorPairLoop.H) for avx512 (CMake compiles this file
// with -march=x86-64-v4), registered by pair type for VectorPairs.H.
#define SPHFOAM_VECTOR_NAMESPACE avx512
#include "VectorPairLoop.H"
#include "VectorPairRegistry.H"

namespace sphFoam::detail
{
__attribute__((flatten)) void registerAvx512(void* table, void (*add)(void*, std::type_index, AnyVectorPairs))
{
    avx512::registerCompiled(table, add, cpuOptions::Compiled{});
}
} // namespace sphFoam::detail
