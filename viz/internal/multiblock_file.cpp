#include "viz/internal/multiblock_file.hpp"

#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkXMLMultiBlockDataReader.h>

#include <algorithm>

#include "io/input_error.hpp"
#include "viz/base/vtk_errors.hpp"

namespace imrad::viz {
namespace {

void flatten(vtkMultiBlockDataSet* multi, std::vector<Block>& out) {
  for (unsigned int i = 0; i < multi->GetNumberOfBlocks(); ++i) {
    vtkDataObject* child = multi->GetBlock(i);
    std::string name = "block " + std::to_string(out.size());
    if (multi->HasMetaData(i) && multi->GetMetaData(i)->Has(vtkCompositeDataSet::NAME())) {
      name = multi->GetMetaData(i)->Get(vtkCompositeDataSet::NAME());
    }
    if (auto* nested = vtkMultiBlockDataSet::SafeDownCast(child)) {
      flatten(nested, out);
    } else if (auto* data = vtkDataSet::SafeDownCast(child)) {
      out.push_back({name, data});
    }
  }
}

void add_names(vtkFieldData* arrays, std::vector<std::string>& names) {
  for (int i = 0; i < arrays->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* array = arrays->GetAbstractArray(i);
    // Only numeric arrays can colour; skip unnamed ones too.
    if (array == nullptr || array->GetName() == nullptr || !vtkDataArray::SafeDownCast(array)) {
      continue;
    }
    const std::string name = array->GetName();
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
}

std::vector<std::string> layer_names(vtkFieldData* field) {
  std::vector<std::string> names;
  if (field == nullptr) return names;
  auto* array = vtkStringArray::SafeDownCast(field->GetAbstractArray("layer_names"));
  if (array == nullptr) return names;
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i) names.push_back(array->GetValue(i));
  return names;
}

}  // namespace

const Block* MultiblockFile::find_block(const std::string& name) const {
  for (const Block& block : blocks) {
    if (block.name == name) return &block;
  }
  return nullptr;
}

Bounds3 MultiblockFile::bounds() const {
  Bounds3 box{Vec3::Constant(1.0), Vec3::Constant(-1.0)};  // invalid until a block adds points
  bool any = false;
  for (const Block& block : blocks) {
    if (block.data->GetNumberOfPoints() == 0) continue;
    double b[6];
    block.data->GetBounds(b);
    const Vec3 lo(b[0], b[2], b[4]), hi(b[1], b[3], b[5]);
    box.min = any ? box.min.cwiseMin(lo) : lo;
    box.max = any ? box.max.cwiseMax(hi) : hi;
    any = true;
  }
  return box;
}

ValueStats MultiblockFile::stats(const ColorArray& color) const {
  ValueStats stats;
  for (const Block& block : blocks) {
    vtkDataArray* array = find_array(block.data, color);
    if (array == nullptr) continue;
    for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i) stats.add(array->GetTuple1(i));
  }
  return stats;
}

vtkDataArray* find_array(vtkDataSet* data, const ColorArray& array) {
  vtkFieldData* arrays = array.association == ArrayAssociation::point
                             ? static_cast<vtkFieldData*>(data->GetPointData())
                             : static_cast<vtkFieldData*>(data->GetCellData());
  return arrays->GetArray(array.name.c_str());
}

MultiblockFile read_multiblock(const std::filesystem::path& vtm_path) {
  const std::string name = vtm_path.string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(vtm_path, ec)) throw InputError(name + ": no such file");
  vtkNew<vtkXMLMultiBlockDataReader> reader;
  vtkNew<ErrorCollector> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetReaderErrorObserver(errors);
  reader->SetParserErrorObserver(errors);
  if (reader->CanReadFile(name.c_str()) == 0) {
    throw InputError(name + ": not a VTK multiblock (.vtm) file");
  }
  reader->SetFileName(name.c_str());
  std::string problem;
  {
    CapturedVtkOutput captured;  // the first message becomes the one line below
    reader->Update();
    problem = errors->has_error() ? errors->first_error() : captured.first_message();
  }
  auto* multi = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!problem.empty() || multi == nullptr) {
    throw InputError(name + ": cannot be read: " +
                     (problem.empty() ? std::string("no multiblock inside") : problem));
  }

  MultiblockFile file;
  file.path = vtm_path;
  flatten(multi, file.blocks);
  for (const Block& block : file.blocks) {
    add_names(block.data->GetPointData(), file.catalog.point_arrays);
    add_names(block.data->GetCellData(), file.catalog.cell_arrays);
  }
  // layer_names is field data of the multiblock; each piece carries a copy too.
  file.catalog.layer_names = layer_names(multi->GetFieldData());
  for (std::size_t i = 0; i < file.blocks.size() && file.catalog.layer_names.empty(); ++i) {
    file.catalog.layer_names = layer_names(file.blocks[i].data->GetFieldData());
  }
  return file;
}

}  // namespace imrad::viz
