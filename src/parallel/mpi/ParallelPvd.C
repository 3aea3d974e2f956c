#include "ParallelPvd.H"

#include "Decomposition.H"

#include "vtk/PvdFile.H"

#include <string>
#include <vector>

namespace sphFoam
{
namespace
{
//- The entries of a processor's series (none if it wrote none), their file
//  made relative to <case>/VTK and their part set to the processor.
void appendEntries(const std::filesystem::path& pvd, int processor, std::vector<io::PvdEntry>& out)
{
    std::error_code ec;
    if (!std::filesystem::exists(pvd, ec)) return;
    for (io::PvdEntry e : io::readPvd(pvd))
    {
        e.file = "../" + processorDirName(processor) + "/VTK/" + e.file;
        e.part = processor;
        out.push_back(e);
    }
}
} // namespace

void writeParallelPvd(const std::filesystem::path& caseDir, int nProcessors)
{
    const std::string name = std::filesystem::absolute(caseDir).lexically_normal().filename().string().empty()
                                 ? std::filesystem::absolute(caseDir).lexically_normal().parent_path().filename().string()
                                 : std::filesystem::absolute(caseDir).lexically_normal().filename().string();
    std::vector<io::PvdEntry> fluid, boundary;
    for (int p = 0; p < nProcessors; ++p)
    {
        const auto vtk = caseDir / processorDirName(p) / "VTK";
        appendEntries(vtk / (processorDirName(p) + ".pvd"), p, fluid);
        if (p == 0) appendEntries(vtk / (processorDirName(p) + "_boundary.pvd"), 0, boundary);
    }
    std::filesystem::create_directories(caseDir / "VTK");
    io::writePvd(caseDir / "VTK" / (name + ".pvd"), fluid);
    if (!boundary.empty()) io::writePvd(caseDir / "VTK" / (name + "_boundary.pvd"), boundary);
}
} // namespace sphFoam
