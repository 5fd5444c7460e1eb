#include "io/output/table_writer.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/io/temp_dir.hpp"

namespace imrad {
namespace {

TEST(TableWriter, HeaderThenRowsWithNineDigitsAndIntegerIds) {
  test::TempDir dir;
  PointTable table;
  table.columns = {"id", "x", "E_total", "E_downlights"};
  table.rows = {
      {1, 0.1, 123.456789012, 1.0 / 3.0}, {2, -1e-5, 1e10, 0.0}, {3.0, 2.5, 1234567890123.0, -7.0}};
  write_csv(table, dir.path() / "probe.csv");
  EXPECT_EQ(test::read_text(dir.path() / "probe.csv"),
            "id,x,E_total,E_downlights\n"
            "1,0.1,123.456789,0.333333333\n"
            "2,-1e-05,1e+10,0\n"
            "3,2.5,1.23456789e+12,-7\n");
  EXPECT_EQ(test::list_dir(dir.path()), std::vector<std::string>{"probe.csv"});
}

TEST(TableWriter, LargeIdsStayIntegers) {
  test::TempDir dir;
  write_csv({{"id", "E_total"}, {{12345678901.0, 5.0}}}, dir.path() / "t.csv");
  EXPECT_EQ(test::read_text(dir.path() / "t.csv"), "id,E_total\n12345678901,5\n");
}

TEST(TableWriter, RowOfWrongLengthThrowsAndWritesNothing) {
  test::TempDir dir;
  PointTable table{{"x", "y"}, {{1.0, 2.0}, {3.0}}};
  EXPECT_THROW(write_csv(table, dir.path() / "bad.csv"), std::invalid_argument);
  EXPECT_TRUE(test::list_dir(dir.path()).empty());
}

}  // namespace
}  // namespace imrad
