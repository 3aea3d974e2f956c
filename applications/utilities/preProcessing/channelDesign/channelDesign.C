// channelDesign: designs an open-channel SPH run from system/channelDesignDict
// by the paper's procedure (its Fig. 9): normal depth, particle spacing dx and
// viscosity alpha on the similarity criterion, the profile a, b and the roughness
// coefficient C_rough; prints it and writes system/channelDesign, which the other
// case dictionaries #include to use $dx, $Crough, $H ...
#include "ChannelDesignDict.H"

#include "dictionary/Dictionary.H"
#include "log/Banner.H"
#include "util/AtomicFile.H"

#include <iostream>

int main(int argc, char** argv)
{
    using namespace sphFoam;
    return runApplication(argc, argv, "channelDesign",
        "Design an open-channel run (dx, alpha, Crough, ...) from system/channelDesignDict into system/channelDesign.",
        nullptr,
        [](const ArgList& args) {
            const auto caseDir = args.caseDir();
            const Dictionary dict = Dictionary::read(caseDir / "system" / "channelDesignDict");
            const openChannel::ChannelDesign d = openChannel::designFromDictionary(dict, caseDir);
            openChannel::printDesign(std::cout, d);
            if (args.dryRun())
            {
                std::cout << "-dry-run: nothing written" << std::endl;
                return 0;
            }
            io::writeFileAtomic(caseDir / "system" / "channelDesign", openChannel::designDictText(d));
            std::cout << "Wrote system/channelDesign" << std::endl;
            return 0;
        });
}
