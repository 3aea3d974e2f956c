#include "SectionHydraulics.H"

#include "ks.H"
#include "manning.H"
#include "sectionGeometry.H"
#include "vstar.H"

#include <cmath>

namespace sphFoam
{
double sectionDepth(double A, double B, double m)
{
    if (!(A > 0)) return 0;
    if (!(m > 0)) return A / B;
    // (B + m H) H = A: the positive root, written without cancellation.
    return 2 * A / (B + std::sqrt(B * B + 4 * m * A));
}

void sectionHydraulics(OpenChannelResult& r, const ParticleSet& fluid, const OpenChannelInputs& in)
{
    using namespace openChannel;
    double volume = 0, flux = 0;
    for (std::size_t i = 0; i < fluid.size(); ++i)
    {
        const double V = double(fluid.mass[i]) / double(fluid.rho[i]);
        volume += V;
        flux += V * double(fluid.U[i].x);
    }
    const Section s = Section::trapezoidal(in.width, in.sideSlope);
    CrossSectionResult& c = r.cross;
    c.B = in.width;
    c.sideSlope = in.sideSlope;
    c.A = volume / in.length;
    c.Q = flux / in.length;
    r.H = sectionDepth(c.A, in.width, in.sideSlope);
    c.P = wettedPerimeter(s, r.H);
    r.Rh = c.P > 0 ? c.A / c.P : 0;
    r.V = c.A > 0 ? c.Q / c.A : 0;
    r.q = c.Q / in.width;
    r.vstar = vstar(r.Rh, in.S0, in.g);
    r.n = r.V > 0 ? manningN(r.Rh, in.S0, r.V) : 0;
    r.ks = r.n > 0 ? ksFromNStrickler(r.n, in.g) : 0;
    r.Fr = r.H > 0 ? froude(r.V, hydraulicDepth(s, r.H), in.g) : 0;
}
} // namespace sphFoam
