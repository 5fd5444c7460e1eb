#pragma once
// io-private: the parts of a solver state as the state file holds them
// (docs/maintainer/dynamic.md). Readers check what they read against the state being restored and
// call in.corrupt() on anything inconsistent, so a damaged file never reaches the solver.
#include <memory>

#include "io/state/state_codec.hpp"
#include "solver/shooting/shooting.hpp"

namespace imrad::state_io {

void write_settings(StateWriter& out, const SolverSettings& s, const ShootingOptions& o);
void read_settings(StateReader& in, SolverSettings& s, ShootingOptions& o);

void write_photometry(StateWriter& out, const PhotometricData& d);
PhotometricData read_photometry(StateReader& in);

void write_sky_spec(StateWriter& out, const std::optional<SkySpec>& spec);
std::optional<SkySpec> read_sky_spec(StateReader& in);

// An input surface's geometry (vertices, normal, area, convex pieces): for the fingerprint and
// for the surfaces dynamic changes added.
void write_surface_geometry(StateWriter& out, const InputSurface& s);
void read_surface_geometry(StateReader& in, InputSurface& s);

void write_layer(StateWriter& out, const LayerSources& sources, const LayerRecord& layer);
// `surfaces` and `bands` bound the indices and per-band vectors.
// Fills both halves of a layer as write_layer wrote them.
void read_layer(StateReader& in, std::size_t surfaces, int bands, LayerSources& sources,
                LayerRecord& layer);

void write_mesh(StateWriter& out, const InteractionMesh& mesh);
std::unique_ptr<InteractionMesh> read_mesh(StateReader& in, int bands);

void write_stats(StateWriter& out, const Stats& stats);
Stats read_stats(StateReader& in);

}  // namespace imrad::state_io
