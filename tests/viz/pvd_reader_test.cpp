#include "viz/base/pvd_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "io/input_error.hpp"
#include "io/output/pvd_writer.hpp"
#include "tests/viz/viz_test_support.hpp"

namespace imrad {
namespace {

using viz_test::ScratchDir;

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string error_of(const std::filesystem::path& path) {
  try {
    read_pvd(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PvdReader, ReadsBackWhatTheWriterWrote) {
  ScratchDir dir("pvd");
  // Times written with %.17g read back exactly; XML escapes in names come back unescaped.
  const std::vector<PvdStep> steps = {{0.0, "steps/step_0000.vtm"},
                                      {0.1, "steps/step_0001.vtm"},
                                      {17.25, "steps/change <1> & \"more\".vtm"}};
  write_pvd(steps, dir.path() / "solve.pvd");
  const std::vector<PvdStep> read = read_pvd(dir.path() / "solve.pvd");
  ASSERT_EQ(read.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i) {
    EXPECT_EQ(read[i].time, steps[i].time) << i;
    EXPECT_EQ(read[i].file, steps[i].file) << i;
  }
}

TEST(PvdReader, ReadsAParaViewStyleFileInFileOrder) {
  ScratchDir dir("pvd");
  // Attributes in another order, a comment, an extra element, a missing timestep (= 0).
  write_text(dir.path() / "series.pvd",
             "<?xml version=\"1.0\"?>\n<!-- written by hand -->\n"
             "<VTKFile byte_order=\"LittleEndian\" type=\"Collection\" version=\"0.1\">\n"
             "<Collection>\n"
             "  <DataSet part=\"0\" file=\"b.vtm\" timestep=\"2.5\"/>\n"
             "  <Other/>\n"
             "  <DataSet file=\"a.vtm\" timestep=\"1e-3\"></DataSet>\n"
             "  <DataSet file=\"c.vtm\"/>\n"
             "</Collection></VTKFile>\n");
  const std::vector<PvdStep> read = read_pvd(dir.path() / "series.pvd");
  ASSERT_EQ(read.size(), 3U);
  EXPECT_EQ(read[0].file, "b.vtm");
  EXPECT_EQ(read[0].time, 2.5);
  EXPECT_EQ(read[1].file, "a.vtm");
  EXPECT_EQ(read[1].time, 1e-3);
  EXPECT_EQ(read[2].file, "c.vtm");
  EXPECT_EQ(read[2].time, 0.0);
}

TEST(PvdReader, AnEmptyCollectionHasNoSteps) {
  ScratchDir dir("pvd");
  write_pvd({}, dir.path() / "solve.pvd");
  EXPECT_TRUE(read_pvd(dir.path() / "solve.pvd").empty());
}

TEST(PvdReader, BadFilesGiveOneLineNamingTheFile) {
  ScratchDir dir("pvd");
  const auto missing = dir.path() / "missing.pvd";
  EXPECT_NE(error_of(missing).find(missing.string() + ": no such file"), std::string::npos);

  const auto broken = dir.path() / "broken.pvd";
  write_text(broken, "<VTKFile type=\"Collection\"><Collection>");
  EXPECT_NE(error_of(broken).find(broken.string() + ": not a well-formed XML"), std::string::npos);

  const auto grid = dir.path() / "grid.pvd";
  write_text(grid, "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid/></VTKFile>");
  EXPECT_NE(error_of(grid).find("expected <VTKFile type=\"Collection\">"), std::string::npos);

  const auto no_file = dir.path() / "no_file.pvd";
  write_text(no_file,
             "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"0\"/>"
             "</Collection></VTKFile>");
  EXPECT_NE(error_of(no_file).find("DataSet 0 has no file attribute"), std::string::npos);

  const auto bad_time = dir.path() / "bad_time.pvd";
  write_text(bad_time,
             "<VTKFile type=\"Collection\"><Collection><DataSet timestep=\"soon\" "
             "file=\"a.vtm\"/></Collection></VTKFile>");
  EXPECT_NE(error_of(bad_time).find("timestep \"soon\" is not a number"), std::string::npos);

  for (const auto& path : {missing, broken, grid, no_file, bad_time}) {
    EXPECT_EQ(error_of(path).find('\n'), std::string::npos) << path;
  }
}

}  // namespace
}  // namespace imrad
