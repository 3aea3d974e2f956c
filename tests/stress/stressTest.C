// Stability stress tests (label stress): every case must run to its end time
// (exit 0: no run-time guard tripped), keep every particle inside the domain
// and keep its kinetic energy bounded: the still tanks' fastest particle stays
// below a few cm/s, a channel's mean speed within 25 % of its design's and its
// fastest particle below three times that. The still tank starts at uniform
// density (zero pressure), so it must also find rho0 g (H - z) (a solver that
// never moves a particle fails it). Durations are the times scaled by
// SPHFOAM_STRESS_SCALE (default 0.01, the short form CI runs; tests/stress/run
// sets 1). One "[ stress ]" line a case: simulated time, wall time, particles
// outside the domain, speeds, pressure error (tank), exit code and guard message.
// (No check for non-finite fields: every write passes the run-time guards
// first, so a non-finite state shows as exit 2, which fails here.)
#include "../validation/CaseRunner.H"

#include "dictionary/Dictionary.H"
#include "timeFolders/TimeFolderReader.H"
#include "timeFolders/TimeName.H"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

using namespace sphFoam;

namespace
{
double scale()
{
    const char* s = std::getenv("SPHFOAM_STRESS_SCALE");
    return s ? std::atof(s) : 0.01;
}

std::string guardLine(const test::CaseRunner& c)
{
    std::ifstream in(c.dir() / "log.sphFoam");
    std::string line, last;
    while (std::getline(in, line))
        if (line.find("guard") != std::string::npos || line.find("Guard") != std::string::npos) last = line;
    return last;
}

struct Outcome
{
    int exit = -1;
    std::size_t outside = 0, particles = 0;
    double pressureRms = -1;   //!< fraction of rho0 g H (tank only)
    double t = 0, endTime = 0, wall = 0;
    double meanSpeed = 0, maxSpeed = 0;   //!< over the fluid at the last time (m/s)
    double meanU = 0;                      //!< mean streamwise velocity (m/s)
};

//- Run a prepared case to endTime; read the last time written.
Outcome runCase(const test::CaseRunner& c, double endTime, const dvec& lo, const dvec& hi, bool tank = false,
                double dx = 0)
{
    Outcome o;
    c.setEntry("system/controlDict", "endTime", std::to_string(endTime));
    c.setEntry("system/controlDict", "writeInterval", std::to_string(endTime / 2));
    EXPECT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    const auto t0 = std::chrono::steady_clock::now();
    o.exit = c.run("sphFoam");
    o.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto times = io::listTimeFolders(c.dir());
    if (times.empty()) return o;
    o.t = times.back().value;
    o.endTime = endTime;
    const io::FieldSet f = io::readCloud(c.dir(), times.back().name, "fluid");
    o.particles = f.positions.size();
    const auto& p = f.scalars.at("p");
    const auto& rho = f.scalars.at("rho");
    double zTop = -1e300;
    for (std::size_t i = 0; i < f.positions.size(); ++i)
    {
        const dvec& x = f.positions[i];
        const dvec& U = f.vectors.at("U")[i];
        const double speed = std::sqrt(U.x * U.x + U.y * U.y + U.z * U.z);
        o.meanSpeed += speed / double(f.positions.size());
        o.meanU += U.x / double(f.positions.size());
        o.maxSpeed = std::max(o.maxSpeed, speed);
        (void)rho;
        if (x.x < lo.x || x.x > hi.x || x.z < lo.z || x.z > hi.z) ++o.outside;
        zTop = std::max(zTop, x.z);
    }
    if (tank)
    {
        const double rho0 = 1000, g = 9.81, H = zTop + 0.5 * dx;
        double sum2 = 0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < f.positions.size(); ++i)
        {
            const dvec& x = f.positions[i];
            if (x.x < 0.1 || x.x > 0.9 || x.z < 0.1 || x.z > H - 0.1) continue;
            const double e = p[i] - rho0 * g * (H - x.z);
            sum2 += e * e;
            ++n;
        }
        o.pressureRms = n ? std::sqrt(sum2 / double(n)) / (rho0 * g * H) : -1;
    }
    return o;
}

