#include "postProcessing/TableFile.H"

#include "error/error.H"
#include "ioTestUtil.H"

using namespace sphFoam;
using namespace sphFoam::io;
namespace fs = std::filesystem;

TEST(Table, WriterRowsReadBack)
{
    ioTest::ScratchDir dir;
    const fs::path f = postProcessingFile(dir.path(), "freeSurface", "0.5", "depth");
    EXPECT_EQ(f, dir.path() / "postProcessing/freeSurface/0.5/depth.dat");
    {
        TableWriter w(f, {"Time", "h", "Umean"}, {"Free surface depth", "x = 1.5"});
        w.write({0.5, 0.051234567, 0.87});
        w.write({0.6, 0.0513, 0.88});
        EXPECT_THROW(w.write({0.7}), FatalError);
    }
    const std::string text = ioTest::slurp(f);
    EXPECT_EQ(text.rfind("# Free surface depth\n# x = 1.5\n# Time", 0), 0u) << text;
    EXPECT_NE(text.find("0.0512346"), std::string::npos);

    const Table t = readTable(f);
    EXPECT_EQ(t.columns, (std::vector<std::string>{"Time", "h", "Umean"}));
    EXPECT_EQ(t.comments, (std::vector<std::string>{"Free surface depth", "x = 1.5"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[1][2], 0.88);

    {
        TableWriter w(f, {"Time", "h", "Umean"}, {}, 6, true);  // continue
        w.write({0.7, 0.052, 0.89});
    }
    EXPECT_EQ(readTable(f).rows.size(), 3u);
}

TEST(Table, WholeTableAndErrors)
{
    ioTest::ScratchDir dir;
    Table t;
    t.columns = {"z", "U"};
    t.rows = {{0, 0}, {0.01, 0.5}, {0.02, 0.75}};
    const fs::path f = dir.path() / "a/b/profile.dat";
    writeTable(f, t);
    const Table r = readTable(f);
    EXPECT_EQ(r.columns, t.columns);
    EXPECT_EQ(r.rows, t.rows);

    t.rows.push_back({1});
    EXPECT_THROW(writeTable(f, t), FatalError);

    ioTest::spit(f, "# z U\n0 1\n0.1 x\n");
    const std::string msg = ioTest::errorOf([&] { readTable(f); });
    EXPECT_NE(msg.find(f.string() + ":3:"), std::string::npos) << msg;
    ioTest::spit(f, "# z U\n0 1 2\n");
    EXPECT_THROW(readTable(f), FatalIOError);
    EXPECT_THROW(readTable(dir.path() / "none.dat"), FatalError);
}
