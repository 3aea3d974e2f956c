// What the channel block's tests share: a scratch case (transportProperties,
// tilted gravity, a blockParticlesDict holding one `channel`) built by
// generateBlockParticles, and the plane geometry the block promises.
#pragma once

#include "BlockParticles.H"
#include "dictionary/Dictionary.H"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

namespace sphFoam::test
{
namespace fs = std::filesystem;

struct ChannelCase
{
    double dx = 0.1, length = 1.5;
    double yLower = -4, yUpper = 4, zLower = -0.3, zUpper = 2.0;
    std::string periodic = "x";
    std::string channel;   //!< the channel sub-dictionary's body (none when empty)
    std::string extra;     //!< more top-level entries (fluid, walls)
    int dimension = 3;
    std::map<std::string, std::string> files;   //!< more files (path in the case: text), or a blockParticlesDict of its own
    fs::path dir;

    explicit ChannelCase(const std::string& name)
        : dir(fs::temp_directory_path() / ("sphFoam-channelBlock-" + name + "-" + std::to_string(getpid())))
    {
    }
    ~ChannelCase() { fs::remove_all(dir); }

    //- The blockParticlesDict's text; its channel entry starts at line 8.
    std::string dictText() const
    {
        auto s = [](double v) { return formatScalar(v, 17); };
        return "FoamFile { version 2.0; format ascii; class dictionary; object blockParticlesDict; }\n"
               "dimension " + std::to_string(dimension) + ";\n"
               "dx " + s(dx) + ";\n"
               "dxc " + s(0.4 * dx) + ";\n"
               "domain { lower (0 " + s(yLower) + " " + s(zLower) + "); upper (" + s(length) + " " + s(yUpper) + " "
               + s(zUpper) + "); periodic (" + periodic + "); }\n"
               + extra + "\n"
               + (channel.empty() ? std::string() : "channel\n{\n" + channel + "\n}\n");
    }

    GeneratedCase generate() const
    {
        fs::remove_all(dir);
        fs::create_directories(dir / "system");
        fs::create_directories(dir / "constant");
        std::ofstream(dir / "constant/transportProperties")
            << "FoamFile { version 2.0; format ascii; class dictionary; object transportProperties; }\n"
               "rho0 1000;\ncs 40;\ngamma 7;\n";
        std::ofstream(dir / "constant/g")
            << "FoamFile { version 2.0; format ascii; class uniformDimensionedVectorField; object g; }\n"
               "dimensions [0 1 -2 0 0 0 0];\nvalue (0.0981 0 -9.8095);\n";
        std::ofstream(dir / "system/blockParticlesDict") << dictText();
        for (const auto& [path, text] : files) std::ofstream(dir / path) << text;
        return generateBlockParticles(dir);
    }
};

//- Fluid particles per layer (keyed by round(z/dx)).
inline std::map<long, long> layerCounts(const GeneratedCase& c, double dx)
{
    std::map<long, long> n;
    for (const auto& x : c.fluid.x) ++n[std::lround(x.z / dx)];
    return n;
}

//- The side wall plane |y| = y0 + m z: its offset y0, from the wall particles
//  at z = 0 (the bed's outermost row, shared with the walls).
inline double wallOffset(const GeneratedCase& c)
{
    double y0 = 0;
    for (const auto& x : c.boundary.x)
        if (std::abs(x.z) < 1e-12) y0 = std::max(y0, std::abs(x.y));
    return y0;
}

//- Normal distance from x to the nearer side wall plane |y| = y0 + m z.
inline double sideDistance(const dvec& x, double y0, double m)
{
    return (y0 + m * x.z - std::abs(x.y)) / std::sqrt(1 + m * m);
}
} // namespace sphFoam::test
