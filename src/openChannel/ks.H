// Nikuradse roughness ks <-> Manning n (doc/physics.md §4.4, Eq. 15), in two named forms:
//   strickler: n = ks^{1/6} / (8.1 √g)        (Manning-Strickler; reproduces Table 1)
//   logLaw:    ks = 11 R_h exp(−κ R_h^{1/6} / (n √g))   (Eqs. 11 + 13 combined)
#pragma once

#include "openChannelConstants.H"

#include <string>
#include <vector>

namespace sphFoam
{
namespace openChannel
{
enum class RoughnessLaw
{
    strickler,
    logLaw
};

//- "strickler" / "logLaw".
std::string roughnessLawName(RoughnessLaw law);
//- Inverse of roughnessLawName; FatalError for another name.
RoughnessLaw roughnessLawFromName(const std::string& name);
//- The valid names, for Dictionary::getWord.
const std::vector<std::string>& roughnessLawNames();

// Eq. 15 (strickler): n = ks^{1/6} / (8.1 √g)
double nFromKsStrickler(double ks, double g = gravity);
// Eq. 15 (strickler) inverted: ks = (8.1 √g n)^6
double ksFromNStrickler(double n, double g = gravity);

// Eq. 15 (logLaw): ks = 11 R_h exp(−κ R_h^{1/6} / (n √g))
double ksFromNLogLaw(double n, double Rh, double g = gravity);
// Eq. 15 (logLaw) inverted: n = κ R_h^{1/6} / (√g ln(11 R_h / ks)), for 11 R_h > ks
double nFromKsLogLaw(double ks, double Rh, double g = gravity);

//- Either form; Rh is used by logLaw only.
double ksFromN(RoughnessLaw law, double n, double Rh, double g = gravity);
double nFromKs(RoughnessLaw law, double ks, double Rh, double g = gravity);
} // namespace openChannel
} // namespace sphFoam
