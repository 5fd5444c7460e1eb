#include "io/vtk/vtk_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "io/output/interrupt_cleanup.hpp"
#include "io/output/temp_name.hpp"
#include "io/output/write_failure.hpp"
#include "io/output/xml_text.hpp"

// The .vtm index is written here rather than by vtkXMLMultiBlockDataWriter because that writer
// drops blocks without points or cells (VTK bug 15942 work-around), which would shift block
// indices and lose layer names; every block here gets its own .vtu, empty or not.

namespace imrad {
namespace {

void check_block(const PolygonMeshBlock& block) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("write_vtm: block '" + block.name + "': " + what);
  };
  if (!block.cell_offsets.empty()) {
    if (block.cell_offsets.front() != 0) fail("cell_offsets must start at 0");
    for (std::size_t c = 1; c < block.cell_offsets.size(); ++c) {
      if (block.cell_offsets[c] - block.cell_offsets[c - 1] < 3) fail("a cell has < 3 points");
    }
    if (static_cast<std::size_t>(block.cell_offsets.back()) != block.connectivity.size()) {
      fail("cell_offsets must end at connectivity.size()");
    }
  } else if (!block.connectivity.empty()) {
    fail("connectivity without cell_offsets");
  }
  for (const int index : block.connectivity) {
    if (index < 0 || static_cast<std::size_t>(index) >= block.points.size()) {
      fail("connectivity index " + std::to_string(index) + " out of range");
    }
  }
  for (const NamedArray& array : block.point_arrays) {
    if (array.values.size() != block.points.size()) fail("point array '" + array.name + "' size");
  }
  for (const NamedArray& array : block.cell_arrays) {
    if (array.values.size() != block.cell_count()) fail("cell array '" + array.name + "' size");
  }
}

vtkSmartPointer<vtkAbstractArray> make_array(const NamedArray& array) {
  if (array.integer) {
    auto out = vtkSmartPointer<vtkIntArray>::New();
    out->SetName(array.name.c_str());
    out->SetNumberOfValues(static_cast<vtkIdType>(array.values.size()));
    for (std::size_t i = 0; i < array.values.size(); ++i) {
      const double v = array.values[i];
      if (!(std::abs(v) <= std::numeric_limits<int>::max())) {
        throw std::invalid_argument("write_vtm: integer array '" + array.name +
                                    "' holds a value out of int range");
      }
      out->SetValue(static_cast<vtkIdType>(i), static_cast<int>(std::lround(v)));
    }
    return out;
  }
  auto out = vtkSmartPointer<vtkDoubleArray>::New();
  out->SetName(array.name.c_str());
  out->SetNumberOfValues(static_cast<vtkIdType>(array.values.size()));
  for (std::size_t i = 0; i < array.values.size(); ++i) {
    out->SetValue(static_cast<vtkIdType>(i), array.values[i]);
  }
  return out;
}

void add_field_data(vtkFieldData* field, const ResultFieldData& data) {
  vtkNew<vtkStringArray> units;
  units->SetName("units");
  units->InsertNextValue(data.units);
  field->AddArray(units);
  vtkNew<vtkStringArray> scene;
  scene->SetName("scene");
  scene->InsertNextValue(data.scene);
  field->AddArray(scene);
  vtkNew<vtkIntArray> iteration;
  iteration->SetName("iteration");
  iteration->InsertNextValue(data.iteration);
  field->AddArray(iteration);
  vtkNew<vtkDoubleArray> ratio;
  ratio->SetName("convergence_ratio");
  ratio->InsertNextValue(data.convergence_ratio);
  field->AddArray(ratio);
  vtkNew<vtkStringArray> layers;
  layers->SetName("layer_names");
  for (const std::string& name : data.layer_names) layers->InsertNextValue(name);
  field->AddArray(layers);
}

vtkSmartPointer<vtkUnstructuredGrid> make_grid(const PolygonMeshBlock& block,
                                               const ResultFieldData& data) {
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(block.points.size()));
  for (std::size_t i = 0; i < block.points.size(); ++i) {
    const Vec3& p = block.points[i];
    points->SetPoint(static_cast<vtkIdType>(i), p.x(), p.y(), p.z());
  }
  grid->SetPoints(points);

  vtkNew<vtkIdTypeArray> offsets;
  offsets->SetNumberOfValues(static_cast<vtkIdType>(std::max<std::size_t>(
      block.cell_offsets.size(), 1)));  // VTK wants a leading 0 even for no cells
  offsets->SetValue(0, 0);
  for (std::size_t c = 0; c < block.cell_offsets.size(); ++c) {
    offsets->SetValue(static_cast<vtkIdType>(c), block.cell_offsets[c]);
  }
  vtkNew<vtkIdTypeArray> connectivity;
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(block.connectivity.size()));
  for (std::size_t i = 0; i < block.connectivity.size(); ++i) {
    connectivity->SetValue(static_cast<vtkIdType>(i), block.connectivity[i]);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  grid->SetCells(VTK_POLYGON, cells);

  for (const NamedArray& array : block.point_arrays) {
    grid->GetPointData()->AddArray(make_array(array));
  }
  for (const NamedArray& array : block.cell_arrays) {
    grid->GetCellData()->AddArray(make_array(array));
  }
  add_field_data(grid->GetFieldData(), data);
  return grid;
}

// "<index>_<block>.vtu", with characters unsafe in file names replaced by '_'.
std::string piece_file_name(std::size_t index, const std::string& block_name) {
  std::string safe;
  for (const char c : block_name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    safe += ok ? c : '_';
  }
  return std::to_string(index) + "_" + safe + ".vtu";
}