void report(const std::string& name, const test::CaseRunner& c, const Outcome& o)
{
    std::cout << "[ stress ] " << name << " | t " << o.t << " s | wall " << o.wall << " s | particles " << o.particles
              << " | outside " << o.outside << " | mean speed " << o.meanSpeed << " m/s | max speed " << o.maxSpeed
              << " m/s | pressure RMS "
              << (o.pressureRms < 0 ? std::string("-") : std::to_string(100 * o.pressureRms) + " %") << " | exit "
              << o.exit << (o.exit == 2 ? " | guard: " + guardLine(c) : std::string()) << std::endl;
    EXPECT_EQ(o.exit, 0) << c.logTail("sphFoam");
    EXPECT_NEAR(o.t, o.endTime, 1e-9 * (1 + o.endTime)) << "the run must reach its end time";
    EXPECT_EQ(o.outside, 0u);
}

//- A channel's kinetic energy bounded: its mean velocity near the design's
//  (it starts on the design's log law; the friction holds it there), no
//  particle flung out at several times the flow's speed.
void expectChannelBounded(const test::CaseRunner& c, const Outcome& o)
{
    const double V = Dictionary::read(c.dir() / "system/channelDesign").get<double>("V");
    EXPECT_NEAR(o.meanU, V, 0.25 * V) << "mean streamwise velocity against the design's V";
    EXPECT_LT(o.maxSpeed, 3 * V);
}

//- periodicChannel2D re-designed with these inputs (channelDesignDict entries).
test::CaseRunner channel(const std::string& name, const std::function<void(const test::CaseRunner&)>& edit)
{
    test::CaseRunner c("openChannel/periodicChannel2D", "stress_" + name);
    edit(c);
    c.setEntry("system/controlDict", "startFrom", "startTime");
    EXPECT_EQ(c.run("channelDesign"), 0) << c.logTail("channelDesign");
    return c;
}

const dvec channelLo(-1e300, 0, -0.05), channelHi(1e300, 0, 1.5);
} // namespace

TEST(Stress, stillTank100s)
{
    test::CaseRunner c("validation/hydrostaticTank2D", "stress_tank");
    c.setEntry("system/blockParticlesDict", "        freeSurface", "0");   // uniform rho0: not hydrostatic
    const Outcome o = runCase(c, 100 * scale(), dvec(0, 0, 0), dvec(1, 0, 1.2), true, 0.02);
    report("still tank from uniform density, 100 s x scale", c, o);
    // One snapshot (not the validation test's average): the residual sloshing
    // adds ~0.5 %; at 1 s (the short form) the start's compression wave is
    // still being damped, hence 2 % there. The start scores ~50 %.
    EXPECT_LE(o.pressureRms, scale() < 0.05 ? 0.02 : 0.015);
    EXPECT_LT(o.maxSpeed, 0.05);   // still water: the start's waves damped to cm/s
}

TEST(Stress, channelAtFroude5)
{
    // q = 5, n = 0.012, S0 = 0.05: H = 0.45 m, V = 11 m/s, Fr = 5.2.
    auto c = channel("froude5", [](const test::CaseRunner& c) {
        c.setEntry("system/channelDesignDict", "q", "5");
        c.setEntry("system/channelDesignDict", "n", "0.012");
        c.setEntry("system/channelDesignDict", "S0", "0.05");
    });
    const Outcome o = runCase(c, 100 * scale(), channelLo, channelHi);
    report("channel at Froude 5.2, 100 s x scale", c, o);
    expectChannelBounded(c, o);
}

