#include "viz/base/array_choice.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "viz/base/array_units.hpp"

namespace imrad {
namespace {

// The arrays imrad writes for a two-band scene lit by "bulb" and reflected by "floor".
ArrayCatalog sample_catalog() {
  ArrayCatalog catalog;
  catalog.point_arrays = {"E_total", "E_bulb",        "E_floor",
                          "L_cd_m2", "E_total_460nm", "E_total_550nm"};
  catalog.cell_arrays = {"surface_id", "layer_id", "depth", "area_m2", "samples", "residue_lm"};
  catalog.layer_names = {"floor", "occluder", "bulb"};
  return catalog;
}

std::string error_of(const std::optional<std::string>& array,
                     const std::optional<std::string>& layer) {
  try {
    choose_color_array(sample_catalog(), array, layer, "out/result.vtm");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ArrayChoice, DefaultsToTotalIlluminance) {
  EXPECT_EQ(choose_color_array(sample_catalog(), std::nullopt, std::nullopt, "f"),
            (ColorArray{"E_total", ArrayAssociation::point}));
}

TEST(ArrayChoice, LayerColoursByThatLayersContribution) {
  EXPECT_EQ(choose_color_array(sample_catalog(), std::nullopt, "bulb", "f"),
            (ColorArray{"E_bulb", ArrayAssociation::point}));
  // --array wins for the colour; --layer still has to name a lit layer.
  EXPECT_EQ(choose_color_array(sample_catalog(), "depth", "floor", "f"),
            (ColorArray{"depth", ArrayAssociation::cell}));
}

TEST(ArrayChoice, CellArraysAreFoundToo) {
  EXPECT_EQ(choose_color_array(sample_catalog(), "samples", std::nullopt, "f"),
            (ColorArray{"samples", ArrayAssociation::cell}));
}

TEST(ArrayChoice, UnknownNamesListWhatThereIs) {
  const std::string array = error_of("E_sun", std::nullopt);
  EXPECT_EQ(array,
            "--array E_sun: no such array in out/result.vtm (available: E_total, E_bulb, "
            "E_floor, L_cd_m2, E_total_460nm, E_total_550nm, surface_id, layer_id, depth, "
            "area_m2, samples, residue_lm)");
  EXPECT_EQ(error_of(std::nullopt, "sky"),
            "--layer sky: out/result.vtm has no such layer (layers with an E_<layer> array: "
            "floor, bulb)");
  // A layer of the scene that has not shot light has no E_<layer> array yet.
  EXPECT_EQ(error_of(std::nullopt, "occluder"),
            "--layer occluder: out/result.vtm has no light from that layer (layers with an "
            "E_<layer> array: floor, bulb)");
}

TEST(ArrayChoice, LitLayersWithoutLayerNamesComeFromTheArrays) {
  ArrayCatalog catalog = sample_catalog();
  catalog.layer_names.clear();
  EXPECT_EQ(lit_layers(catalog), (std::vector<std::string>{"bulb", "floor"}));
}

TEST(ArrayChoice, ArraysToStepThroughArePointThenCell) {
  const std::vector<ColorArray> arrays = colorable_arrays(sample_catalog());
  ASSERT_EQ(arrays.size(), 12U);
  EXPECT_EQ(arrays.front(), (ColorArray{"E_total", ArrayAssociation::point}));
  EXPECT_EQ(arrays[6], (ColorArray{"surface_id", ArrayAssociation::cell}));
}

TEST(ArrayUnits, TitlesCarryTheUnit) {
  EXPECT_EQ(scalar_bar_title("E_total", false), "E_total [lux]");
  EXPECT_EQ(scalar_bar_title("E_bulb", true), "E_bulb [lux] (log)");
  EXPECT_EQ(scalar_bar_title("E_total_550nm", false), "E_total_550nm [lux]");
  EXPECT_EQ(scalar_bar_title("L_cd_m2", false), "L_cd_m2 [cd/m\u00b2]");
  EXPECT_EQ(scalar_bar_title("area_m2", false), "area_m2 [m\u00b2]");
  EXPECT_EQ(scalar_bar_title("residue_lm", false), "residue_lm [lm]");
  EXPECT_EQ(scalar_bar_title("depth", false), "depth");
  EXPECT_EQ(scalar_bar_title("samples", false), "samples");
}

}  // namespace
}  // namespace imrad
