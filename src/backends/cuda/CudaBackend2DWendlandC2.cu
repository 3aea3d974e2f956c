#include "CudaBackendDispatch.cuh"

namespace sphFoam::detail
{
std::unique_ptr<Backend> makeCuda2DWendlandC2(const SceneParameters& s, const BoundaryFrictionForce* friction,
                                           const ParticleSet& f, const ParticleSet& b)
{
    return makeCudaWithKernel<2, WendlandC2Kernel<2>>(s, friction, f, b);
}
} // namespace sphFoam::detail
