#pragma once
// The imrad sub-commands. Each returns the process exit status (0 ok, 1 solver failure,
// 2 bad input); InputError escapes to main, which prints it and returns 2.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "solver/dynamic/change.hpp"
#include "solver/scene/scene.hpp"

namespace imrad {

// The solver settings given on the command line (the table's entries with an option), as
// text checked by the option's validator; apply() sets them over the scene's.
struct SolverOverrides {
  std::map<std::string, std::optional<std::string>> given;  // by scene key
  void apply(SolverSettings& settings) const;
};

struct SolveArgs {
  std::string scene, out_dir;
  SolverOverrides overrides;
  int every = 0;
  bool no_changes = false;
  bool no_multigrid = false;
  bool full_propagation = false;
  bool delta_propagation = false;
  bool differential_shadows = false;
  bool quiet = false;
  std::string save_state;  // empty: none
};

// imrad change STATE --op JSON -o OUTDIR [--save-state F2] [--threads N] [--quiet]
struct ChangeArgs {
  std::string state, op, out_dir, save_state;
  std::optional<int> threads;
  bool full_propagation = false;
  bool delta_propagation = false;
  bool differential_shadows = false;
  bool quiet = false;
};

struct ProbeArgs {
  std::string scene, points, out_csv;
  SolverOverrides overrides;
  bool after_changes = false;
  bool full_propagation = false;
  bool delta_propagation = false;
  bool differential_shadows = false;
  bool quiet = false;
};

int run_solve(const SolveArgs& args);

class ProgressPrinter;
class OutputFolder;
class ImState;
struct ShootingOptions;
// Applies the scene's changes in order (writing a time step after each when `folder` is
// given); returns an empty string, or the one-line reason a change could not be applied.
std::string apply_changes(ImState& state, const std::vector<Change>& changes,
                          const ShootingOptions& options, ProgressPrinter& printer,
                          OutputFolder* folder);
int run_probe(const ProbeArgs& args);

// imrad reference: path-traced illuminance at probe points (docs/maintainer/reference.md).
struct ReferenceArgs {
  std::string scene, points, out_csv;
  std::optional<int> samples;          // default: kDefaultReferenceSamples
  std::optional<double> target_error;  // relative; default ReferenceSettings', 0: fixed count
  std::optional<int> max_samples;
  std::optional<std::uint64_t> seed;  // default: the scene's solver seed
  std::optional<int> threads;
  bool quiet = false;
};
int run_reference(const ReferenceArgs& args);
int run_change(const ChangeArgs& args);

// imrad bench SCENE -o DIR: threshold sweep per method against the path-traced reference
// (apps/bench_command.cpp, docs/maintainer/benchmark.md).
struct BenchArgs {
  std::string scene, out_dir;
  std::string methods = "im,hr";
  std::string hr_criterion = "bf";
  std::string thresholds = "0.32,0.16,0.08,0.04,0.02,0.01,0.005";
  std::optional<int> samples;  // reference paths per point in the first round
  int surface_points = 300;
  std::optional<int> threads;
  std::optional<std::string> discontinuity_meshing;  // "on" | "off": the scene's setting
  bool table = false;        // the Results table for every threshold, not only the scene's
  bool convergence = false;  // the convergence study instead of the sweep
  std::string factors = "4,2,1,0.5,0.25";  // of the scene's settings, for the study
  bool no_plot = false;
  bool quiet = false;
};
int run_bench(const BenchArgs& args);
int run_check(const std::string& scene_path);

// `imrad render` (apps/render_command.cpp, viz/render/): a luminance picture as OpenEXR.
struct RenderArgs {
  std::string input, out_exr;  // OUTDIR, FILE.vtm or FILE.pvd; the .exr to write
  std::optional<std::string> false_colour, array, range;  // range: "LO,HI"
  bool log_scale = false, linear_scale = false;           // neither: log above 100:1
  bool cull_back_faces = true;  // --no-cull-back-faces: rays stop at back faces (black)
  bool quiet = false;
  std::string size = "1600x1000";  // WxH in pixels
  std::string camera = "fit";      // as imrad view --camera
  std::optional<int> step;
};
int run_render(const RenderArgs& args);

}  // namespace imrad
