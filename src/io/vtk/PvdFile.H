// ParaView collection files (.pvd): a time series of data files.
//
//   <?xml version="1.0"?>
//   <VTKFile type="Collection" version="0.1" byte_order="LittleEndian">
//     <Collection>
//       <DataSet timestep="0.5" group="" part="0" file="case_100.vtp"/>
//     </Collection>
//   </VTKFile>
//
// File names are relative to the .pvd's folder.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace sphFoam
{
namespace io
{
struct PvdEntry
{
    double time = 0;
    std::string file;  //!< relative to the .pvd's folder
    //! Its part of the time's data: 0 for a serial series, the processor in
    //! a parallel run's (kept when a serial run continues the series).
    int part = 0;
};

//- The collection file's text (timesteps written exactly, shortest form).
std::string pvdText(const std::vector<PvdEntry>& entries);

//- Write atomically (temporary sibling + rename): always a complete file.
void writePvd(const std::filesystem::path& file, const std::vector<PvdEntry>& entries);

//- Entries in file order. FatalIOError (file:line) when missing, not a
//  Collection, truncated, or a DataSet lacks timestep/file.
std::vector<PvdEntry> readPvd(const std::filesystem::path& file);
std::vector<PvdEntry> parsePvd(const std::string& text, const std::string& fileName);
} // namespace io
} // namespace sphFoam
