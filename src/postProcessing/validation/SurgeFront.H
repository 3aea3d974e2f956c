// Dam-break surge front against Martin & Moyce (1952): the front Z = x_front/a
// over T = t sqrt(2 g / a) (a: the column's width, x_front: the largest x of
// the fluid less the wall's x), compared with the measured points at
// T in [Tmin, Tmax] by the RMS of Z: raw, and after the best single shift of
// the simulated time (the start of the real experiment, a gate lifted, is not
// instantaneous: the shift separates that lag from the front's speed).
// Used by `postProcess -func damBreakFront`, the dam-break test and the
// benchmarks (which compare PySPH's front with the same metric).
#pragma once

#include <filesystem>
#include <vector>

namespace sphFoam
{
namespace validation
{
struct FrontPoint
{
    double T, Z;
};

//- The shipped data: $SPHFOAM_PROJECT_DIR/etc/validation/martinMoyce1952.csv
//  when that variable is set and the file exists, else the source tree's copy.
std::filesystem::path defaultMartinMoyceFile();

//- A "T,Z" CSV ('#' comments, one header line starting with a letter);
//  FatalIOError naming file and line on anything else.
std::vector<FrontPoint> readFrontCsv(const std::filesystem::path& file);

struct FrontError
{
    double raw = 0;       //!< RMS of Z - Z_ref over the reference points in [Tmin, Tmax]
    double shifted = 0;   //!< the same after the best time shift
    double shift = 0;     //!< that shift dT (simulated front at T + dT against the reference at T)
    int points = 0;       //!< reference points compared
};

//- Compare a simulated front (sorted by T) with the reference. FatalError when
//  the simulation does not span the compared points (or fewer than 3 of them).
FrontError surgeFrontError(const std::vector<FrontPoint>& simulated, const std::vector<FrontPoint>& reference,
                           double Tmin = 0.8, double Tmax = 3.0, double maxShift = 0.6);
} // namespace validation
} // namespace sphFoam
