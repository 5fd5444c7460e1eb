// ParaView's reader stands behind VTK's Python module: if python3-vtk9 reads our .vtm with the
// expected blocks and arrays, so does pvpython (which Debian cannot install beside libvtk9-dev).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "io/vtk/vtk_writer.hpp"
#include "tests/io/temp_dir.hpp"
#include "tests/io/vtk/sample_result.hpp"

namespace imrad {
namespace {

TEST(VtmPython, VtkPythonModuleReadsBlocksAndArrays) {
  if (std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "/usr/bin/python3 cannot import vtk (python3-vtk9 not installed)";
  }
  test::TempDir dir;
  write_vtm(test::sample_result(), dir.path() / "result.vtm");
  const auto listing = dir.path() / "listing.txt";
  const std::string command =
      std::string("/usr/bin/python3 '") + IMRAD_SOURCE_DIR + "/tests/io/vtk/read_vtm.py' '" +
      (dir.path() / "result.vtm").string() + "' > '" + listing.string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::read_text(listing);
  const std::string expected =
      "blocks 2\n"
      "block 0 floor 2\n"
      "point_array 0 E_total\n"
      "point_array 0 E_layerA\n"
      "cell_array 0 surface_id\n"
      "cell_array 0 depth\n"
      "cell_array 0 area_m2\n"
      "block 1 walls 2\n"
      "point_array 1 E_total\n"
      "point_array 1 E_layerA\n"
      "cell_array 1 surface_id\n"
      "cell_array 1 depth\n"
      "cell_array 1 area_m2\n"
      "field units\n"
      "field scene\n"
      "field iteration\n"
      "field convergence_ratio\n"
      "field layer_names\n";
  EXPECT_EQ(test::read_text(listing), expected);
}

}  // namespace
}  // namespace imrad
