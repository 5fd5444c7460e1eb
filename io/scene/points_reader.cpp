#include "io/scene/points_reader.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "io/input_error.hpp"

namespace imrad {

std::vector<PointWithNormal> read_points_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  const std::string name = path.string();
  if (!in) throw InputError(name + ": cannot open the points file");
  std::vector<PointWithNormal> points;
  std::string line;
  int line_number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line[start] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    double v[6];
    bool numeric = fields.size() == 6;
    for (std::size_t i = 0; numeric && i < 6; ++i) {
      try {
        std::size_t used = 0;
        v[i] = std::stod(fields[i], &used);
        numeric =
            fields[i].find_first_not_of(" \t", used) == std::string::npos && std::isfinite(v[i]);
      } catch (const std::exception&) {
        numeric = false;
      }
    }
    if (!numeric) {
      if (first_content && fields.size() == 6) {  // a header row of column names
        first_content = false;
        continue;
      }
      throw InputError(name + ":" + std::to_string(line_number) +
                       ": expected 6 comma-separated finite numbers x,y,z,nx,ny,nz, got '" + line +
                       "'");
    }
    first_content = false;
    const Vec3 normal(v[3], v[4], v[5]);
    if (normal.norm() < 1e-12)
      throw InputError(name + ":" + std::to_string(line_number) +
                       ": the normal (nx,ny,nz) is zero");
    points.push_back(PointWithNormal{Vec3(v[0], v[1], v[2]), normal.normalized()});
  }
  if (points.empty()) throw InputError(name + ": no points (expected lines x,y,z,nx,ny,nz)");
  return points;
}

}  // namespace imrad