TEST(Stress, channelAlphaRange)
{
    for (const char* alpha : {"0", "0.03"})
    {
        auto c = channel(std::string("alpha") + alpha, [&](const test::CaseRunner& c) {
            c.setEntry("system/channelDesignDict", "alpha", "0.0025;\ndx 0.0577");
        });
        c.setEntry("system/sphSchemes", "    alpha", alpha);
        const Outcome o = runCase(c, 60 * scale(), channelLo, channelHi);
        report(std::string("channel, alpha ") + alpha + ", 60 s x scale", c, o);
        expectChannelBounded(c, o);
    }
}

TEST(Stress, channelDaRange)
{
    for (const char* dx : {"0.0115", "0.16"})   // Da = 0.02 and 0.28 of H = 0.577 m
    {
        // Geometry and a C_rough from the paper's law (this solver's own refuses
        // Da = 0.02: its a/v* there makes Eq. 25 unsolvable); the test is stability.
        auto c = channel(std::string("dx") + dx, [&](const test::CaseRunner& c) {
            c.setEntry("system/channelDesignDict", "calibration", "paper");
            c.setEntry("system/channelDesignDict", "alpha", std::string("0.03;\ndx ") + dx);
            // periodic lengths 0.5 m and 2 m (H = 0.577 m)
            c.setEntry("system/channelDesignDict", "lengthOverH", dx == std::string("0.0115") ? "0.87" : "3.47");
        });
        const Outcome o = runCase(c, 30 * scale(), channelLo, channelHi);
        report(std::string("channel, dx ") + dx + ", 30 s x scale", c, o);
        expectChannelBounded(c, o);
    }
}

TEST(Stress, channelCrough005)
{
    auto c = channel("crough", [](const test::CaseRunner&) {});
    c.setEntry("constant/boundaryProperties", "        Crough", "0.05");
    const Outcome o = runCase(c, 60 * scale(), channelLo, channelHi);
    report("channel, C_rough 0.05, 60 s x scale", c, o);
    // Four times the design's C_rough: the flow slows towards a new balance
    // (V ~ 1/sqrt(C_rough) far from the wall), so only no blow-up and no
    // speed-up are asserted.
    EXPECT_LT(o.meanU, 1.05 * Dictionary::read(c.dir() / "system/channelDesign").get<double>("V"));
    EXPECT_LT(o.maxSpeed, 3 * Dictionary::read(c.dir() / "system/channelDesign").get<double>("V"));
}

TEST(Stress, perturbedStartTank)
{
    // Initial positions perturbed by up to +-0.2 dx (blockParticles jitter).
    test::CaseRunner c("validation/hydrostaticTank2D", "stress_jitter");
    std::ifstream in(c.dir() / "system" / "blockParticlesDict");
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const auto at = text.find("type        box;");
    ASSERT_NE(at, std::string::npos) << "the tank's fluid block";
    text.insert(at, "jitter 0.2; ");
    std::ofstream(c.dir() / "system" / "blockParticlesDict") << text;
    const Outcome o = runCase(c, 100 * scale(), dvec(0, 0, 0), dvec(1, 0, 1.2), true, 0.02);
    report("still tank from +-0.2 dx perturbed positions, 100 s x scale", c, o);
    EXPECT_LE(o.pressureRms, 0.02);
    EXPECT_LT(o.maxSpeed, 0.1);
}

TEST(Stress, millionStepsTinyTank)
{
    // 10^6 steps x scale of the 1 m tank at dx = 0.05 (361 fluid particles), fixed dt 2e-4 s.
    test::CaseRunner c("validation/hydrostaticTank2D", "stress_tiny");
    c.setEntry("system/blockParticlesDict", "dx", "0.05");
    c.setEntry("system/blockParticlesDict", "dxc", "0.02");
    c.setEntry("constant/boundaryProperties", "    r0", "0.05");
    c.setEntry("system/controlDict", "adjustTimeStep", "no");
    c.setEntry("system/controlDict", "deltaT", "2e-4");
    const Outcome o = runCase(c, 1e6 * scale() * 2e-4, dvec(0, 0, 0), dvec(1, 0, 1.2));
    report("tiny tank, 1e6 steps x scale", c, o);
    // 361 particles of dx = 0.05 m: the coarse surface keeps rocking (measured at
    // 2 s: mean 0.022 m/s, fastest 0.25 m/s); energy that grew would show as m/s.
    EXPECT_LT(o.meanSpeed, 0.05);
    EXPECT_LT(o.maxSpeed, 0.5);
}

