// Input parsing: every error names the file, the line and the column.
#include <gtest/gtest.h>

#include "bedflow/material/CsvTable.hpp"
#include "bedflow/material/InputError.hpp"

using namespace bedflow::material;

namespace {
std::string errorOf(const std::string& text) {
    try {
        CsvTable::parse(text, "c.csv", {"plastic_strain", "true_stress_MPa"});
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(CsvTable, ReadsCommentsHeaderAndColumns) {
    const CsvTable t = CsvTable::parse("# made by hand\nplastic_strain,true_stress_MPa\n0.01,700\n0.02, 720\n",
                                       "c.csv", {"plastic_strain", "true_stress_MPa"});
    EXPECT_EQ(t.rows(), 2u);
    EXPECT_EQ(t.comments().front(), "made by hand");
    EXPECT_DOUBLE_EQ(t.column("true_stress_MPa")[1], 720.0);
    EXPECT_EQ(t.lineOf(1), 4u);
}

TEST(CsvTable, ErrorsNameFileLineColumnAndWhatIsAllowed) {
    EXPECT_NE(errorOf("plastic_strain,true_stress_MPa\n0.01,nan\n").find("c.csv line 2, column true_stress_MPa: 'nan'"), std::string::npos);
    EXPECT_NE(errorOf("plastic_strain\n0.01\n").find("missing column 'true_stress_MPa'"), std::string::npos);
    EXPECT_NE(errorOf("").find("empty file"), std::string::npos);
    EXPECT_NE(errorOf("plastic_strain,true_stress_MPa\n0.01,1,2\n").find("line 2"), std::string::npos);
    EXPECT_NE(errorOf("plastic_strain,true_stress_MPa\n0.01,1e999\n").find("finite number"), std::string::npos);
    const CsvTable t = CsvTable::parse("time_s,x\n0,1\n1,1\n1,1\n", "r.csv", {"time_s"});
    try {
        t.requireStrictlyIncreasing("time_s");
        FAIL() << "non-monotonic time accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("r.csv line 4, column time_s"), std::string::npos) << e.what();
    }
}
