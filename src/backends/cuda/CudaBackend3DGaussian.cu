#include "CudaBackendDispatch.cuh"

namespace sphFoam::detail
{
std::unique_ptr<Backend> makeCuda3DGaussian(const SceneParameters& s, const BoundaryFrictionForce* friction,
                                           const ParticleSet& f, const ParticleSet& b)
{
    return makeCudaWithKernel<3, GaussianKernel<3>>(s, friction, f, b);
}
} // namespace sphFoam::detail
