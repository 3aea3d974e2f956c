// The shipped calibration file is this solver's own (the calibration tutorial
// regenerates it); both named calibrations read.
#include "Calibration.H"

#include "error/error.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace sphFoam::openChannel;

// The shipped file is this solver's own calibration (channelCalibration's
// output from the calibration tutorial's sweep at Da = 0.1): readable, stated
// as such, and consistent with that sweep: on the criterion at the sweep's
// alpha = 0.0025 it gives back Da = kappa / Calpha near 0.1.
TEST(openChannelCalibration, shippedFileIsThisSolversOwn)
{
    const Calibration c = readCalibration(std::string(SPHFOAM_SOURCE_DIR) + "/etc/openChannel/calibration");
    EXPECT_EQ(c.name, "sphFoam");
    EXPECT_NE(c.source.find("channelCalibration"), std::string::npos) << c.source;
    EXPECT_GT(c.Ce, 0.1);
    EXPECT_LT(c.Ce, 2.0);
    const double Da = DaOnCriterion(Calpha(c.calpha, 0.0025));
    EXPECT_NEAR(Da, 0.1, 0.01);
    const Calibration p = paperCalibration();
    EXPECT_DOUBLE_EQ(p.Ce, 1.74);
    EXPECT_DOUBLE_EQ(p.calpha.slope, 550);
    EXPECT_TRUE(std::filesystem::exists(defaultCalibrationFile()));
    EXPECT_EQ(calibrationByName("paper").name, "paper");
    EXPECT_THROW(calibrationByName("mine"), sphFoam::FatalError);
}

TEST(openChannelCalibration, badFileNamesLine)
{
    const auto dir = std::filesystem::temp_directory_path() / ("ocCalib" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto file = dir / "calibration";
    // A fitted slope may be negative; a negative Calpha at alpha = 0 may not.
    std::ofstream(file) << "Ce 1.5;\nCalphaSlope -3;\nCalphaIntercept -2;\n";
    try
    {
        readCalibration(file);
        ADD_FAILURE() << "no error";
    }
    catch (const sphFoam::FatalIOError& e)
    {
        EXPECT_EQ(e.line(), 3);
        EXPECT_EQ(e.keyword(), "CalphaIntercept");
    }
    std::ofstream(file) << "Ce 1.5;\nCalphaSlope 600;\nCalphaIntercept 2;\n";
    const Calibration c = calibrationByName("sphFoam", file);
    EXPECT_DOUBLE_EQ(c.calpha.slope, 600);
    EXPECT_EQ(c.source, "not stated");
    std::filesystem::remove_all(dir);
}
