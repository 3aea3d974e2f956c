// The shipped calibration file holds the paper's values until the calibration
// tutorial regenerates it; both named calibrations read.
#include "Calibration.H"

#include "error/error.H"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

using namespace sphFoam::openChannel;

TEST(openChannelCalibration, shippedFileIsThePapers)
{
    const Calibration c = readCalibration(std::string(SPHFOAM_SOURCE_DIR) + "/etc/openChannel/calibration");
    const Calibration p = paperCalibration();
    EXPECT_EQ(c.name, "sphFoam");
    EXPECT_DOUBLE_EQ(c.Ce, p.Ce);
    EXPECT_DOUBLE_EQ(c.calpha.slope, p.calpha.slope);
    EXPECT_DOUBLE_EQ(c.calpha.intercept, p.calpha.intercept);
    EXPECT_NE(c.source.find("paper"), std::string::npos);
    EXPECT_DOUBLE_EQ(p.Ce, 1.74);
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
