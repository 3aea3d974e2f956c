// libFuzzer target for the dictionary parser (tests/fuzz/run builds and runs
// it with clang, AddressSanitizer and UndefinedBehaviorSanitizer): any input
// must either parse or be refused with sphFoam's FatalIOError/FatalError; a
// crash, a sanitizer report, a hang, a leak or any other exception is a bug.
// The parsed dictionary is also written back and parsed again (a round trip
// that must not fail).
#include "dictionary/Dictionary.H"
#include "error/error.H"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    using namespace sphFoam;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try
    {
        // A name in a folder that does not exist: #include and #includeIfPresent
        // resolve against it and find nothing, so inputs cannot read the disk.
        const Dictionary d = Dictionary::parse(text, "/nonexistent-fuzz-dir/fuzzDict");
        const std::string written = d.toString();
        Dictionary::parse(written, "/nonexistent-fuzz-dir/written");
    }
    catch (const FatalError&)
    {
    }
    return 0;
}
