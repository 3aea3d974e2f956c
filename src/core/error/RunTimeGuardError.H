// A run stopped by a run-time guard (NaN, density out of band, particles
// leaving, time step collapsing): the application exits with code 2, not 1
// (bad input), after keeping the last good state as a time folder.
#pragma once

#include "error.H"

namespace sphFoam
{
class RunTimeGuardError : public FatalError
{
public:
    explicit RunTimeGuardError(const std::string& msg) : FatalError(msg) {}
};
} // namespace sphFoam
