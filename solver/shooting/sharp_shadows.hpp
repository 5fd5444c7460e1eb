#pragma once
// The discontinuity lines of a layer's sharp sources on each receiver (discontinuity meshing:
// Heckbert 1992; Lischinski, Tampieri and Greenberg 1992). A point luminaire's shadow
// boundaries are the projections, from the luminaire, of the silhouette edges it sees; the
// sun's are the projections of the edges along the rim of its 0.53° disc (the umbra's and the
// penumbra's limits) and along its centre. Sky and luminous surfaces have wide penumbrae and
// none. Only edges the source lights count (a ray tells); a line stays a candidate that the
// mesh builder probes before splitting along it.
#include <vector>

#include "solver/mesh/discontinuity_line.hpp"
#include "solver/prepared/prepared_scene.hpp"
#include "solver/shooting/emitter_sources.hpp"

namespace imrad {

class SharpShadows {
 public:
  // With "off" in the scene's discontinuity_meshing, or no sharp source, there are no lines.
  SharpShadows(const EmitterSet& sources, const PreparedScene& scene);

  bool empty() const { return points_.empty() && sun_.edges.empty(); }
  DiscontinuityLines lines_on(const ReceiverSurface& receiver) const;
  std::uint64_t rays_cast() const { return rays_; }

 private:
  struct Edge {
    Vec3 a, b;
  };
  struct PointSource {
    Vec3 position;
    std::vector<Edge> edges;  // silhouettes it lights
  };
  struct Sun {
    Vec3 direction = Vec3::Zero();  // unit, towards the sun
    std::vector<Edge> edges;
  };

  std::vector<PointSource> points_;
  Sun sun_;
  double plane_tolerance_m_ = 0.0;
  std::uint64_t rays_ = 0;
};

}  // namespace imrad
