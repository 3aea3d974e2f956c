// A log-law velocity profile u(z) = max(0, a ln((z - bed)/ks) + b) along +x
// (doc/physics.md §4.6, Eq. 19): a fluid block's start (blockParticlesDict) and an
// inlet's inflow (boundaryProperties), read from the same sub-dictionary
//   velocityProfile { type logLaw; a 0.62; b 1.91; ks 0.017; bed 0; }
#pragma once

namespace sphFoam
{
class Dictionary;

struct LogLawProfile
{
    double a = 0, b = 0, ks = 1, bed = 0;

    double u(double z) const;
    //- The velocityProfile sub-dictionary (errors name file, line, keyword).
    static LogLawProfile read(const Dictionary& velocityProfile);
};
} // namespace sphFoam
