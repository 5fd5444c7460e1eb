#pragma once
// Classical hierarchical radiosity (Hanrahan, Salzman & Aupperle 1991) as imrad's baseline:
// hierarchies over the input surfaces, links with form-factor and visibility estimates,
// refinement by the BF oracle (or an illuminance-spread variant), Jacobi gathering with
// push-pull to convergence, re-refinement as the radiosities change. Luminaires, sky and sun
// are linked to receiver nodes as sources. Everything is stored: that is the method's cost.
#include <memory>

#include "solver/hr/hr_links.hpp"
#include "solver/prepared/prepared_scene.hpp"
#include "solver/progress.hpp"
#include "solver/stats.hpp"

namespace imrad {

struct HrSolveResult {
  HrHierarchy hierarchy{1};
  std::vector<HrLink> links;               // sorted by receiver
  std::vector<HrSourceLink> source_links;  // sorted by receiver
  std::vector<double> last_change_lm;      // per node: A |ΔB| of the last sweep (leaves)
  double reference_lux = 0.0;              // E_ref = Φ_sources / A_receivers
};

class HrSolution;

// Solves the scene by HR. Fills `stats` (method "hr", links, memory). The solution lives on
// the scene it was solved on: set on an ImState of that scene (set_surface_solution), probes,
// grids and result blocks come from it.
std::shared_ptr<HrSolution> solve_hr(const PreparedScene& scene, const HrSettings& settings,
                                     const ProgressCallback& progress, Stats& stats);

// The settings the scene's solver block and imrad's defaults give (ε = relative_error,
// A_ε = (min_sample_distance · min(1, ε / 1%))², convergence).
HrSettings hr_settings_from(const SolverSettings& settings);

}  // namespace imrad
