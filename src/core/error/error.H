// Fatal errors. Library code throws; each application's main catches, prints
// the message as OpenFOAM does and exits 1, with nothing half-written.
//
// Messages that come from a dictionary name file, line and keyword:
//   system/blockParticlesDict:12: keyword 'dx' expects a positive scalar, got 'abc'
#pragma once

#include <stdexcept>
#include <string>

namespace sphFoam
{
//- Any fatal error: bad input, impossible request.
class FatalError : public std::runtime_error
{
public:
    explicit FatalError(const std::string& msg) : std::runtime_error(msg) {}
};

//- An error located in an input file.
class FatalIOError : public FatalError
{
    std::string file_;
    int line_;
    std::string keyword_;

public:
    FatalIOError(const std::string& file, int line, const std::string& keyword, const std::string& what);

    const std::string& file() const { return file_; }
    int line() const { return line_; }
    const std::string& keyword() const { return keyword_; }
};

//- Builds "file:line: keyword 'kw' <what>" (parts left out when empty/zero).
std::string formatIOError(const std::string& file, int line, const std::string& keyword, const std::string& what);
} // namespace sphFoam
