#include "viz/base/view_source.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/input_error.hpp"
#include "io/output/pvd_writer.hpp"
#include "tests/viz/viz_test_support.hpp"

namespace imrad {
namespace {

namespace fs = std::filesystem;
using viz_test::ScratchDir;

// An output folder laid out as SPEC.md §4 says (file contents do not matter here).
void make_output_folder(const fs::path& dir, int steps) {
  fs::create_directories(dir / "steps");
  std::ofstream(dir / "result.vtm") << "x";
  std::ofstream(dir / "interaction_meshes.vtm") << "x";
  std::vector<PvdStep> entries;
  for (int i = 0; i < steps; ++i) {
    const std::string name = "steps/step_000" + std::to_string(i) + ".vtm";
    std::ofstream(dir / name) << "x";
    entries.push_back({static_cast<double>(i), name});
  }
  write_pvd(entries, dir / "solve.pvd");
}

std::string error_of(const fs::path& input, std::optional<int> step) {
  try {
    resolve_view_source(input, step);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ViewSource, AnOutputFolderShowsItsResultAndListsItsSteps) {
  ScratchDir dir("src");
  make_output_folder(dir.path(), 3);
  const ViewSource source = resolve_view_source(dir.path(), std::nullopt);
  EXPECT_EQ(source.result_vtm, dir.path() / "result.vtm");
  EXPECT_EQ(source.interaction_vtm, dir.path() / "interaction_meshes.vtm");
  EXPECT_EQ(source.step, -1);
  ASSERT_EQ(source.steps.size(), 3U);
  EXPECT_EQ(source.steps[2], dir.path() / "steps/step_0002.vtm");
}

TEST(ViewSource, StepPicksOneTimeStep) {
  ScratchDir dir("src");
  make_output_folder(dir.path(), 3);
  const ViewSource source = resolve_view_source(dir.path(), 1);
  EXPECT_EQ(source.step, 1);
  EXPECT_EQ(source.result_vtm, dir.path() / "steps/step_0001.vtm");
}

TEST(ViewSource, APvdShowsItsLastStepByDefault) {
  ScratchDir dir("src");
  make_output_folder(dir.path(), 2);
  const ViewSource source = resolve_view_source(dir.path() / "solve.pvd", std::nullopt);
  EXPECT_EQ(source.step, 1);
  EXPECT_EQ(source.result_vtm, dir.path() / "steps/step_0001.vtm");
  EXPECT_EQ(source.interaction_vtm, dir.path() / "interaction_meshes.vtm");
}

TEST(ViewSource, AStepVtmFindsTheInteractionMeshesOfItsOutputFolder) {
  ScratchDir dir("src");
  make_output_folder(dir.path(), 1);
  const ViewSource source = resolve_view_source(dir.path() / "steps/step_0000.vtm", std::nullopt);
  EXPECT_EQ(source.result_vtm, dir.path() / "steps/step_0000.vtm");
  EXPECT_EQ(source.interaction_vtm, dir.path() / "interaction_meshes.vtm");
}

TEST(ViewSource, BadInputNamesWhatIsWrong) {
  ScratchDir dir("src");
  make_output_folder(dir.path(), 2);
  EXPECT_NE(error_of(dir.path(), 2).find("solve.pvd has 2 steps (0..1)"), std::string::npos);
  EXPECT_NE(error_of(dir.path(), -1).find("--step -1"), std::string::npos);
  EXPECT_NE(error_of(dir.path() / "result.vtm", 0).find("--step needs an output folder"),
            std::string::npos);
  EXPECT_NE(error_of(dir.path() / "nothing", std::nullopt).find("no such file or folder"),
            std::string::npos);
  std::ofstream(dir.path() / "scene.json") << "{}";
  EXPECT_NE(error_of(dir.path() / "scene.json", std::nullopt)
                .find("expected an output folder, a .vtm or a .pvd"),
            std::string::npos);
  ScratchDir empty("empty");
  EXPECT_NE(error_of(empty.path(), std::nullopt).find("no result.vtm"), std::string::npos);
}

}  // namespace
}  // namespace imrad
