#pragma once
// The sky and the sun as a scene declares them (SPEC.md §2 "sky"), before any model is built.
#include <optional>
#include <string>

namespace imrad {

struct SunSpec {
  bool by_position = false;  // true: latitude/longitude/datetime given, altitude computed later
  double altitude_deg = 0.0;
  double azimuth_deg = 180.0;  // clockwise from north (+y) towards east (+x)
  double latitude_deg = 0.0, longitude_deg = 0.0, utc_offset_h = 0.0;
  std::string datetime;  // ISO "2026-06-21T12:00"
  double direct_normal_lux = 0.0;
};

struct SkySpec {
  // 1..15 = CIE standard general skies; 0 = "uniform"; -1 = "overcast-1955".
  int type = 1;
  std::string type_name;  // as written in the scene
  double diffuse_horizontal_lux = 0.0;
  std::optional<SunSpec> sun;
  double ground_reflectance = 0.2;
  std::string sky_layer = "sky";
  std::string sun_layer = "sun";
};

}  // namespace imrad