//- Verlet's leapfrog density update (rho^n+1 = rho^n-1 + 2 dt drho/dt^n)
//  grows an odd-even mode of a density diffusion term between its Euler
//  steps. The dam break with Wendland C4 at hdx 1.5 and fourtakas 0.1 trips
//  the guards within 0.1 s at verletEulerInterval 40 (measured at 0.022 s, 20
//  at 0.085 s), and the guard's message must then name the cause and the
//  cure; at interval 10, the cure it names and the default with a Wendland
//  kernel and diffusion, the same case runs its 0.3 s (the scene's log says
//  so). The Gaussian at hdx 1, the tutorial's, runs at 40 (the tutorials' tests).
TEST(Stress, verletWithDensityDiffusionNamesItsEulerInterval)
{
    for (const int interval : {40, 10, 0})   // 0: not given, the default
    {
        test::CaseRunner c("damBreak/damBreak2D", "stress_verletDiffusion" + std::to_string(interval));
        c.setEntry("system/sphSchemes", "kernel", "wendlandC4");
        c.setEntry("system/sphSchemes", "hdx", "1.5");
        if (interval > 0)
            c.replaceText("system/sphSchemes", "CFL ", "verletEulerInterval " + std::to_string(interval) + ";\nCFL ");
        c.setEntry("system/controlDict", "endTime", "0.3");
        c.setEntry("system/controlDict", "writeInterval", "0.3");
        ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
        const int exit = c.run("sphFoam");
        const std::string log = c.logTail("sphFoam", 30);
        if (interval == 40)
        {
            EXPECT_EQ(exit, 2) << log;
            EXPECT_NE(log.find("integrator verlet and density diffusion (fourtakas)"), std::string::npos) << log;
            EXPECT_NE(log.find("verletEulerInterval, now 40"), std::string::npos) << log;
            continue;
        }
        EXPECT_EQ(exit, 0) << log;
        EXPECT_NE(c.log("sphFoam").find("an Euler step every 10"), std::string::npos) << c.logTail("sphFoam", 60);
    }
}

//- The converse: a trip that is not a blow-up gets no such hint, but the
//  splash's own. The tutorial's dam break (Gaussian, Verlet, fourtakas) run
//  on to 1.5 s throws its splash over the box's top at ~1.4 s (measured: 12
//  particles, 1.02 %, at 1.41 s), which trips maxOutside 0.01 with every
//  density in its band.
TEST(Stress, aSplashThatLeavesTheDomainIsNotBlamedOnVerlet)
{
    test::CaseRunner c("damBreak/damBreak2D", "stress_splash");
    c.setEntry("system/controlDict", "endTime", "1.5");
    c.setEntry("system/controlDict", "writeInterval", "1.5");
    ASSERT_EQ(c.run("blockParticles"), 0) << c.logTail("blockParticles");
    ASSERT_EQ(c.run("sphFoam"), 2) << c.logTail("sphFoam");
    const std::string log = c.logTail("sphFoam", 30);
    EXPECT_NE(log.find("left the domain"), std::string::npos) << log;
    EXPECT_EQ(log.find("with invalid state"), std::string::npos) << log;
    EXPECT_EQ(log.find("verletEulerInterval"), std::string::npos) << log;
    EXPECT_NE(log.find("splash over the domain's box"), std::string::npos) << log;
}
