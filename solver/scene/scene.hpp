#pragma once
// The plain, immutable scene model that io::load_scene produces and the solver consumes
// (SPEC.md §2). Every array of per-band values has one entry per band of `spectrum`
// (io expands scalars), so the solver never guesses.
#include <optional>
#include <string>
#include <vector>

#include "solver/geometry/vec.hpp"
#include "solver/photometry/photometric_data.hpp"
#include "solver/photometry/sky_spec.hpp"

namespace imrad {

struct SpectrumSpec {
  std::vector<double> bands_nm;          // band centres; one entry 555 for the grey default
  std::vector<double> photopic_weights;  // CIE 1924 V(λ) at the centres, normalised to sum 1
  bool declared = false;                 // false: the scene had no "spectrum" (one grey band)
};

struct Material {
  std::string name;
  std::vector<double> reflectance;  // per band, 0 <= ρ < 1
  double exitance_lm_m2 = 0.0;      // > 0: a Lambertian luminous surface
  bool portal = false;              // invisible to rays, marks openings for sky and sun
  double transmittance = 1.0;       // of a portal, the same at every angle
};

// One planar input polygon (one OBJ face, one `polygon` entry, one box face). Front = the side
// from which the vertices run counter-clockwise.
struct InputSurface {
  int id = 0;                   // index in Scene::surfaces
  std::vector<Vec3> vertices;   // as given (after transform), planar
  Vec3 normal = Vec3::UnitZ();  // unit, front side
  double area_m2 = 0.0;
  std::vector<std::vector<Vec3>> convex_pieces;  // CCW about `normal`; their union = the surface
  int layer = 0;                                 // index in Scene::layers
  int material = 0;                              // index in Scene::materials
  std::string origin;                            // "room.obj:12" or "geometry[3]" for messages
};

struct Layer {
  std::string name;
};

struct Luminaire {
  std::string name;
  int layer = 0;
  PhotometricData photometry;     // loaded and checked by io; intensities before `lumens`
  std::string photometry_source;  // file path or "isotropic"/"lambertian", for messages
  Vec3 position = Vec3::Zero();
  Vec3 aim = -Vec3::UnitZ();  // unit, direction of γ = 0
  double spin_deg = 0.0;
  std::optional<double> lumens;     // rescale the distribution to this total flux
  std::string spectrum_name = "E";  // "A", "D65", "E" or "custom"
  std::vector<double> spectrum;     // per band relative values (filled for every kind)
};

struct GridSpec {
  std::string name;
  Vec3 origin = Vec3::Zero(), u = Vec3::UnitX(), v = Vec3::UnitY();
  int nu = 1, nv = 1;
  Vec3 normal = Vec3::UnitZ();
};

struct SolverSettings {
  std::string method = "im";  // "im" | "hr"
  // HR only: "bf" (HSA 1991's B·F oracle) or "illuminance" (the seed paper's variant: the
  // spread of the transfer over the receiver against the same absolute threshold).
  std::string hr_criterion = "bf";
  double relative_error = 0.01;
  int max_samples_per_patch = 80;
  double min_sample_distance = 0.10;
  double convergence = 0.01;
  int max_iterations = 10000;
  // "on": the meshes of point luminaires and the sun also split along their shadow and
  // penumbra lines (discontinuity meshing); "off": by the linear criterion only.
  std::string discontinuity_meshing = "on";
  int threads = 0;  // 0 = all cores
  unsigned seed = 1;
};

struct Scene {
  std::string name;
  std::string source_path;  // the scene file
  SpectrumSpec spectrum;
  std::vector<Material> materials;
  std::vector<Layer> layers;
  std::vector<InputSurface> surfaces;
  std::vector<Luminaire> luminaires;
  std::optional<SkySpec> sky;
  std::vector<GridSpec> grids;
  SolverSettings solver;

  int band_count() const { return static_cast<int>(spectrum.bands_nm.size()); }
  int find_layer(const std::string& layer_name) const {
    for (std::size_t i = 0; i < layers.size(); ++i)
      if (layers[i].name == layer_name) return static_cast<int>(i);
    return -1;
  }
};

}  // namespace imrad
