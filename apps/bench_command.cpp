// imrad bench: sweeps the refinement threshold for each method, measures every run against a
// path-traced reference at points on the surfaces and on the calculation grids, and writes
// bench.csv, the time-against-error plot and the ratios at equal error
// (docs/maintainer/benchmark.md).
#include <fmt/core.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "apps/bench_convergence.hpp"
#include "apps/bench_report.hpp"
#include "apps/bench_surfaces.hpp"
#include "apps/commands.hpp"
#include "apps/progress_printer.hpp"
#include "io/input_error.hpp"
#include "io/output/atomic_file.hpp"
#include "io/output/process_memory.hpp"
#include "io/scene/scene_loader.hpp"
#include "solver/analysis/surface_points.hpp"
#include "solver/reference/path_tracer.hpp"
#include "solver/results/grid_results.hpp"
#include "solver/shooting/shooting.hpp"
#include "viz/bench_plot.hpp"

namespace imrad {

std::unique_ptr<tbb::global_control> limit_threads(int threads);
void solve_with_method(ImState& state, const ShootingOptions& options);

namespace {

struct ReferencePoints {
  std::vector<SurfacePoint> surface;
  std::vector<ProbePoint> grid;
  std::vector<ProbePoint> all() const {
    std::vector<ProbePoint> out;
    for (const SurfacePoint& p : surface) out.push_back(p.probe);
    out.insert(out.end(), grid.begin(), grid.end());
    return out;
  }
};

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  return parse_positive_list(text, option, 1.0, "numbers in (0, 1)", "threshold");
}

// reference.csv: x,y,z,nx,ny,nz,E_total,E_total_stderr,paths, one row per point. Reused when
// it holds every one of these points (same position and normal to 1 µm): a sweep with other
// thresholds or methods, or fewer points, needs no new paths.
std::optional<std::vector<double>> cached_reference(const std::filesystem::path& path,
                                                    const std::vector<ProbePoint>& points,
                                                    std::vector<double>& stderr_lux) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  std::string line;
  std::getline(in, line);
  // Keyed by position and normal rounded to 1 µm.
  const auto key = [](const Vec3& q, const Vec3& n) {
    return fmt::format("{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f}", q.x(), q.y(), q.z(), n.x(),
                       n.y(), n.z());
  };
  std::unordered_map<std::string, std::pair<double, double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) row.push_back(std::strtod(f.c_str(), nullptr));
    if (row.size() < 8) return std::nullopt;
    rows[key(Vec3(row[0], row[1], row[2]), Vec3(row[3], row[4], row[5]))] = {row[6], row[7]};
  }
  std::vector<double> values;
  stderr_lux.clear();
  for (const ProbePoint& p : points) {
    const auto found = rows.find(key(p.position, p.normal));
    if (found == rows.end()) return std::nullopt;
    values.push_back(found->second.first);
    stderr_lux.push_back(found->second.second);
  }
  return values;
}

void write_reference(const std::filesystem::path& path, const std::vector<ProbePoint>& points,
                     const ReferenceResult& r) {
  std::string text = "x,y,z,nx,ny,nz,E_total,E_total_stderr,paths\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i].position;
    const Vec3& n = points[i].normal;
    text += fmt::format("{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{}\n", p.x(),
                        p.y(), p.z(), n.x(), n.y(), n.z(), r.total_lux[i], r.total_stderr_lux[i],
                        r.point_paths[i]);
  }
  write_text_atomically(path, text);
}

// Per surface point, the solution against the reference: where the error is, for a look in
// a spreadsheet or ParaView (CSV points).
void write_point_errors(const std::filesystem::path& path, const std::vector<SurfacePoint>& points,
                        const std::vector<double>& values, const std::vector<double>& reference) {
  std::string text = "x,y,z,surface_id,E_reference,E_solution,relative_error_pct\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3& p = points[i].probe.position;
    const double relative =
        reference[i] > 0.0 ? 100.0 * (values[i] - reference[i]) / reference[i] : 0.0;
    text += fmt::format("{:.6g},{:.6g},{:.6g},{},{:.6g},{:.6g},{:.4g}\n", p.x(), p.y(), p.z(),
                        points[i].surface_id, reference[i], values[i], relative);
  }
  write_text_atomically(path, text);
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

