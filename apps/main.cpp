// The imrad command: parses arguments (CLI11), calls io and the solver, maps errors to exit
// codes (SPEC.md §3): 0 success, 1 solver failure, 2 bad input or usage.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli_suggestion.hpp"
#include "apps/commands.hpp"
#include "apps/view_command.hpp"
#include "io/input_error.hpp"
#include "io/output/interrupt_cleanup.hpp"
#include "solver/scene/solver_settings_table.hpp"

namespace {

// The options of the solver settings table (solver/scene/solver_settings_table.hpp) that have
// one, checked as the scene's keys are.
void add_solver_options(CLI::App* cmd, imrad::SolverOverrides& o) {
  for (const imrad::SolverSettingInfo& info : imrad::solver_setting_table()) {
    if (info.cli.empty()) continue;
    std::optional<std::string>& slot = o.given[std::string(info.key)];
    CLI::Option* option =
        cmd->add_option(std::string(info.cli), slot, std::string(info.description));
    if (info.is_text()) {
      option->check(
          CLI::IsMember(std::vector<std::string>(info.choices.begin(), info.choices.end())));
      continue;
    }
    const bool integer = info.is_integer();
    option->type_name(integer ? "INT" : "FLOAT");
    option->check(CLI::Validator(
        [range = info.range, integer](std::string& text) -> std::string {
          double x = 0.0;
          std::size_t used = 0;
          try {
            x = std::stod(text, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used != text.size() || !range.contains(x) || (integer && std::floor(x) != x))
            return "expected " + std::string(integer ? "an integer" : "a number") + " " +
                   imrad::describe_setting_range(range);
          return {};
        },
        ""));
  }
}

// -o of the commands that write a folder: a file of that name is a usage error, not a failure
// halfway through the solve.
const CLI::Validator kOutputFolder(
    [](std::string& path) -> std::string {
      std::error_code ec;
      if (std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec))
        return "'" + path + "' is a file; expected an output folder (made if missing)";
      return {};
    },
    "FOLDER");

// The long and short option names of `cmd` and its help flag, as typed ("--out", "-o").
std::vector<std::string> option_names(const CLI::App* cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* option : cmd->get_options()) {
    for (const std::string& n : option->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : option->get_snames()) names.push_back("-" + n);
  }
  return names;
}

// One line for the first argument nothing took ("--relative-eror"), with the closest option.
int report_unexpected(const CLI::App* cmd, const std::vector<std::string>& extras) {
  std::string first = extras.front();
  for (const std::string& e : extras) {
    if (e.starts_with("-")) {
      first = e;
      break;
    }
  }
  const std::string typed = first.substr(0, first.find('='));
  const std::string where = cmd->get_parent() ? "imrad " + cmd->get_name() : "imrad";
  std::cerr << "imrad: " << where
            << (typed.starts_with("-") ? ": unknown option '" : ": unexpected argument '") << typed
            << "'" << (typed.starts_with("-") ? imrad::did_you_mean(typed, option_names(cmd)) : "")
            << " (see " << where << " --help)\n";
  return 2;
}

