#include "io/vtk/vtk_writer.hpp"

#include <gtest/gtest.h>
#include <vtkCellData.h>
#include <vtkCellType.h>
#include <vtkCompositeDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkInformation.h>
#include <vtkIntArray.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "tests/io/temp_dir.hpp"
#include "tests/io/vtk/sample_result.hpp"

namespace imrad {
namespace {

using test::list_dir;

vtkSmartPointer<vtkMultiBlockDataSet> read_vtm(const std::filesystem::path& path) {
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0);
  vtkSmartPointer<vtkMultiBlockDataSet> out =
      vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  return out;
}

std::string block_name(vtkMultiBlockDataSet* mb, unsigned i) {
  if (!mb->HasMetaData(i)) return "";
  const char* name = mb->GetMetaData(i)->Get(vtkCompositeDataSet::NAME());
  return name ? name : "";
}

std::vector<std::string> strings_of(vtkFieldData* field, const char* name) {
  auto* array = vtkStringArray::SafeDownCast(field->GetAbstractArray(name));
  std::vector<std::string> out;
  if (!array) return out;
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i) out.push_back(array->GetValue(i));
  return out;
}

// Field data of SPEC.md §4, on the multiblock and on each block alike.
void expect_field_data(vtkFieldData* field, const ResultFieldData& expected) {
  ASSERT_NE(field, nullptr);
  EXPECT_EQ(strings_of(field, "units"), std::vector<std::string>{expected.units});
  EXPECT_EQ(strings_of(field, "scene"), std::vector<std::string>{expected.scene});
  EXPECT_EQ(strings_of(field, "layer_names"), expected.layer_names);
  auto* iteration = vtkIntArray::SafeDownCast(field->GetAbstractArray("iteration"));
  ASSERT_NE(iteration, nullptr);
  ASSERT_EQ(iteration->GetNumberOfValues(), 1);
  EXPECT_EQ(iteration->GetValue(0), expected.iteration);
  auto* ratio = vtkDoubleArray::SafeDownCast(field->GetAbstractArray("convergence_ratio"));
  ASSERT_NE(ratio, nullptr);
  ASSERT_EQ(ratio->GetNumberOfValues(), 1);
  EXPECT_EQ(ratio->GetValue(0), expected.convergence_ratio);  // %.17g round-trips exactly
}

// Arrays come back with the same type and bit-identical values (binary, lossless zlib).
void expect_arrays(vtkDataSetAttributes* data, const std::vector<NamedArray>& expected) {
  ASSERT_EQ(data->GetNumberOfArrays(), static_cast<int>(expected.size()));
  for (const NamedArray& array : expected) {
    vtkDataArray* got = data->GetArray(array.name.c_str());
    ASSERT_NE(got, nullptr) << array.name;
    if (array.integer) {
      EXPECT_NE(vtkIntArray::SafeDownCast(got), nullptr) << array.name << " should be Int32";
    } else {
      EXPECT_NE(vtkDoubleArray::SafeDownCast(got), nullptr) << array.name << " should be Float64";
    }
    ASSERT_EQ(got->GetNumberOfTuples(), static_cast<vtkIdType>(array.values.size()));
    ASSERT_EQ(got->GetNumberOfComponents(), 1);
    for (std::size_t i = 0; i < array.values.size(); ++i) {
      EXPECT_EQ(got->GetTuple1(static_cast<vtkIdType>(i)), array.values[i]) << array.name << i;
    }
  }
}

void expect_block(vtkUnstructuredGrid* grid, const PolygonMeshBlock& block,
                  const ResultFieldData& field) {
  ASSERT_NE(grid, nullptr) << block.name;
  ASSERT_EQ(grid->GetNumberOfPoints(), static_cast<vtkIdType>(block.points.size()));
  EXPECT_EQ(grid->GetPoints()->GetDataType(), VTK_DOUBLE);
  for (std::size_t i = 0; i < block.points.size(); ++i) {
    double p[3];
    grid->GetPoint(static_cast<vtkIdType>(i), p);
    EXPECT_EQ(p[0], block.points[i].x());
    EXPECT_EQ(p[1], block.points[i].y());
    EXPECT_EQ(p[2], block.points[i].z());
  }
  ASSERT_EQ(grid->GetNumberOfCells(), static_cast<vtkIdType>(block.cell_count()));
  for (std::size_t c = 0; c < block.cell_count(); ++c) {
    EXPECT_EQ(grid->GetCellType(static_cast<vtkIdType>(c)), VTK_POLYGON);
    vtkNew<vtkIdList> ids;
    grid->GetCellPoints(static_cast<vtkIdType>(c), ids);
    std::vector<int> got;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      got.push_back(static_cast<int>(ids->GetId(k)));
    }
    const std::vector<int> want(block.connectivity.begin() + block.cell_offsets[c],
                                block.connectivity.begin() + block.cell_offsets[c + 1]);
    EXPECT_EQ(got, want) << block.name << " cell " << c;
  }
  expect_arrays(grid->GetPointData(), block.point_arrays);
  expect_arrays(grid->GetCellData(), block.cell_arrays);
  expect_field_data(grid->GetFieldData(), field);
}

