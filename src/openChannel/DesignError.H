// A design input outside the method's range. Carries the keyword of the input
// at fault, so a dictionary front end can locate it (file:line) in the user's file.
#pragma once

#include "error/error.H"

#include <string>

namespace sphFoam
{
namespace openChannel
{
class DesignError : public FatalError
{
    std::string keyword_;
    std::string reason_;

public:
    //- what() reads "keyword 'dx' <reason>", as a FatalIOError without a file would.
    DesignError(const std::string& keyword, const std::string& reason)
        : FatalError(formatIOError("", 0, keyword, reason)), keyword_(keyword), reason_(reason)
    {}
    const std::string& keyword() const { return keyword_; }
    const std::string& reason() const { return reason_; }
};
} // namespace openChannel
} // namespace sphFoam