// "imrad solv ...": the first argument names no command.
std::optional<int> check_command_name(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]).starts_with("-")) return std::nullopt;
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  const std::string typed = argv[1];
  if (std::find(names.begin(), names.end(), typed) != names.end()) return std::nullopt;
  std::cerr << "imrad: unknown command '" << typed << "'" << imrad::did_you_mean(typed, names)
            << " (see imrad --help)\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  imrad::clean_up_temporaries_on_interrupt();  // before any thread starts
  CLI::App app{"imrad: radiosity with interaction meshes (lux, per layer)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "imrad " IMRAD_VERSION);

  imrad::SolveArgs solve;
  CLI::App* solve_cmd = app.add_subcommand("solve", "solve a scene and write VTK results");
  solve_cmd->add_option("scene", solve.scene, "scene JSON")->required();
  solve_cmd->add_option("-o,--out", solve.out_dir, "output folder")
      ->required()
      ->check(kOutputFolder);
  add_solver_options(solve_cmd, solve.overrides);
  solve_cmd->add_option("--every", solve.every, "write a time step every N iterations")
      ->check(CLI::NonNegativeNumber);
  solve_cmd->add_flag("--no-changes", solve.no_changes, "ignore the scene's changes list");
  solve_cmd->add_flag("--no-multigrid", solve.no_multigrid,
                      "shoot every layer at the final threshold (for comparisons)");
  solve_cmd->add_flag("--full-propagation", solve.full_propagation,
                      "correct and propagate changes by whole re-shoots, as the paper does, not "
                      "by shooting only what changed where it can change (for comparisons)");
  solve_cmd->add_flag(
      "--delta-propagation", solve.delta_propagation,
      "propagate changes by delta shots of what changed only: faster, but a surface near the "
      "change can be 1-2% off a from-scratch solve (default: whole re-shoots)");
  solve_cmd->add_flag(
      "--differential-shadows", solve.differential_shadows,
      "correct remove, add and move by gathering only the light the object cuts: faster, but "
      "its shadow edges come out smeared (default: the patches in its shadow shafts rebuilt)");
  solve_cmd->add_flag("--quiet", solve.quiet, "no progress output");
  solve_cmd->add_option("--save-state", solve.save_state,
                        "write the solved state (after the changes) to this file");

  imrad::ChangeArgs change;
  CLI::App* change_cmd =
      app.add_subcommand("change", "apply one dynamic change to a saved state and write results");
  change_cmd->add_option("state", change.state, "state file (imrad solve --save-state)")
      ->required();
  change_cmd->add_option("--op", change.op, "the change, JSON as an entry of \"changes\"")
      ->required();
  change_cmd->add_option("-o,--out", change.out_dir, "output folder")
      ->required()
      ->check(kOutputFolder);
  change_cmd->add_option("--save-state", change.save_state, "write the changed state to this file");
  change_cmd->add_option("--threads", change.threads, "worker threads, 0 = all cores")
      ->check(CLI::NonNegativeNumber);
  change_cmd->add_flag(
      "--full-propagation", change.full_propagation,
      "correct and propagate by whole re-shoots, as the paper does (for comparisons)");
  change_cmd->add_flag(
      "--delta-propagation", change.delta_propagation,
      "propagate changes by delta shots of what changed only: faster, but a surface near the "
      "change can be 1-2% off a from-scratch solve (default: whole re-shoots)");
  change_cmd->add_flag(
      "--differential-shadows", change.differential_shadows,
      "correct remove, add and move by gathering only the light the object cuts: faster, but "
      "its shadow edges come out smeared (default: the patches in its shadow shafts rebuilt)");
  change_cmd->add_flag("--quiet", change.quiet, "no progress output");

  imrad::ProbeArgs probe;
  CLI::App* probe_cmd = app.add_subcommand("probe", "illuminance at points (x,y,z,nx,ny,nz)");
  probe_cmd->add_option("scene", probe.scene, "scene JSON")->required();
  probe_cmd->add_option("--points", probe.points, "CSV of x,y,z,nx,ny,nz")->required();
  probe_cmd->add_option("-o,--out", probe.out_csv, "result CSV")->required();
  add_solver_options(probe_cmd, probe.overrides);
  probe_cmd->add_flag("--after-changes", probe.after_changes, "apply the scene's changes first");
  probe_cmd->add_flag(
      "--full-propagation", probe.full_propagation,
      "correct and propagate the changes by whole re-shoots, as the paper does (for "
      "comparisons)");
  probe_cmd->add_flag(
      "--delta-propagation", probe.delta_propagation,
      "propagate changes by delta shots of what changed only: faster, but a surface near the "
      "change can be 1-2% off a from-scratch solve (default: whole re-shoots)");
  probe_cmd->add_flag(
      "--differential-shadows", probe.differential_shadows,
      "correct remove, add and move by gathering only the light the object cuts: faster, but "
      "its shadow edges come out smeared (default: the patches in its shadow shafts rebuilt)");
  probe_cmd->add_flag("--quiet", probe.quiet, "no progress output");

  imrad::ReferenceArgs reference;
  CLI::App* reference_cmd =
      app.add_subcommand("reference", "path-traced illuminance at points, with standard errors");
  reference_cmd->add_option("scene", reference.scene, "scene JSON")->required();
  reference_cmd->add_option("--points", reference.points, "CSV of x,y,z,nx,ny,nz")->required();
  reference_cmd->add_option("-o,--out", reference.out_csv, "result CSV")->required();
  reference_cmd
      ->add_option("--samples", reference.samples,
                   "paths per point in the first round (default 16384)")
      ->check(CLI::Range(2, 1 << 30));
  reference_cmd
      ->add_option(
          "--target-error", reference.target_error,
          "relative standard error of E_total to reach with more paths (default 0.003, 0: off)")
      ->check(CLI::Range(0.0, 1.0));
  reference_cmd
      ->add_option("--max-samples", reference.max_samples,
                   "paths per point at most (default 262144)")
      ->check(CLI::Range(2, 1 << 30));
  reference_cmd->add_option("--seed", reference.seed, "random seed (default: the scene's)");
  reference_cmd->add_option("--threads", reference.threads, "worker threads, 0 = all cores")
      ->check(CLI::NonNegativeNumber);
  reference_cmd->add_flag("--quiet", reference.quiet, "no progress output");

  imrad::BenchArgs bench;
  CLI::App* bench_cmd = app.add_subcommand(
      "bench",
      "run time against error: threshold sweep of im and hr against the path-traced reference");
  bench_cmd->add_option("scene", bench.scene, "scene JSON")->required();
  bench_cmd
      ->add_option("-o,--out", bench.out_dir, "output folder (bench.csv, bench.png, reference.csv)")
      ->required()
      ->check(kOutputFolder);
  bench_cmd->add_option("--methods", bench.methods, "im,hr (default both)");
  bench_cmd
      ->add_option("--hr-criterion", bench.hr_criterion,
                   "HR refinement: bf (default) or illuminance")
      ->check(CLI::IsMember({"bf", "illuminance"}));
  bench_cmd->add_option("--thresholds", bench.thresholds,
                        "refinement thresholds (default 0.32,0.16,0.08,0.04,0.02,0.01,0.005)");
  bench_cmd
      ->add_option("--samples", bench.samples,
                   "reference paths per point, first round (default 16384)")
      ->check(CLI::Range(2, 1 << 30));
  bench_cmd
      ->add_option("--surface-points", bench.surface_points, "points on the surfaces (default 300)")
      ->check(CLI::Range(1, 1000000));
  bench_cmd->add_option("--threads", bench.threads, "worker threads, 0 = all cores")
      ->check(CLI::NonNegativeNumber);
  bench_cmd
      ->add_option("--discontinuity-meshing", bench.discontinuity_meshing,
                   "on (default: the scene's) or off: IM's meshes split along sharp shadows")
      ->check(CLI::IsMember({"on", "off"}));
  bench_cmd->add_flag("--table", bench.table, "print the Results table for every threshold");
  bench_cmd->add_flag("--convergence", bench.convergence,
                      "convergence study: relative_error, min_sample_distance and convergence "
                      "tightened together (IM), error per setting and against time");
  bench_cmd->add_option("--factors", bench.factors,
                        "the study's factors of the scene's settings (default 4,2,1,0.5,0.25)");
  bench_cmd->add_flag("--no-plot", bench.no_plot, "skip bench.png");
  bench_cmd->add_flag("--quiet", bench.quiet, "no progress output");

  std::string check_scene;
  CLI::App* check_cmd = app.add_subcommand("check", "validate a scene and print a summary");
  check_cmd->add_option("scene", check_scene, "scene JSON")->required();

  imrad::ViewArgs view;
  CLI::App* view_cmd = app.add_subcommand("view", "show a solved output (window or PNG)");
  view_cmd
      ->add_option("input", view.input, "output folder, .vtm, .pvd, or a scene JSON to solve first")
      ->required();
  view_cmd->add_option("--array", view.array, "colour by this array (default E_total)");
  view_cmd->add_option("--layer", view.layer, "colour by E_<layer>; its mesh for --wireframe");
  view_cmd->add_flag("--wireframe", view.wireframe, "draw the interaction mesh / cell edges");
  view_cmd->add_flag(
      "--log", view.log_scale,
      "logarithmic colour scale (default when the top is over 10x the median lit value)");
  view_cmd->add_flag("--linear", view.linear_scale, "linear colour scale")->excludes("--log");
  view_cmd->add_option("--screenshot", view.screenshot, "render off screen to this PNG");
  view_cmd->add_option("--size", view.size, "PNG size WxH (default 1600x1000)");
  view_cmd->add_option("--camera", view.camera,
                       "fit|top|front|iso|pos=x,y,z:target=x,y,z:up=x,y,z:fov=deg");
  view_cmd->add_option("--step", view.step, "time step of solve.pvd (0-based)");
  view_cmd->add_flag("--live", view.live,
                     "SCENE.json only: keep the solved state and change it in the window "
                     "(sun, dimming, reflectance, hiding layers)");

  imrad::RenderArgs render;
  CLI::App* render_cmd =
      app.add_subcommand("render", "luminance picture of a solved output (OpenEXR, cd/m\u00b2)");
  render_cmd->add_option("input", render.input, "output folder, .vtm or .pvd")->required();
  render_cmd->add_option("-o,--out", render.out_exr, "the .exr to write")->required();
  render_cmd->add_option("--camera", render.camera,
                         "fit|top|front|iso|pos=x,y,z:target=x,y,z:up=x,y,z:fov=deg");
  render_cmd->add_option("--size", render.size, "image size WxH (default 1600x1000)");
  render_cmd->add_option("--array", render.array, "L_cd_m2 (default), E_total, E_<layer>, ...");
  render_cmd->add_option("--false-colour,--false-color", render.false_colour,
                         "also write this PNG in false colours with a scalar bar");
  render_cmd->add_flag(
      "--log", render.log_scale,
      "logarithmic false-colour scale (default when the top is over 10x the median lit value)");
  render_cmd->add_flag("--linear", render.linear_scale, "linear false-colour scale")
      ->excludes("--log");
  render_cmd->add_option("--range", render.range, "false-colour range LO,HI");
  render_cmd->add_flag("--cull-back-faces,!--no-cull-back-faces", render.cull_back_faces,
                       "rays pass through back faces, as the viewer culls them (default); "
                       "--no-cull-back-faces: back faces are black");
  render_cmd->add_option("--step", render.step, "time step of solve.pvd (0-based)");
  render_cmd->add_flag("--quiet", render.quiet, "no summary on stdout");

  for (CLI::App* sub : app.get_subcommands({})) sub->allow_extras();
  if (const std::optional<int> status = check_command_name(app, argc, argv)) return *status;
  try {
    app.parse(argc, argv);
    for (const CLI::App* sub : app.get_subcommands()) {
      if (!sub->remaining().empty()) return report_unexpected(sub, sub->remaining());
    }
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // An unknown option is the likelier mistake than what the parse stopped at.
    for (const CLI::App* sub : app.get_subcommands())
      if (!sub->remaining().empty()) return report_unexpected(sub, sub->remaining());
    std::cerr << "imrad: " << e.what() << " (see imrad --help)\n";
    return 2;
  }

  try {
    if (*solve_cmd) return imrad::run_solve(solve);
    if (*probe_cmd) return imrad::run_probe(probe);
    if (*reference_cmd) return imrad::run_reference(reference);
    if (*change_cmd) return imrad::run_change(change);
    if (*bench_cmd) return imrad::run_bench(bench);
    if (*check_cmd) return imrad::run_check(check_scene);
    if (*view_cmd) return imrad::run_view(view);
    if (*render_cmd) return imrad::run_render(render);
  } catch (const imrad::InputError& e) {
    std::cerr << "imrad: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // A folder or file that cannot be made or written (read-only, vanished, full): the path
    // and the system's reason, not the library's wording.
    std::cerr << "imrad: cannot write " << e.path1().string() << ": " << e.code().message() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "imrad: solver failure: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
