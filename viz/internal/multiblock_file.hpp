#pragma once
// Viz-private (VTK types): a result .vtm read into its leaf blocks, with block names and the
// catalogue of arrays the viewer can colour by.
#include <vtkDataSet.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <string>
#include <vector>

#include "viz/base/array_choice.hpp"
#include "viz/base/camera_preset.hpp"
#include "viz/base/color_range.hpp"

namespace imrad::viz {

struct Block {
  std::string name;  // the layer (result.vtm) or emitting layer (interaction_meshes.vtm)
  vtkSmartPointer<vtkDataSet> data;
};

struct MultiblockFile {
  std::filesystem::path path;
  std::vector<Block> blocks;  // leaves in file order, empty pieces kept
  ArrayCatalog catalog;

  const Block* find_block(const std::string& name) const;
  Bounds3 bounds() const;  // over every block with points; invalid when none has any
  ValueStats stats(const ColorArray& array) const;
};

// Throws InputError naming the file when it is not a readable VTK multiblock.
MultiblockFile read_multiblock(const std::filesystem::path& vtm_path);

// The block's array for a colour choice, null when the block lacks it.
vtkDataArray* find_array(vtkDataSet* data, const ColorArray& array);

}  // namespace imrad::viz