int run_bench(const BenchArgs& args) {
  ProgressPrinter printer(args.quiet);
  const Scene scene = load_scene(args.scene);
  SolverSettings base_settings = scene.solver;
  if (args.threads) base_settings.threads = *args.threads;
  if (args.discontinuity_meshing) base_settings.discontinuity_meshing = *args.discontinuity_meshing;
  const std::vector<double> thresholds = parse_list(args.thresholds, "--thresholds");
  if (args.convergence)  // checked before the reference is traced
    for (const double f : parse_factors(args.factors, "--factors"))
      tightened_settings(base_settings, f);
  std::vector<std::string> methods;
  {
    std::stringstream in(args.methods);
    std::string m;
    while (std::getline(in, m, ','))
      if (m == "im" || m == "hr")
        methods.push_back(m);
      else
        throw InputError("--methods: expected im and/or hr separated by commas, got '" + m + "'");
  }
  const auto threads = limit_threads(base_settings.threads);
  const std::filesystem::path out(args.out_dir);
  std::filesystem::create_directories(out);

  // The points: a lattice on the surfaces (the solution as ParaView shows it) and the grids
  // (illuminance gathered at the points, as the grid files hold it).
  ReferencePoints points;
  std::vector<double> reference, reference_stderr;
  {
    const PreparedScene base(scene, base_settings);
    points.surface = surface_points(base, args.surface_points);
    for (const GridSpec& g : scene.grids) {
      const std::vector<ProbePoint> gp = grid_points(g);
      points.grid.insert(points.grid.end(), gp.begin(), gp.end());
    }
    const std::vector<ProbePoint> all = points.all();
    const auto cache = out / "reference.csv";
    if (auto cached = cached_reference(cache, all, reference_stderr)) {
      reference = std::move(*cached);
      printer.message(fmt::format("bench: reusing {} ({} points)", cache.string(), all.size()));
    } else {
      ReferenceSettings rs;
      if (args.samples) rs.samples = *args.samples;
      rs.seed = scene.solver.seed;
      rs.progress = printer.callback();
      const ReferenceResult r = trace_reference(base, all, rs);
      write_reference(cache, all, r);
      reference = r.total_lux;
      reference_stderr = r.total_stderr_lux;
      printer.message(fmt::format("bench: reference at {} points in {:.1f} s -> {}", all.size(),
                                  r.wall_s, cache.string()));
    }
  }
  double worst_stderr_pct = 0.0;
  for (std::size_t i = 0; i < reference.size(); ++i)
    if (reference[i] > 0.0)
      worst_stderr_pct = std::max(worst_stderr_pct, 100.0 * reference_stderr[i] / reference[i]);
  const std::vector<double> surface_reference(
      reference.begin(), reference.begin() + static_cast<std::ptrdiff_t>(points.surface.size()));
  const std::vector<double> grid_reference(
      reference.begin() + static_cast<std::ptrdiff_t>(points.surface.size()), reference.end());

  const std::vector<char> steep = steep_points(points.surface, surface_reference);
  const auto measure = [&](const std::string& method, const SolverSettings& settings,
                           double threshold, const std::string& label,
                           std::vector<double>& surface_values) {
    BenchRun run;
    run.method = method;
    run.threshold = threshold;
    const std::uint64_t rss_before = current_rss_bytes();
    const bool peak_reset = reset_peak_rss();
    const auto start = std::chrono::steady_clock::now();
    ImState state(scene, settings);
    state.set_keep_sky_views(false);  // nothing changes after a bench solve
    solve_with_method(state, ShootingOptions{});
    // The time runs to the values compared: HR's display values at the result's vertices are
    // gathered through its links (solver/hr/hr_vertex_gather.hpp), part of its cost.
    const MultiBlockResult result = build_result(state);
    run.wall_s = seconds_since(start);
    const std::uint64_t peak = peak_rss_bytes();
    run.peak_rss_bytes = peak_reset && peak > rss_before ? peak - rss_before : 0;
    run.stats = state.stats();
    surface_values = result_values_at(result, points.surface, "E_total");
    run.surfaces = compare_to_reference(surface_values, surface_reference);
    write_point_errors(out / "points" / (label + ".csv"), points.surface, surface_values,
                       surface_reference);
    const SurfaceBreakdown breakdown =
        surface_breakdown(points.surface, surface_values, surface_reference, steep);
    write_surface_breakdown_csv(scene, breakdown, out / "points" / (label + "_surfaces.csv"));
    if (!points.grid.empty())
      run.grids = compare_to_reference(probe(state, points.grid).total_lux, grid_reference);
    printer.message(
        fmt::format("bench: {} {:<14} {:8.3f} s  {:9} patches {:9} links  surfaces RMS {:.3f}% "
                    "max {:.2f}% (steep RMS {:.2f}%, worst surface {} {:.2f}%)  grids RMS {:.3f}%",
                    method, label, run.wall_s, run.stats.patches, run.stats.links,
                    run.surfaces.rms_pct, run.surfaces.max_pct, breakdown.steep.rms_pct,
                    breakdown.worst.surface_id, breakdown.worst.error.rms_pct, run.grids.rms_pct));
    return run;
  };

  if (args.convergence)
    return run_convergence_study(args, scene, base_settings, points.surface, surface_reference,
                                 reference_stderr, measure);

  std::vector<BenchRun> runs;
  for (const std::string& method : methods)
    for (const double t : thresholds) {
      SolverSettings settings = base_settings;
      settings.method = method;
      settings.hr_criterion = args.hr_criterion;
      settings.relative_error = t;
      if (method == "im") {
        // Below the scene's threshold the sweep refines what else bounds IM's error, as HR's
        // minimum leaf follows ε: the sample spacing (edges are resolved to about it) and the
        // residue criterion (HR gathers to a tenth of it).
        const double finer = std::min(1.0, t / base_settings.relative_error);
        settings.min_sample_distance = base_settings.min_sample_distance * finer;
        settings.convergence = base_settings.convergence * finer;
      }
      std::vector<double> surface_values;
      runs.push_back(measure(method, settings, t, fmt::format("{}_{}", method, t), surface_values));
      write_bench_csv(runs, out / "bench.csv");  // after every run: a long sweep keeps its rows
    }

  std::string summary = fmt::format(
      "scene {}\nreference: {} surface points, {} grid points, largest relative "
      "standard error {:.3f}%\n",
      scene.source_path, points.surface.size(), points.grid.size(), worst_stderr_pct);
  summary += equal_error_summary(
      runs, {5.0, 2.0, 1.0});  // the issue asks 5% and 1%; 2% shows where the curves cross
  const double table_threshold = [&] {
    double best = thresholds.front();
    for (const double t : thresholds)
      if (std::abs(std::log(t / scene.solver.relative_error)) <
          std::abs(std::log(best / scene.solver.relative_error)))
        best = t;
    return best;
  }();
  if (args.table) {
    for (const double t : thresholds) summary += results_table(runs, t);
  } else {
    summary += results_table(runs, table_threshold);
  }
  write_text_atomically(out / "bench_summary.txt", summary);
  std::fputs(summary.c_str(), stdout);

  if (!args.no_plot) {
    if (auto why = plot_unavailable()) {
      printer.message("bench: " + *why + " (bench.csv is written)");
    } else {
      for (const bool grids : {false, true}) {
        if (grids && points.grid.empty()) continue;
        PlotSpec spec;
        spec.title = "imrad bench: " + scene.name + (grids ? " (grids)" : " (surfaces)");
        spec.x_title = grids ? "RMS relative error at the grid points (%)"
                             : "RMS relative error on the surfaces (%)";
        spec.y_title = "run time (s)";
        for (const std::string& method : methods) {
          PlotCurve curve;
          curve.name = method == "im" ? "IM (interaction meshes)" : "HR (hierarchical radiosity)";
          for (const BenchRun& r : runs)
            if (r.method == method) {
              curve.x.push_back(grids ? r.grids.rms_pct : r.surfaces.rms_pct);
              curve.y.push_back(r.wall_s);
            }
          spec.curves.push_back(std::move(curve));
        }
        const auto png = out / (grids ? "bench_grids.png" : "bench.png");
        write_log_log_plot(spec, png);
        printer.message("bench: wrote " + png.string());
      }
    }
  }
  return 0;
}

}  // namespace imrad
