// The vector pair loop (VectorPairLoop.H) for avx2 (CMake compiles this file
// with -march=x86-64-v3), registered by pair type for VectorPairs.H.
#define SPHFOAM_VECTOR_NAMESPACE avx2
#include "VectorPairLoop.H"
#include "VectorPairRegistry.H"

namespace sphFoam::detail
{
__attribute__((flatten)) void registerAvx2(void* table, void (*add)(void*, std::type_index, AnyVectorPairs))
{
    avx2::registerCompiled(table, add, cpuOptions::Compiled{});
}
} // namespace sphFoam::detail
