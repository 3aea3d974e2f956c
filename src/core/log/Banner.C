#include "Banner.H"

#include "error/RunTimeGuardError.H"
#include "primitives/precision.H"

#include <chrono>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <unistd.h>

namespace sphFoam
{
namespace
{
const auto startClock = std::chrono::steady_clock::now();
}

double elapsedClockTime()
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - startClock).count();
}

double elapsedCpuTime()
{
    return double(std::clock()) / CLOCKS_PER_SEC;
}

void printBanner(std::ostream& os, const ArgList& args)
{
    char host[256] = "unknown";
    gethostname(host, sizeof host - 1);
    std::time_t now = std::time(nullptr);
    std::tm tm{};
    localtime_r(&now, &tm);

    os << "/*---------------------------------------------------------------------------*\\\n"
          "  sphFoam: weakly compressible SPH for open-channel flow\n"
          "  Boundary Friction Force walls, OpenFOAM-style cases\n"
          "\\*---------------------------------------------------------------------------*/\n";
    os << "Build  : " << SPHFOAM_VERSION << " (" << realName() << ")\n"
       << "Exec   : " << args.commandLine() << "\n"
       << "Date   : " << std::put_time(&tm, "%b %d %Y") << "\n"
       << "Time   : " << std::put_time(&tm, "%H:%M:%S") << "\n"
       << "Host   : " << host << "\n"
       << "PID    : " << getpid() << "\n"
       << "Case   : " << args.caseDir().string() << "\n"
       << "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n"
       << std::endl;
}

int runApplication(int argc, char** argv, const std::string& name, const std::string& synopsis,
                   const std::function<void(ArgList&)>& setup,
                   const std::function<int(const ArgList&)>& body)
{
    try
    {
        ArgList args(name, synopsis);
        if (setup) setup(args);
        if (!args.parse(argc, argv)) return 0;
        printBanner(std::cout, args);
        const int rc = body(args);
        if (rc == 0) std::cout << "\nEnd\n" << std::endl;
        return rc;
    }
    catch (const RunTimeGuardError& e)
    {
        std::cout.flush();
        std::cerr << "\n--> sphFoam RUN-TIME GUARD:\n" << e.what() << "\n" << std::endl;
        return 2;
    }
    catch (const FatalError& e)
    {
        std::cout.flush();
        std::cerr << "\n--> sphFoam FATAL ERROR:\n" << e.what() << "\n" << std::endl;
        return 1;
    }
    catch (const std::exception& e)
    {
        std::cout.flush();
        std::cerr << "\n--> sphFoam FATAL ERROR (unexpected): " << e.what() << "\n" << std::endl;
        return 1;
    }
}
} // namespace sphFoam
