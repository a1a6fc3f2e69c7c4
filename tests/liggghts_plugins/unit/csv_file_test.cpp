// CsvFile: a new file, and a file continued by a resumed run (the rows
// before the restart time kept, the later ones dropped to be written again).
#include "common/csv_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <string>

namespace
{

std::string slurp(const std::filesystem::path& p)
{
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

//- A finished run's file: header, then rows
void writeRun(const std::filesystem::path& p, const std::string& header, std::initializer_list<const char*> rows)
{
    bedflow::CsvFile f;
    ASSERT_EQ(f.open(0, p.string(), header), "");
    for (const char* row : rows) f.line(row);
}

class CsvFileTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir_ = std::filesystem::temp_directory_path() /
               ("bedflow_csv_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(CsvFileTest, NewFileHasHeaderThenRows)
{
    const auto path = dir_ / "sub" / "a.csv";
    writeRun(path, "time[s],x", {"0,1", "0.1,2"});
    EXPECT_EQ(slurp(path), "time[s],x\n0,1\n0.1,2\n");
}

TEST_F(CsvFileTest, PrepareLeavesAnExistingFileAlone)
{
    const auto path = dir_ / "a.csv";
    writeRun(path, "time[s],x", {"0,1"});
    bedflow::CsvFile g;
    ASSERT_EQ(g.prepare(0, path.string(), "time[s],x"), "");
    EXPECT_FALSE(g.begun());
    EXPECT_EQ(slurp(path), "time[s],x\n0,1\n");
}

TEST_F(CsvFileTest, ResumeKeepsTheRowsBeforeTheRestartTime)
{
    const auto path = dir_ / "a.csv";
    writeRun(path, "time[s],x", {"0,0", "0.001,1", "0.002,2", "0.003,3"});
    bedflow::CsvFile g;
    ASSERT_EQ(g.prepare(0, path.string(), "time[s],x"), "");
    // the restart time's own row (0.002) is written again by the resumed run
    ASSERT_EQ(g.begin(true, 0.002), "");
    g.line("0.002,20");
    EXPECT_EQ(slurp(path), "time[s],x\n0,0\n0.001,1\n0.002,20\n");
}

TEST_F(CsvFileTest, ResumeWithoutAFileStartsOne)
{
    const auto path = dir_ / "new.csv";
    bedflow::CsvFile g;
    ASSERT_EQ(g.prepare(0, path.string(), "time[s],x"), "");
    ASSERT_EQ(g.begin(true, 0.5), "");
    g.line("0.5,1");
    EXPECT_EQ(slurp(path), "time[s],x\n0.5,1\n");
}

TEST_F(CsvFileTest, ResumeRefusesAnotherRunsFile)
{
    const auto path = dir_ / "a.csv";
    writeRun(path, "time[s],y", {"0,1"});
    bedflow::CsvFile g;
    ASSERT_EQ(g.prepare(0, path.string(), "time[s],x"), "");
    const std::string problem = g.begin(true, 0.5);
    EXPECT_NE(problem.find("another header"), std::string::npos) << problem;
    EXPECT_EQ(slurp(path), "time[s],y\n0,1\n");  // left as it was
}

TEST_F(CsvFileTest, UnwritablePathIsReported)
{
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "file") << "x";
    bedflow::CsvFile f;
    // a folder that would have to be created inside a regular file
    const std::string problem = f.prepare(0, (dir_ / "file" / "a.csv").string(), "h");
    EXPECT_NE(problem.find("cannot create folder"), std::string::npos) << problem;
}

TEST_F(CsvFileTest, OtherRanksWriteNothing)
{
    const auto path = dir_ / "a.csv";
    bedflow::CsvFile f;
    ASSERT_EQ(f.open(1, path.string(), "h"), "");
    f.line("0,1");
    EXPECT_FALSE(std::filesystem::exists(path));
}

}  // namespace
