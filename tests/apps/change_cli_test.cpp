// imrad solve --save-state and imrad change end to end: a change applied to a saved state
// writes the results imrad solve writes for the scene with that change in its "changes" list
// (the same arrays, bit for bit: the state round-trips exactly and the solver is
// deterministic), several changes in a row included; a bad --op or a file that is not a state
// exits 2 with one line naming the problem.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>

#include <map>
#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"

namespace imrad {
namespace {

using testing::read_file;
using testing::run_imrad;
using testing::scratch_dir;
using testing::write_file;

const std::string kScene = std::string(IMRAD_SOURCE_DIR) + "/data/scenes/occluder.json";

// Every point and cell array of every block of a .vtm, by "block/array".
std::map<std::string, std::vector<double>> arrays_of(const std::filesystem::path& vtm) {
  auto reader = vtkSmartPointer<vtkXMLMultiBlockDataReader>::New();
  reader->SetFileName(vtm.string().c_str());
  reader->Update();
  std::map<std::string, std::vector<double>> out;
  auto* mb = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
  if (mb == nullptr) return out;
  for (unsigned b = 0; b < mb->GetNumberOfBlocks(); ++b) {
    auto* grid = vtkUnstructuredGrid::SafeDownCast(mb->GetBlock(b));
    if (grid == nullptr) continue;
    const std::string block = mb->GetMetaData(b)->Get(vtkCompositeDataSet::NAME());
    for (vtkDataSetAttributes* data : {static_cast<vtkDataSetAttributes*>(grid->GetPointData()),
                                       static_cast<vtkDataSetAttributes*>(grid->GetCellData())})
      for (int a = 0; a < data->GetNumberOfArrays(); ++a) {
        vtkDataArray* array = data->GetArray(a);
        if (array == nullptr) continue;
        std::vector<double>& v = out[block + "/" + array->GetName()];
        for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
          for (int c = 0; c < array->GetNumberOfComponents(); ++c)
            v.push_back(array->GetComponent(i, c));
      }
    std::vector<double>& points = out[block + "/points"];
    for (vtkIdType i = 0; i < grid->GetNumberOfPoints(); ++i) {
      double p[3];
      grid->GetPoint(i, p);
      points.insert(points.end(), p, p + 3);
    }
  }
  return out;
}

void expect_same_results(const std::filesystem::path& a, const std::filesystem::path& b) {
  for (const char* file : {"result.vtm", "interaction_meshes.vtm"}) {
    const auto x = arrays_of(a / file), y = arrays_of(b / file);
    ASSERT_FALSE(x.empty()) << a / file;
    ASSERT_EQ(x.size(), y.size()) << file;
    for (const auto& [name, values] : x) {
      ASSERT_TRUE(y.contains(name)) << name;
      const std::vector<double>& other = y.at(name);
      ASSERT_EQ(values.size(), other.size()) << name;
      // Equal up to 1e-9 relative: in fact bit for bit, the same computation on the same state.
      for (std::size_t i = 0; i < values.size(); ++i)
        ASSERT_NEAR(values[i], other[i], 1e-9 * (1.0 + std::abs(values[i])))
            << name << "[" << i << "]";
    }
  }
  const auto sa = nlohmann::json::parse(read_file(a / "stats.json"));
  const auto sb = nlohmann::json::parse(read_file(b / "stats.json"));
  for (const char* key :
       {"iterations", "patches", "sample_points", "interaction_meshes", "convergence_ratio"})
    EXPECT_EQ(sa[key], sb[key]) << key;
  ASSERT_EQ(sa["changes"].size(), sb["changes"].size());
  for (std::size_t i = 0; i < sa["changes"].size(); ++i) {
    EXPECT_EQ(sa["changes"][i]["op"], sb["changes"][i]["op"]);
    EXPECT_EQ(sa["changes"][i]["iterations"], sb["changes"][i]["iterations"]);
  }
}

// The occluder scene with `changes` as its changes list, in `dir`.
std::filesystem::path scene_with_changes(const std::filesystem::path& dir, const std::string& name,
                                         const std::vector<std::string>& changes) {
  auto scene = nlohmann::ordered_json::parse(read_file(kScene));
  scene["changes"] = nlohmann::ordered_json::array();
  for (const std::string& c : changes) scene["changes"].push_back(nlohmann::ordered_json::parse(c));
  write_file(dir / name, scene.dump(2));
  return dir / name;
}

// Built by appending: "'" + p.string() trips GCC 12's -Wrestrict false positive.
std::string shell_quoted(const std::filesystem::path& p) {
  std::string quoted_path(1, '\'');
  quoted_path.append(p.string()).push_back('\'');
  return quoted_path;
}

TEST(ChangeCli, ChangesOnASavedStateEqualTheSceneWithThoseChanges) {
  const auto dir = scratch_dir("change_equal");
  const std::string c1 = R"({"op": "set_reflectance", "layer": "floor", "value": 0.3})";
  const std::string c2 = R"({"op": "remove", "layer": "occluder"})";
  const std::string c3 = R"({"op": "lumens", "luminaire": "bulb", "lumens": 6000})";
  const auto state = dir / "occluder.state";
  auto r = run_imrad("solve " + shell_quoted(kScene) + " -o " + shell_quoted(dir / "solved") +
                         " --quiet --save-state " + shell_quoted(state),
                     dir);
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(state));

