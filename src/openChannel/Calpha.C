#include "Calpha.H"

#include "openChannelConstants.H"

namespace sphFoam
{
namespace openChannel
{
// Eq. 29: Cα = slope α + intercept
double Calpha(const CalphaLaw& law, double alpha) { return law.slope * alpha + law.intercept; }

// Eq. 29: α = (Cα − intercept) / slope
double alphaFromCalpha(const CalphaLaw& law, double C) { return (C - law.intercept) / law.slope; }

// Eq. 28: a / v* = 1 / (Cα Da)
double aOverVstar(double C, double Da) { return 1 / (C * Da); }

// Eq. 30: Cα Da = κ
double DaOnCriterion(double C) { return kappa / C; }

// Eq. 30: Cα Da / κ
double similarityRatio(double C, double Da) { return C * Da / kappa; }
} // namespace openChannel
} // namespace sphFoam
