// A wall of boundary particles for blockParticles, in a named patch:
//   2-D  type line;       points ((x z) ...) as 3-vectors (x 0 z): a polyline,
//                         particles every ~dxc along each segment
//   3-D  type rectangle;  origin (..); edge1 (..); edge2 (..): a parallelogram,
//                         particles on a grid of spacing ~dxc
// Spacing along a segment/edge is its length / round(length / dxc), so corners
// get a particle and the spacing stays within a few percent of dxc.
#pragma once

#include "ParticleSet.H"
#include "primitives/Vec3.H"

#include <string>
#include <vector>

namespace sphFoam
{
class Dictionary;

struct Wall
{
    std::string name, patch, type;
    std::vector<dvec> points;    //!< line: the polyline
    dvec origin, edge1, edge2;   //!< rectangle
    const Dictionary* dict = nullptr;
    //- The keyword that places the wall, for messages (points, origin; a
    //  channel's walls: width, wallTop).
    std::string keyword;

    static Wall read(const std::string& name, const Dictionary& d, int dimension);

    //- Positions of the wall's particles.
    std::vector<dvec> generate(double dxc) const;
};
} // namespace sphFoam
