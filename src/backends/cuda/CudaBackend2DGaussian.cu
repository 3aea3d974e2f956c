#include "CudaBackendDispatch.cuh"

namespace sphFoam::detail
{
std::unique_ptr<Backend> makeCuda2DGaussian(const SceneParameters& s, const BoundaryFrictionForce* friction,
                                           const ParticleSet& f, const ParticleSet& b)
{
    return makeCudaWithKernel<2, GaussianKernel<2>>(s, friction, f, b);
}
} // namespace sphFoam::detail
