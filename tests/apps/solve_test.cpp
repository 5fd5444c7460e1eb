// imrad solve end to end: the files of SPEC.md §4 exist, read back with VTK's readers, hold
// the arrays by name, and the direct-light meshes show the occluder's shadow.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLMultiBlockDataReader.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"

namespace imrad {
namespace {

using testing::read_file;
using testing::run_imrad;
using testing::scratch_dir;

vtkSmartPointer<vtkMultiBlockDataSet> read_vtm(const std::filesystem::path& path) {
  auto reader = vtkSmartPointer<vtkXMLMultiBlockDataReader>::New();
  reader->SetFileName(path.string().c_str());
  reader->Update();
  return vtkMultiBlockDataSet::SafeDownCast(reader->GetOutput());
}

vtkUnstructuredGrid* block_named(vtkMultiBlockDataSet* mb, const std::string& name) {
  for (unsigned i = 0; i < mb->GetNumberOfBlocks(); ++i)
    if (mb->HasMetaData(i) && name == mb->GetMetaData(i)->Get(vtkCompositeDataSet::NAME()))
      return vtkUnstructuredGrid::SafeDownCast(mb->GetBlock(i));
  return nullptr;
}

const std::string kScene = std::string(IMRAD_SOURCE_DIR) + "/data/scenes/occluder.json";

TEST(Solve, OccluderSceneWritesReadableResults) {
  const auto dir = scratch_dir("solve_occ");
  const auto r =
      run_imrad("solve '" + kScene + "' -o '" + (dir / "out").string() + "' --quiet", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  const auto out = dir / "out";
  for (const char* f :
       {"result.vtm", "interaction_meshes.vtm", "stats.json", "solve.pvd", "open_in_paraview.py"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;

  auto result = read_vtm(out / "result.vtm");
  ASSERT_NE(result, nullptr);
  vtkUnstructuredGrid* floor = block_named(result, "floor");
  ASSERT_NE(floor, nullptr);
  ASSERT_GT(floor->GetNumberOfCells(), 10);
  for (const char* a : {"E_total", "E_bulb", "L_cd_m2"})
    EXPECT_NE(floor->GetPointData()->GetArray(a), nullptr) << a;
  for (const char* a : {"surface_id", "layer_id", "depth", "area_m2", "samples", "residue_lm"})
    EXPECT_NE(floor->GetCellData()->GetArray(a), nullptr) << a;
  EXPECT_NE(result->GetFieldData()->GetAbstractArray("layer_names"), nullptr);

  // The shadow of the 1 m plate at height 1 under the bulb at height 2 is the square
  // |x|, |y| < 1, and the floor's mesh is split along its edges: every cell lies on one side,
  // with one-sided values at its corners. Cells inside are dark at every corner; outside,
  // E_total = E_bulb (one source) = 2000 / d³, and L = ρ E / π with ρ = 0.5.
  vtkDataArray* e = floor->GetPointData()->GetArray("E_bulb");
  vtkDataArray* total = floor->GetPointData()->GetArray("E_total");
  vtkDataArray* lum = floor->GetPointData()->GetArray("L_cd_m2");
  int dark = 0, lit = 0;
  for (vtkIdType c = 0; c < floor->GetNumberOfCells(); ++c) {
    vtkIdList* ids = floor->GetCell(c)->GetPointIds();
    double centre[2] = {0.0, 0.0};
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      double p[3];
      floor->GetPoint(ids->GetId(k), p);
      centre[0] += p[0] / static_cast<double>(ids->GetNumberOfIds());
      centre[1] += p[1] / static_cast<double>(ids->GetNumberOfIds());
    }
    const bool umbra = std::abs(centre[0]) < 1.0 && std::abs(centre[1]) < 1.0;
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const vtkIdType i = ids->GetId(k);
      double p[3];
      floor->GetPoint(i, p);
      const double v = e->GetTuple1(i);
      EXPECT_NEAR(total->GetTuple1(i), v, 1e-9 * (1 + v));
      EXPECT_NEAR(lum->GetTuple1(i), 0.5 * v / M_PI, 1e-6 * (1 + v));
      if (umbra) {
        EXPECT_EQ(v, 0.0) << p[0] << "," << p[1];
        ++dark;
        continue;
      }
      const double d2 = p[0] * p[0] + p[1] * p[1] + 4.0;
      // Corners are computed a few tens of µm inside their cell (the limit from the inside),
      // those on the shadow's edge a few hundred, and stored as float: 1e-4 and 1e-3 relative.
      const bool on_edge =
          std::abs(std::abs(p[0]) - 1.0) < 1e-6 || std::abs(std::abs(p[1]) - 1.0) < 1e-6;
      EXPECT_NEAR(v, 1000.0 * 2.0 / std::pow(d2, 1.5), (on_edge ? 1e-3 : 1e-4) * v)
          << p[0] << "," << p[1];
      ++lit;
    }
  }
  EXPECT_GT(dark, 0);
  EXPECT_GT(lit, 0);

  auto meshes = read_vtm(out / "interaction_meshes.vtm");
  ASSERT_NE(meshes, nullptr);
  vtkUnstructuredGrid* bulb = block_named(meshes, "bulb");
  ASSERT_NE(bulb, nullptr);
  EXPECT_NE(bulb->GetPointData()->GetArray("E_bulb"), nullptr);

  const auto stats = nlohmann::json::parse(read_file(out / "stats.json"));
  for (const char* key : {"method", "input_surfaces", "layers", "iterations", "convergence_ratio",
                          "wall_s", "rays_cast", "patches", "sample_points", "interaction_meshes",
                          "links", "memory_bytes", "peak_rss_bytes", "skipped"})
    EXPECT_TRUE(stats.contains(key)) << key;
  EXPECT_EQ(stats["input_surfaces"], 2);
  EXPECT_GT(stats["rays_cast"].get<double>(), 0);
  // The occluder faces up, away from the floor below it, but the bulb lights its top.
  EXPECT_GE(stats["interaction_meshes"].get<int>(), 2);
}

TEST(Solve, ResultDoesNotDependOnThreadCount) {
  const auto dir = scratch_dir("solve_threads");
  for (const char* t : {"1", "2"}) {
    const auto r = run_imrad(
        "solve '" + kScene + "' -o '" + (dir / t).string() + "' --quiet --threads " + t, dir);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  auto a = read_vtm(dir / "1" / "result.vtm");
  auto b = read_vtm(dir / "2" / "result.vtm");
  vtkUnstructuredGrid* fa = block_named(a, "floor");
  vtkUnstructuredGrid* fb = block_named(b, "floor");
  ASSERT_EQ(fa->GetNumberOfCells(), fb->GetNumberOfCells());
  ASSERT_EQ(fa->GetNumberOfPoints(), fb->GetNumberOfPoints());
  vtkDataArray* ea = fa->GetPointData()->GetArray("E_total");
  vtkDataArray* eb = fb->GetPointData()->GetArray("E_total");
  for (vtkIdType i = 0; i < fa->GetNumberOfPoints(); ++i)
    ASSERT_EQ(ea->GetTuple1(i), eb->GetTuple1(i)) << i;  // bit for bit
}

TEST(Solve, BadInputExitsWithStatusTwoAndOneLine) {
  const auto dir = scratch_dir("solve_bad");
  testing::write_file(dir / "bad.json",
                      R"({"materials": {}, "geometry": [], "solver": {"relative_eror": 0.1}})");
  auto r = run_imrad(
      "solve '" + (dir / "bad.json").string() + "' -o '" + (dir / "o").string() + "'", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("relative_eror"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  r = run_imrad("solve '" + (dir / "missing.json").string() + "' -o '" + (dir / "o").string() + "'",
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;

  r = run_imrad("solve", dir);
  EXPECT_EQ(r.status, 2);

  r = run_imrad("probe '" + kScene + "' --points '" + (dir / "nope.csv").string() + "' -o x.csv",
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("nope.csv"), std::string::npos) << r.err;

  testing::write_file(dir / "pts.csv", "0,0,0,0,0,1\n1,2,three,0,0,1\n");
  r = run_imrad("probe '" + kScene + "' --points '" + (dir / "pts.csv").string() + "' -o x.csv",
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("pts.csv:2"), std::string::npos) << r.err;
}

// Every declared layer keeps its E_<layer> array in result.vtm and its column in the probe
// CSV, zero where it sends nothing: here a black layer, and a sky and sun shut out of a
// closed room.
TEST(Solve, EveryDeclaredLayerKeepsItsArrayAndColumn) {
  const auto dir = scratch_dir("silent_layers");
  testing::write_file(dir / "scene.json", R"({
    "materials": {"paint": {"reflectance": 0.5}, "black": {"reflectance": 0.0}},
    "geometry": [
      {"box": {"min": [0,0,0], "max": [3,2,2.5]}, "inward": true, "layer": "room", "material": "paint"},
      {"polygon": [[1,0.5,0.01],[2,0.5,0.01],[2,1.5,0.01],[1,1.5,0.01]], "layer": "rug", "material": "black"}],
    "luminaires": [{"name": "l", "layer": "lamp", "photometry": {"type": "isotropic", "candela": 100}, "position": [1,1,1.5]}],
    "sky": {"type": 12, "diffuse_horizontal_lux": 10000,
            "sun": {"altitude_deg": 30, "azimuth_deg": 180, "direct_normal_lux": 60000}}})");
  testing::write_file(dir / "points.csv", "1.5,1,0.02,0,0,1\n0.5,1,1,1,0,0\n");
  auto r = run_imrad(
      "solve '" + (dir / "scene.json").string() + "' -o '" + (dir / "out").string() + "' --quiet",
      dir);
  ASSERT_EQ(r.status, 0) << r.err;
  auto result = read_vtm(dir / "out" / "result.vtm");
  for (const char* block : {"room", "rug"}) {
    vtkUnstructuredGrid* g = block_named(result, block);
    ASSERT_NE(g, nullptr) << block;
    for (const char* silent : {"E_rug", "E_sky", "E_sun"}) {
      vtkDataArray* a = g->GetPointData()->GetArray(silent);
      ASSERT_NE(a, nullptr) << block << " " << silent;
      EXPECT_EQ(a->GetNumberOfTuples(), g->GetNumberOfPoints());
      EXPECT_EQ(a->GetRange()[0], 0.0);
      EXPECT_EQ(a->GetRange()[1], 0.0);
    }
    EXPECT_GT(g->GetPointData()->GetArray("E_lamp")->GetRange()[1], 0.0);
  }
  r = run_imrad("probe '" + (dir / "scene.json").string() + "' --points '" +
                    (dir / "points.csv").string() + "' -o '" + (dir / "p.csv").string() +
                    "' --quiet",
                dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto csv = testing::read_csv(dir / "p.csv");
  for (const char* silent : {"E_rug", "E_sky", "E_sun"})
    for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(csv.at(i, silent), 0.0) << silent;
  EXPECT_GT(csv.at(0, "E_lamp"), 0.0);
  EXPECT_GT(csv.at(0, "E_room"), 0.0);
}

// An output folder that cannot be made (here under /proc, refused even to root) is one line
// naming it and the system's reason, exit 1 (SPEC.md §3: a file that cannot be written).
TEST(Solve, AnOutputFolderThatCannotBeMadeIsOneLineAndExitOne) {
  const auto dir = scratch_dir("unwritable");
  const auto r = run_imrad("solve '" + kScene + "' -o /proc/imrad_no_such_folder --quiet", dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.rfind("imrad: cannot write /proc/imrad_no_such_folder", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// Usage errors name what was typed and the closest command or option, exit 2; --version, 0.
TEST(Cli, UsageErrorsNameThemselvesAndSuggestTheClosest) {
  const auto dir = scratch_dir("usage");
  auto r = run_imrad("--version", dir);
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(testing::read_file(dir / "stdout.txt").find("imrad 0."), std::string::npos);

  r = run_imrad("solv '" + kScene + "' -o out", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown command 'solv'; did you mean 'solve'?"), std::string::npos)
      << r.err;
  r = run_imrad("frobnicate", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;  // nothing close

  r = run_imrad("solve '" + kScene + "' -o out --relative-eror 0.1", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown option '--relative-eror'; did you mean '--relative-error'?"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  r = run_imrad("check --bogus", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos) << r.err;

  testing::write_file(dir / "afile", "x");
  r = run_imrad("solve '" + kScene + "' -o '" + (dir / "afile").string() + "' --quiet", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected an output folder"), std::string::npos) << r.err;
}

TEST(Check, PrintsASummaryOfAValidScene) {
  const auto dir = scratch_dir("check");
  const auto r = run_imrad("check '" + kScene + "'", dir);
  EXPECT_EQ(r.status, 0) << r.err;
  const std::string out = read_file(dir / "stdout.txt");
  EXPECT_NE(out.find("occluder"), std::string::npos) << out;
}

}  // namespace
}  // namespace imrad
