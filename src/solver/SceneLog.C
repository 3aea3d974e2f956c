#include "SceneLog.H"

#include "Backend.H"
#include "Integrator.H"

#include "case/InletBuffer.H"
#include "case/SceneParameters.H"

#include <omp.h>
#include <iostream>

namespace sphFoam
{
void printScene(const SceneParameters& s, const Backend& b, const Integrator& integ, std::size_t nFluid,
                std::size_t nBoundary)
{
    std::cout << "Scene\n"
              << "    dimension " << s.dimension << ", dx " << s.dx << " m, dxc " << s.dxc << " m, h " << s.h()
              << " m (hdx " << s.hdx << ")\n"
              << "    fluid particles " << nFluid << ", boundary particles " << nBoundary << "\n"
              << "    kernel " << s.kernel << " (support " << s.support() << " m), integrator " << integ.name()
              << " (" << integ.evaluationsPerStep() << " force evaluations a step"
              << (s.integrator == "verlet" ? ", an Euler step every " + std::to_string(s.verletEulerInterval) : std::string())
              << "), CFL " << s.CFL << "\n"
              << "    viscosity " << s.viscosity << " ";
    s.describeViscosity(std::cout);
    std::cout << ", density diffusion " << s.densityDiffusion;
    if (s.densityDiffusion != "none") std::cout << " delta " << s.delta;
    if (s.relaxDuration > 0)
        std::cout << "\n    damped start: velocities relax over " << s.relaxTimeScale << " s until t = " << s.relaxDuration << " s";
    std::cout << "\n    rho0 " << s.rho0 << " cs " << s.cs << " gamma " << s.gamma << ", g (" << s.g.x << " "
              << s.g.y << " " << s.g.z << ")\n    periodic";
    const char* axes = "xyz";
    bool any = false;
    for (int a = 0; a < 3; ++a) if (s.periodic[a]) { std::cout << " " << axes[a]; any = true; }
    if (!any) std::cout << " none";
    std::cout << "\n";
    if (s.hasInlet)
    {
        std::cout << "    inlet at x = " << s.inlet.x << " m: ";
        if (s.inlet.logLaw)
            std::cout << "log law a " << s.inlet.profile.a << " m/s, b " << s.inlet.profile.b << " m/s, ks "
                      << s.inlet.profile.ks << " m";
        else
            std::cout << s.inlet.velocity << " m/s";
        std::cout << ", layers z " << s.inlet.zMin << " to " << s.inlet.zMax << " m (q = " << inflowRate(s)
                  << " m^2/s), a buffer of " << bufferColumnsFor(s)
                  << " columns upstream (counted in the fluid above)\n";
    }
    if (s.hasOutlet) std::cout << "    outlet at x = " << s.outlet.x << " m: the fluid past it leaves\n";
    for (const auto& p : s.patches)
    {
        std::cout << "    patch " << p.name << ": " << p.type << " d0 " << p.d0 << " p1 " << p.p1 << " p2 " << p.p2
                  << " r0 " << p.r0;
        if (p.friction)
            std::cout << ", Boundary Friction Force C_rough " << p.Crough << " (within "
                      << (p.frictionRange == "kernel" ? "the kernel support" : "r0") << ")";
        std::cout << "\n";
    }
    std::cout << "    instantiation " << b.name() << ", precision " << realName();
    if (!b.pairLoop().empty()) std::cout << ", pair loop " << b.pairLoop();
    std::cout << std::endl;
}
} // namespace sphFoam
