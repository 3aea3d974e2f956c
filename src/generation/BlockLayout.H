// What blockParticles' steps share while it builds a case (BlockParticles.C
// reads and fills, BlockLayoutChecks.C refuses what cannot run): the
// dictionaries' walls and fluid blocks, the wall particles of each wall, their
// extent, and the domain box. Internal to the generator.
#pragma once

#include "BlockParticles.H"
#include "FluidBlock.H"
#include "Wall.H"

#include "CellGrid.H"
#include "dictionary/Dictionary.H"

#include <vector>

namespace sphFoam
{
struct BlockLayout
{
    const Dictionary& dict;      //!< system/blockParticlesDict
    SceneParameters& scene;      //!< the case being built (dimension, dx, box, periodicity)
    double wallGap = 0;          //!< fluid closer than this to a wall is dropped
    std::vector<Wall> walls;
    std::vector<FluidBlock> blocks;
    std::vector<std::vector<dvec>> wallPoints;   //!< of each wall, as generated (not wrapped)
    dvec wallLower{1e300, 1e300, 1e300}, wallUpper{-1e300, -1e300, -1e300};
    double tol = 0;              //!< of the box's bounds (relative to its size)

    //- An axis the case has (y is not one in 2-D).
    bool active(int a) const { return !(scene.dimension == 2 && a == 1); }
    //- "the domain box spans x lo .. hi", for messages.
    std::string box(int a) const;
};

//- The box turned inside out, a wall or a fluid block outside it, a block
//  longer than its period: FatalIOErrors before anything is filled.
void checkInsideDomain(const BlockLayout& layout);
//- Fluid blocks outside the walls' extent along the axes the walls span.
void checkFluidWithinWalls(const BlockLayout& layout);
//- Every fluid column has a wall below it (along gravity).
void checkWallBelowFluid(const BlockLayout& layout, const CellGrid& grid, const ParticleSet& fluid);
} // namespace sphFoam
