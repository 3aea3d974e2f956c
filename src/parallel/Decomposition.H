// How a case is split over MPI ranks: boxes of the domain, cut along each axis
// (n = (nx ny nz) subdomains; processor p = ix + nx (iy + ny iz) owns the fluid
// particles whose wrapped position lies in its box). The static boundary is
// replicated on every processor (O(N^(2/3)) particles in 3-D), the fluid is not.
//
// system/decomposeParDict (OpenFOAM's keywords):
//   numberOfSubdomains 2;
//   method          simple;        // simple | balanced
//   simpleCoeffs    { n (2 1 1); } // equal cuts of the domain box along each axis
//   balancedCoeffs  { axis x; }    // cuts along one axis at equal fluid particle counts
//                                  // (the channel axis: a reach with uneven depth)
//                   { rebalance 0.1; }  // optional: sphFoam -parallel moves the cuts when the
//                                  // largest rank holds this fraction more than the mean
//                                  // (default 0.1; 0: never)
// decomposePar writes the result, the same for every processor, to
// processorN/constant/decomposition (this class's dictionary form):
//   numberOfSubdomains 2; n (2 1 1);
//   xCuts (0 1.25 2); yCuts (lo hi); zCuts (lo hi); rebalance 0.1;
#pragma once

#include "primitives/Vec3.H"

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
class Dictionary;
class ParticleSet;
struct SceneParameters;

class Decomposition
{
public:
    int numberOfSubdomains = 1;
    std::array<int, 3> n{1, 1, 1};
    //- Per axis n[a] + 1 increasing cut positions: the first is the domain's
    //  lower bound, the last its upper bound.
    std::array<std::vector<double>, 3> cuts;
    //- Move the cuts at run time when the largest rank's fluid count exceeds
    //  the mean by this fraction (0: never; method balanced only).
    double rebalance = 0;

    //- The one axis cut into several boxes (the others have one), or -1.
    int cutAxis() const;
    //- Cut the cut axis anew at equal counts of these coordinates (every rank's
    //  fluid along it): the same cuts on every rank given the same values.
    void balanceAlong(std::vector<double> coordinates);

    //- The processor owning position x (outside the domain: the nearest box).
    int owner(const dvec& x) const;
    //- Processor p's box.
    void box(int p, dvec& lo, dvec& hi) const;

    //- From system/decomposeParDict (FatalIOError naming file, line and keyword
    //  on a bad entry: numberOfSubdomains != nx ny nz, n(y) > 1 in 2-D, unknown
    //  method, ...); balanced needs the fluid.
    static Decomposition fromDict(const Dictionary& decomposeParDict, const SceneParameters& scene,
                                  const ParticleSet& fluid);
    //- Read / write constant/decomposition.
    static Decomposition read(const std::filesystem::path& file);
    std::string dictionaryText() const;
};

//- "processor" + std::to_string(p)
std::string processorDirName(int p);
} // namespace sphFoam