  // Two changes in a row, the state saved over itself in between.
  r = run_imrad("change " + shell_quoted(state) + " --op '" + c1 + "' -o " +
                    shell_quoted(dir / "after1") + " --quiet --save-state " + shell_quoted(state),
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  r = run_imrad("change " + shell_quoted(state) + " --op '" + c2 + "' -o " +
                    shell_quoted(dir / "after2") + " --quiet --threads 1 --save-state " +
                    shell_quoted(dir / "after2.state"),
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  // A state saved by solve with changes continues as well.
  r = run_imrad("solve " + shell_quoted(scene_with_changes(dir, "s12.json", {c1, c2})) + " -o " +
                    shell_quoted(dir / "ref2") + " --quiet --save-state " +
                    shell_quoted(dir / "ref2.state"),
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_imrad("change " + shell_quoted(dir / "after2.state") + " --op '" + c3 + "' -o " +
                    shell_quoted(dir / "after3") + " --quiet",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_imrad("change " + shell_quoted(dir / "ref2.state") + " --op '" + c3 + "' -o " +
                    shell_quoted(dir / "after3_ref2") + " --quiet",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;

  r = run_imrad("solve " + shell_quoted(scene_with_changes(dir, "s1.json", {c1})) + " -o " +
                    shell_quoted(dir / "ref1") + " --quiet",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_imrad("solve " + shell_quoted(scene_with_changes(dir, "s123.json", {c1, c2, c3})) +
                    " -o " + shell_quoted(dir / "ref3") + " --quiet",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;

  expect_same_results(dir / "after1", dir / "ref1");
  expect_same_results(dir / "after2", dir / "ref2");
  expect_same_results(dir / "after3", dir / "ref3");
  expect_same_results(dir / "after3_ref2", dir / "ref3");
  // The change's own time series: one step.
  const std::string pvd = read_file(dir / "after1" / "solve.pvd");
  std::size_t steps = 0;
  for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos;
       at = pvd.find("<DataSet", at + 1))
    ++steps;
  EXPECT_EQ(steps, 1u) << pvd;
  const auto stats = nlohmann::json::parse(read_file(dir / "after1" / "stats.json"));
  ASSERT_EQ(stats["changes"].size(), 1u);
  EXPECT_EQ(stats["changes"][0]["op"], "set_reflectance");
  for (const char* key : {"correction_s", "propagation_s", "iterations"})
    EXPECT_TRUE(stats["changes"][0].contains(key)) << key;
}

TEST(ChangeCli, BadInputExitsTwoWithOneLine) {
  const auto dir = scratch_dir("change_errors");
  const auto state = dir / "s.state";
  auto r = run_imrad("solve " + shell_quoted(kScene) + " -o " + shell_quoted(dir / "solved") +
                         " --quiet --save-state " + shell_quoted(state),
                     dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_imrad("change " + shell_quoted(state) +
                    R"( --op '{"op": "set_reflectance", "layer": "walls", "value": 0.5}' -o )" +
                    shell_quoted(dir / "x"),
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(
      r.err,
      "imrad: --op: /layer: no layer 'walls' at this point (layers: bulb, floor, occluder)\n");
  r = run_imrad("change " + shell_quoted(state) + R"( --op '{"op": "set_reflectance"' -o )" +
                    shell_quoted(dir / "x"),
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("imrad: --op:1:", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("invalid JSON"), std::string::npos) << r.err;
  r = run_imrad("change " + shell_quoted(kScene) +
                    R"( --op '{"op": "remove", "layer": "occluder"}' -o )" +
                    shell_quoted(dir / "x"),
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "imrad: " + kScene +
                       ": not an imrad state file (written by imrad solve --save-state)\n");
  // A removed layer cannot be changed later: the earlier changes are replayed for names.
  r = run_imrad("change " + shell_quoted(state) +
                    R"( --op '{"op": "remove", "layer": "occluder"}' -o )" +
                    shell_quoted(dir / "removed") + " --quiet --save-state " + shell_quoted(state),
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_imrad("change " + shell_quoted(state) +
                    R"( --op '{"op": "set_reflectance", "layer": "occluder", "value": 0.1}' -o )" +
                    shell_quoted(dir / "x"),
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "imrad: --op: /layer: no layer 'occluder' at this point (layers: bulb, floor)\n");
  // Missing --op is a usage error.
  r = run_imrad("change " + shell_quoted(state) + " -o " + shell_quoted(dir / "x"), dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--op"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace imrad
