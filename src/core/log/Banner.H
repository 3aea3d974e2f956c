// Banner, log lines and the common main() wrapper of every application.
#pragma once

#include "argList/ArgList.H"

#include <functional>
#include <iosfwd>
#include <string>

namespace sphFoam
{
//- OpenFOAM-like header: application, build, case, date, host, PID.
void printBanner(std::ostream& os, const ArgList& args);

//- Runs body(args) after parsing; turns FatalError into a message on stderr and
//  exit code 1 (RunTimeGuardError: exit code 2), -help into exit 0, and prints
//  "End" on success.
//  setup adds application options before parsing.
int runApplication(int argc, char** argv, const std::string& name, const std::string& synopsis,
                   const std::function<void(ArgList&)>& setup,
                   const std::function<int(const ArgList&)>& body);

//- Wall-clock seconds since the process started the application.
double elapsedClockTime();
//- CPU seconds used by the process.
double elapsedCpuTime();
} // namespace sphFoam
