// The keyword a design refuses (DesignError::keyword), "" where it is accepted:
// what the design tests of bad inputs assert.
#pragma once

#include "ChannelDesign.H"
#include "DesignError.H"

#include <string>

namespace sphFoam::openChannel::test
{
inline std::string refusedKeyword(const DesignInputs& in)
{
    try
    {
        designChannel(in);
    }
    catch (const DesignError& e)
    {
        return e.keyword();
    }
    return "";
}
} // namespace sphFoam::openChannel::test