void expect_result(const std::filesystem::path& vtm, const MultiBlockResult& result) {
  auto mb = read_vtm(vtm);
  ASSERT_NE(mb, nullptr);
  ASSERT_EQ(mb->GetNumberOfBlocks(), result.blocks.size());
  for (unsigned i = 0; i < result.blocks.size(); ++i) {
    EXPECT_EQ(block_name(mb, i), result.blocks[i].name);
    expect_block(vtkUnstructuredGrid::SafeDownCast(mb->GetBlock(i)), result.blocks[i],
                 result.field_data);
  }
  expect_field_data(mb->GetFieldData(), result.field_data);
}

TEST(VtkWriter, RoundTripsBlocksCellsArraysAndFieldData) {
  test::TempDir dir;
  const MultiBlockResult result = test::sample_result();
  write_vtm(result, dir.path() / "result.vtm");
  expect_result(dir.path() / "result.vtm", result);
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"result", "result.vtm"}));
  EXPECT_EQ(list_dir(dir.path() / "result"),
            (std::vector<std::string>{"0_floor.vtu", "1_walls.vtu"}));
}

TEST(VtkWriter, EmptyBlockKeepsItsIndexNameAndArrays) {
  test::TempDir dir;
  MultiBlockResult result = test::sample_result();
  PolygonMeshBlock empty;
  empty.name = "no cells here";
  empty.point_arrays = {{"E_total", {}, false}};
  empty.cell_arrays = {{"depth", {}, true}};
  result.blocks.insert(result.blocks.begin() + 1, empty);  // in the middle: indices must hold
  write_vtm(result, dir.path() / "r.vtm");
  expect_result(dir.path() / "r.vtm", result);
  EXPECT_EQ(list_dir(dir.path() / "r"),
            (std::vector<std::string>{"0_floor.vtu", "1_no_cells_here.vtu", "2_walls.vtu"}));
}

TEST(VtkWriter, ResultWithoutBlocksIsValid) {
  test::TempDir dir;
  MultiBlockResult result;
  result.field_data.scene = "";
  write_vtm(result, dir.path() / "none.vtm");
  expect_result(dir.path() / "none.vtm", result);
}

TEST(VtkWriter, OverwriteReplacesPiecesAndLeavesNoTemporaries) {
  test::TempDir dir;
  MultiBlockResult first = test::sample_result();
  first.blocks.push_back(first.blocks[0]);
  first.blocks.back().name = "extra";
  write_vtm(first, dir.path() / "out" / "result.vtm");  // also creates out/
  EXPECT_EQ(list_dir(dir.path() / "out" / "result").size(), 3u);

  MultiBlockResult second = test::sample_result();
  second.field_data.iteration = 43;
  second.blocks[0].point_arrays[0].values[2] = -1.0;
  write_vtm(second, dir.path() / "out" / "result.vtm");
  expect_result(dir.path() / "out" / "result.vtm", second);
  EXPECT_EQ(list_dir(dir.path() / "out"), (std::vector<std::string>{"result", "result.vtm"}));
  // The old "2_extra.vtu" went with the old pieces folder.
  EXPECT_EQ(list_dir(dir.path() / "out" / "result"),
            (std::vector<std::string>{"0_floor.vtu", "1_walls.vtu"}));
}

TEST(VtkWriter, InvalidBlockThrowsAndLeavesPreviousResult) {
  test::TempDir dir;
  const MultiBlockResult good = test::sample_result();
  write_vtm(good, dir.path() / "result.vtm");

  MultiBlockResult bad = test::sample_result();
  bad.blocks[1].connectivity.back() = 99;  // no such point
  EXPECT_THROW(write_vtm(bad, dir.path() / "result.vtm"), std::invalid_argument);
  MultiBlockResult short_array = test::sample_result();
  short_array.blocks[0].cell_arrays[2].values.pop_back();
  EXPECT_THROW(write_vtm(short_array, dir.path() / "result.vtm"), std::invalid_argument);
  MultiBlockResult huge_id = test::sample_result();  // fails mid-write, after staging began
  huge_id.blocks[1].cell_arrays[0].values[1] = 1e12;
  EXPECT_THROW(write_vtm(huge_id, dir.path() / "result.vtm"), std::invalid_argument);

  expect_result(dir.path() / "result.vtm", good);
  EXPECT_EQ(list_dir(dir.path()), (std::vector<std::string>{"result", "result.vtm"}));
}

}  // namespace
}  // namespace imrad