void write_piece(vtkUnstructuredGrid* grid, const std::filesystem::path& path) {
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();  // raw appended bytes: smaller and faster than base64
  writer->SetCompressorTypeToZLib();
  writer->SetHeaderTypeToUInt64();  // pieces over 4 GiB stay readable
  // VTK reports a failed write (a full disk among others) by its error code, and prints it;
  // the caller's one line says it instead.
  const bool display = vtkObject::GetGlobalWarningDisplay() != 0;
  vtkObject::GlobalWarningDisplayOff();
  errno = 0;
  const int written = writer->Write();
  const unsigned long error = writer->GetErrorCode();
  vtkObject::SetGlobalWarningDisplay(display ? 1 : 0);
  if (written != 1 || error != vtkErrorCode::NoError)
    throw write_failure(path, error == vtkErrorCode::OutOfDiskSpaceError
                                  ? std::make_error_code(std::errc::no_space_on_device)
                                  : last_write_error());
}

// VTK XML ASCII string arrays: each string as its byte values, terminated by 0.
std::string ascii_strings(const std::vector<std::string>& strings) {
  std::string out;
  for (const std::string& s : strings) {
    for (const char c : s) out += std::to_string(static_cast<unsigned char>(c)) + " ";
    out += "0 ";
  }
  return out;
}

std::string format_double(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string field_data_xml(const ResultFieldData& data) {
  const auto array = [](const char* type, const char* name, std::size_t tuples,
                        const std::string& values) {
    return std::string("    <Array type=\"") + type + "\" Name=\"" + name + "\" NumberOfTuples=\"" +
           std::to_string(tuples) + "\" format=\"ascii\">\n      " + values + "\n    </Array>\n";
  };
  std::string out = "  <FieldData>\n";
  out += array("String", "units", 1, ascii_strings({data.units}));
  out += array("String", "scene", 1, ascii_strings({data.scene}));
  out += array("Int32", "iteration", 1, std::to_string(data.iteration));
  out += array("Float64", "convergence_ratio", 1, format_double(data.convergence_ratio));
  out += array("String", "layer_names", data.layer_names.size(), ascii_strings(data.layer_names));
  out += "  </FieldData>\n";
  return out;
}

std::string vtm_text(const MultiBlockResult& result, const std::string& pieces_dir,
                     const std::vector<std::string>& piece_names) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n"
      "  <vtkMultiBlockDataSet>\n";
  for (std::size_t i = 0; i < result.blocks.size(); ++i) {
    out += "    <DataSet index=\"" + std::to_string(i) + "\" name=\"" +
           xml_attribute(result.blocks[i].name) + "\" file=\"" +
           xml_attribute(pieces_dir + "/" + piece_names[i]) + "\"/>\n";
  }
  out += "  </vtkMultiBlockDataSet>\n";
  out += field_data_xml(result.field_data);
  out += "</VTKFile>\n";
  return out;
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw write_failure(path);
}

// Moves the freshly written pieces folder and .vtm from `staging` into place. The old pieces
// folder is renamed away (not deleted) until the new one is in, and the .vtm comes last, so a
// reader sees either the old or the new result except for the instant between two renames.
void publish(const std::filesystem::path& staging, const std::filesystem::path& vtm_path,
             const std::filesystem::path& pieces_path) {
  const std::filesystem::path staged_pieces = staging / pieces_path.filename();
  const std::filesystem::path staged_vtm = staging / vtm_path.filename();
  std::filesystem::path old_pieces;
  if (std::filesystem::exists(std::filesystem::symlink_status(pieces_path))) {
    old_pieces = temporary_sibling(pieces_path, "old");
    std::filesystem::rename(pieces_path, old_pieces);
  }
  try {
    std::filesystem::rename(staged_pieces, pieces_path);
  } catch (...) {
    std::error_code ignored;
    if (!old_pieces.empty()) std::filesystem::rename(old_pieces, pieces_path, ignored);
    throw;
  }
  std::filesystem::rename(staged_vtm, vtm_path);
  std::error_code ignored;  // leftovers of the old result do not make the new one invalid
  if (!old_pieces.empty()) std::filesystem::remove_all(old_pieces, ignored);
  std::filesystem::remove_all(staging, ignored);
}

}  // namespace

void write_vtm(const MultiBlockResult& result, const std::filesystem::path& vtm_path) {
  if (vtm_path.stem().empty()) {
    throw std::invalid_argument("write_vtm: '" + vtm_path.string() + "' names no file");
  }
  for (const PolygonMeshBlock& block : result.blocks) check_block(block);

  create_parent_directories(vtm_path);
  const std::string pieces_dir = vtm_path.stem().string();
  const std::filesystem::path pieces_path = vtm_path.parent_path() / pieces_dir;
  const std::filesystem::path staging = temporary_sibling(vtm_path, "tmp");
  const TemporaryInFlight in_flight(staging);
  try {
    std::filesystem::create_directories(staging / pieces_dir);
    std::vector<std::string> piece_names;
    for (std::size_t i = 0; i < result.blocks.size(); ++i) {
      piece_names.push_back(piece_file_name(i, result.blocks[i].name));
      const auto grid = make_grid(result.blocks[i], result.field_data);
      write_piece(grid, staging / pieces_dir / piece_names.back());
    }
    write_text_file(staging / vtm_path.filename(), vtm_text(result, pieces_dir, piece_names));
    publish(staging, vtm_path, pieces_path);
  } catch (const std::filesystem::filesystem_error& e) {
    std::error_code ignored;
    std::filesystem::remove_all(staging, ignored);
    throw write_failure(vtm_path, e.code());  // the file the user asked for, not its staging
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove_all(staging, ignored);
    throw;
  }
}

}  // namespace imrad
