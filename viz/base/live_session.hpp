#pragma once
// `imrad view SCENE.json --live`: the viewer keeps the solved ImState and applies dynamic
// changes to it (solver/dynamic, paper §3) while the window stays responsive. No VTK here: the
// session owns the state, a worker thread and the latest result blocks; viz/internal/
// live_controls turns its results into what the window draws.
//
// Threads: every public member is called from one thread (the viewer's main thread). The
// worker alone touches the state once the session is built; results and progress text pass
// to the main thread under a mutex. Requests coalesce: per control, only the latest value
// that has not started yet is kept.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "solver/dynamic/change.hpp"
#include "solver/results.hpp"
#include "solver/scene/scene.hpp"
#include "solver/shooting/im_state.hpp"
#include "solver/shooting/shooting.hpp"

namespace imrad {

enum class LiveControlKind {
  sun_altitude,  // degrees above the horizon (set_sun)
  sun_azimuth,   // degrees clockwise from north (set_sun)
  dimming,       // a luminaire layer's flux relative to the scene's (scale_flux)
  reflectance,   // a surface layer's photometric reflectance (set_reflectance)
  visible,       // 1 shown, 0 hidden (remove; shown again = add its surfaces back)
};

struct LiveControl {
  LiveControlKind kind = LiveControlKind::reflectance;
  std::string layer;  // empty for the sun
  std::string label;  // "reflectance of walls"
  double initial = 0.0, min = 0.0, max = 1.0, step = 0.05;
};

// "35.0 deg", "80 %", "0.45", "hidden".
std::string live_value_text(const LiveControl& control, double value);

// One change the worker applied (or failed to apply), in order.
struct LiveApplied {
  int control = -1;
  double value = 0.0;
  std::vector<Change> changes;  // what was passed to apply_change, in order
  std::string error;            // empty when applied
  double seconds = 0.0;
  int iterations = 0;
};

class LiveSession {
 public:
  // `state`: solved. `options`: what further shooting uses (its progress callback, if any, is
  // called too). The controls are the scene's: the sun's altitude and azimuth when the sky
  // has a sun; per layer, dimming when it has luminaires, else reflectance and visibility
  // when it has surfaces. The worker starts at once; the first result is the state's own.
  LiveSession(std::unique_ptr<ImState> state, const ShootingOptions& options);
  ~LiveSession();  // waits for a running change to finish
  LiveSession(const LiveSession&) = delete;
  LiveSession& operator=(const LiveSession&) = delete;

  const std::vector<LiveControl>& controls() const { return controls_; }
  // The value the user asked for last (applied or not yet).
  double value(int control) const { return wanted_.at(static_cast<std::size_t>(control)); }
  // Asks for `value` (clamped to the control's range; visibility rounded to 0 / 1). Returns
  // the value asked for. A value equal to the one already wanted does nothing.
  double request(int control, double value);

  // A result newer than `generation` (taking it and updating `generation`), else nothing.
  // Start from 0: the first result (generation 1) is the state as solved.
  std::optional<MultiBlockResult> take_result(std::uint64_t& generation);
  // "reflectance of walls 0.50 -> 0.40: propagating... iteration 12, residue 0.8 %" while a change
  // runs; the last outcome (or an error) when idle.
  std::string progress_text() const;
  bool busy() const;
  std::vector<LiveApplied> applied() const;

  // For tests: with hold on the worker starts nothing new (requests queue and coalesce).
  void set_hold(bool on);
  // Blocks until nothing is queued or running (hold off). False on timeout.
  bool wait_idle(double timeout_s);

  // The changes that take a control from `from` to `to` on the current scene (for the tests
  // and the worker): set_sun with the other angle kept, scale_flux by to / from, set_reflectance
  // (each band scaled so the photometric value is `to`), remove / add.
  std::vector<Change> changes_for(int control, double from, double to) const;

 private:
  void worker_loop();
  void run_one(int control, double value);
  void publish_result(std::uint64_t generation);

  std::unique_ptr<ImState> state_;
  ShootingOptions options_;
  Scene original_;  // the scene as solved: surfaces re-added by "shown again"
  std::vector<LiveControl> controls_;
  std::vector<double> wanted_;                 // main thread: latest requested value per control
  std::vector<double> applied_;                // worker: value in the state per control
  std::vector<std::vector<double>> base_rho_;  // per control: the layer's bands as solved
  std::optional<SunSpec> sun_;                 // worker: the sun as it stands (explicit angles)
  std::string current_label_;                  // worker: the change running, for the progress text

  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::map<int, double> pending_;  // control → latest value not started
  bool running_ = false, hold_ = false, stop_ = false;
  std::optional<MultiBlockResult> result_;
  std::uint64_t result_generation_ = 0;
  std::string progress_;
  std::vector<LiveApplied> log_;
  std::thread worker_;
};

}  // namespace imrad
