#include "ChannelMeans.H"

namespace sphFoam
{
ChannelMeans channelMeans(const ParticleSet& fluid, double length, double width)
{
    double volume = 0, flux = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        const double V = double(fluid.mass[i]) / double(fluid.rho[i]);
        volume += V;
        flux += V * double(fluid.U[i].x);
    }
    ChannelMeans m;
    m.H = volume / (length * width);
    m.q = flux / (length * width);
    m.V = m.H > 0 ? m.q / m.H : 0;
    return m;
}
} // namespace sphFoam
