#include "ParallelPvd.H"

#include "Decomposition.H"

#include "util/AtomicFile.H"

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace sphFoam
{
namespace
{
//- The DataSet lines of a processor's series, their file made relative to
//  <case>/VTK and their part set to the processor.
void appendDataSets(const std::filesystem::path& pvd, int processor, std::ostringstream& out)
{
    std::ifstream in(pvd);
    const std::regex dataSet(R"re(<DataSet timestep="([^"]*)"[^>]*file="([^"]*)"\s*/>)re");
    std::smatch m;
    for (std::string line; std::getline(in, line);)
        if (std::regex_search(line, m, dataSet))
            out << "    <DataSet timestep=\"" << m[1] << "\" group=\"\" part=\"" << processor << "\" file=\"../"
                << processorDirName(processor) << "/VTK/" << m[2] << "\"/>\n";
}

std::string collection(const std::string& dataSets)
{
    return "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
           "  <Collection>\n" + dataSets + "  </Collection>\n</VTKFile>\n";
}
} // namespace

void writeParallelPvd(const std::filesystem::path& caseDir, int nProcessors)
{
    const std::string name = std::filesystem::absolute(caseDir).lexically_normal().filename().string().empty()
                                 ? std::filesystem::absolute(caseDir).lexically_normal().parent_path().filename().string()
                                 : std::filesystem::absolute(caseDir).lexically_normal().filename().string();
    std::ostringstream fluid, boundary;
    for (int p = 0; p < nProcessors; ++p)
    {
        const auto vtk = caseDir / processorDirName(p) / "VTK";
        appendDataSets(vtk / (processorDirName(p) + ".pvd"), p, fluid);
        if (p == 0) appendDataSets(vtk / (processorDirName(p) + "_boundary.pvd"), 0, boundary);
    }
    std::filesystem::create_directories(caseDir / "VTK");
    io::writeFileAtomic(caseDir / "VTK" / (name + ".pvd"), collection(fluid.str()));
    if (!boundary.str().empty()) io::writeFileAtomic(caseDir / "VTK" / (name + "_boundary.pvd"), collection(boundary.str()));
}
} // namespace sphFoam
