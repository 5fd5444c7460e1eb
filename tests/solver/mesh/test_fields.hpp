#pragma once
// Closed-form illuminance fields on the 2 m × 1 m test floor, refined at different places, and
// a mesh's one-band flux: shared by the mesh-sum and residue tests.
#include <cmath>
#include <span>

#include "solver/mesh/interaction_mesh.hpp"

namespace imrad::testing {

// A bump near x = 0.3.
inline double bump(const Vec3& p) {
  return 200.0 +
         400.0 * std::exp(-20.0 * ((p.x() - 0.3) * (p.x() - 0.3) + (p.y() - 0.5) * (p.y() - 0.5)));
}

// A soft step near x = 1.6.
inline double step(const Vec3& p) {
  return 50.0 + 100.0 / (1.0 + std::exp(-30.0 * (p.x() - 1.6)));
}

// ∫ E dA of a one-band mesh (lm).
inline double flux(const InteractionMesh& m) {
  double f = 0.0;
  m.integrate(std::span<double>(&f, 1));
  return f;
}

}  // namespace imrad::testing
