#include "sectionGeometry.H"

#include "error/error.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
const std::vector<std::string>& sectionShapeNames()
{
    static const std::vector<std::string> names{"wide", "rectangular", "trapezoidal"};
    return names;
}

std::string sectionShapeName(SectionShape s) { return sectionShapeNames()[std::size_t(s)]; }

SectionShape sectionShapeFromName(const std::string& name)
{
    const auto& names = sectionShapeNames();
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == name) return SectionShape(i);
    throw FatalError("unknown section '" + name + "': valid are wide, rectangular, trapezoidal");
}

double sectionArea(const Section& s, double H) { return s.wide() ? H : (s.width + s.sideSlope * H) * H; }

double bedPerimeter(const Section& s) { return s.wide() ? 1.0 : s.width; }

double wallPerimeter(const Section& s, double H)
{
    return s.wide() ? 0.0 : 2 * H * std::sqrt(1 + s.sideSlope * s.sideSlope);
}

double wettedPerimeter(const Section& s, double H) { return bedPerimeter(s) + wallPerimeter(s, H); }

double topWidth(const Section& s, double H) { return s.wide() ? 1.0 : s.width + 2 * s.sideSlope * H; }

double hydraulicDepth(const Section& s, double H) { return sectionArea(s, H) / topWidth(s, H); }
} // namespace openChannel
} // namespace sphFoam
