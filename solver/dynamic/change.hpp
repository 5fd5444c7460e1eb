#pragma once
// A dynamic change as a scene gives it (SPEC.md §2 "changes"), one struct per op, parsed and
// validated once by io and applied by apply_change (change_ops.hpp). Layers and luminaires are
// named; values are in the scene's units.
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "solver/geometry/vec.hpp"
#include "solver/photometry/photometric_data.hpp"
#include "solver/photometry/sky_spec.hpp"
#include "solver/scene/scene.hpp"

namespace imrad {

struct SetReflectance {
  std::string layer;
  std::vector<double> reflectance;  // one value (grey) or one per band
};
// A layer's luminaires and luminous surfaces (the whole layer), or one luminaire, by a factor.
struct ScaleFlux {
  std::string layer;
  std::string luminaire;  // empty: the whole layer
  double factor = 1.0;
};
// One luminaire to a total flux (the op "lumens").
struct SetLumens {
  std::string luminaire;
  double lumens_lm = 0.0;
};
struct SetSpectrum {
  std::string luminaire;
  std::string spectrum_name;         // "A", "D65", "E" or "custom"
  std::vector<double> band_factors;  // per band, Σ w_b s_b = 1
};
struct SetPhotometry {
  std::string luminaire;
  std::string source;                         // the file as given, for messages
  std::optional<PhotometricData> photometry;  // absent when only replayed for names
};
struct Aim {
  std::string luminaire;
  Vec3 aim = -Vec3::UnitZ();  // unit, the new direction of γ = 0
};
struct SetSun {
  SunSpec sun;  // the sun as it stands after the change
};
struct SetSky {
  SkySpec sky;  // the sky as it stands after the change
};
struct RemoveLayer {
  std::string layer;
};
// New surfaces (ids unset); their layer and material indices refer to these tables (the
// scene's as they stood, plus what the geometry entry defined).
struct AddSurfaces {
  std::string layer;  // when all surfaces share one, for messages
  std::vector<InputSurface> surfaces;
  std::vector<Layer> layer_table;
  std::vector<Material> material_table;
};
// The layer's surfaces rotated (X, Y, Z about the origin, as a geometry transform), then
// translated.
struct MoveLayer {
  std::string layer;
  Vec3 translate_m = Vec3::Zero();
  Vec3 rotate_deg = Vec3::Zero();
};

using ChangeOp = std::variant<SetReflectance, ScaleFlux, SetSpectrum, SetPhotometry, Aim, SetLumens,
                              SetSun, SetSky, RemoveLayer, AddSurfaces, MoveLayer>;

struct Change {
  Change() = default;
  // An op alone is a change with no JSON behind it (live changes, tests).
  template <class Op>
  requires std::is_constructible_v<ChangeOp, Op&&>
  // NOLINTNEXTLINE(google-explicit-constructor)
  Change(Op&& change_op, std::string path = {}, std::string json = {})
      : op(std::forward<Op>(change_op)), json_path(std::move(path)), raw_json(std::move(json)) {}

  ChangeOp op;
  std::string json_path;  // "changes[2]" for messages
  std::string raw_json;   // the entry as written (kept in states and logs)
};

// The op's name as the scene writes it ("set_reflectance", "lumens", ...).
std::string_view op_name(const ChangeOp& op);
// Every op name, in the variant's order (for messages that list them).
const std::vector<std::string_view>& op_names();

}  // namespace imrad
