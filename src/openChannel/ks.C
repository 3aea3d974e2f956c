#include "ks.H"

#include "openChannelConstants.H"

#include "error/error.H"

#include <cmath>

namespace sphFoam
{
namespace openChannel
{
std::string roughnessLawName(RoughnessLaw law) { return law == RoughnessLaw::strickler ? "strickler" : "logLaw"; }

const std::vector<std::string>& roughnessLawNames()
{
    static const std::vector<std::string> names{"strickler", "logLaw"};
    return names;
}

RoughnessLaw roughnessLawFromName(const std::string& name)
{
    if (name == "strickler") return RoughnessLaw::strickler;
    if (name == "logLaw") return RoughnessLaw::logLaw;
    throw FatalError("unknown roughness law '" + name + "' (valid: strickler logLaw)");
}

namespace
{
// Strickler's constant of Eq. 15: n = ks^{1/6} / (stricklerConstant √g)
constexpr double stricklerConstant = 8.1;
}

// Eq. 15 (strickler): n = ks^{1/6} / (8.1 √g)
double nFromKsStrickler(double ks, double g) { return std::pow(ks, 1.0 / 6.0) / (stricklerConstant * std::sqrt(g)); }

// Eq. 15 (strickler): ks = (8.1 √g n)^6
double ksFromNStrickler(double n, double g) { return std::pow(stricklerConstant * std::sqrt(g) * n, 6); }

// Eq. 15 (logLaw): ks = 11 R_h exp(−κ R_h^{1/6} / (n √g))
double ksFromNLogLaw(double n, double Rh, double g)
{
    return 11 * Rh * std::exp(-kappa * std::pow(Rh, 1.0 / 6.0) / (n * std::sqrt(g)));
}

// Eq. 15 (logLaw): n = κ R_h^{1/6} / (√g ln(11 R_h / ks))
double nFromKsLogLaw(double ks, double Rh, double g)
{
    if (!(11 * Rh > ks))
        throw FatalError("the log law (Eq. 15) needs 11 R_h > ks: R_h = " + std::to_string(Rh) +
                         " m, ks = " + std::to_string(ks) + " m");
    return kappa * std::pow(Rh, 1.0 / 6.0) / (std::sqrt(g) * std::log(11 * Rh / ks));
}

double ksFromN(RoughnessLaw law, double n, double Rh, double g)
{
    return law == RoughnessLaw::strickler ? ksFromNStrickler(n, g) : ksFromNLogLaw(n, Rh, g);
}

double nFromKs(RoughnessLaw law, double ks, double Rh, double g)
{
    return law == RoughnessLaw::strickler ? nFromKsStrickler(ks, g) : nFromKsLogLaw(ks, Rh, g);
}
} // namespace openChannel
} // namespace sphFoam
