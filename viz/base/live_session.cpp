#include "viz/base/live_session.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <utility>

#include "solver/dynamic/change_ops.hpp"
#include "solver/photometry/sun_position.hpp"
#include "solver/results/results_builder.hpp"

namespace imrad {
namespace {

using Clock = std::chrono::steady_clock;

Change live_change(ChangeOp op) {
  return Change{std::move(op), "live change", {}};
}

}  // namespace

std::string live_value_text(const LiveControl& control, double value) {
  switch (control.kind) {
    case LiveControlKind::sun_altitude:
    case LiveControlKind::sun_azimuth:
      return fmt::format("{:.1f} deg", value);
    case LiveControlKind::dimming:
      return fmt::format("{:.0f} %", 100.0 * value);
    case LiveControlKind::reflectance:
      return fmt::format("{:.2f}", value);
    case LiveControlKind::visible:
      return value > 0.5 ? "shown" : "hidden";
  }
  return {};
}

LiveSession::LiveSession(std::unique_ptr<ImState> state, const ShootingOptions& options)
    : state_(std::move(state)), options_(options), original_(state_->prepared().scene()) {
  const ImState& s = *state_;
  if (s.prepared().sky_spec() && s.prepared().sky_spec()->sun) {
    SunSpec sun = *s.prepared().sky_spec()->sun;
    if (sun.by_position) {
      const SolarAngles angles = sun_position(sun);
      sun.altitude_deg = angles.altitude_deg;
      sun.azimuth_deg = angles.azimuth_deg;
      sun.by_position = false;
    }
    sun_ = sun;
    controls_.push_back(
        {LiveControlKind::sun_altitude, "", "sun altitude", sun.altitude_deg, 0.0, 90.0, 2.0});
    controls_.push_back(
        {LiveControlKind::sun_azimuth, "", "sun azimuth", sun.azimuth_deg, 0.0, 360.0, 10.0});
  }
  base_rho_.resize(controls_.size());
  for (std::size_t l = 0; l < s.layer_count() && l < original_.layers.size(); ++l) {
    const LayerSources& record = s.sources(static_cast<int>(l));
    const std::string& name = original_.layers[l].name;
    if (record.natural != NaturalPart::none) continue;
    if (!record.luminaires.empty()) {
      controls_.push_back(
          {LiveControlKind::dimming, name, "dimming of " + name, 1.0, 0.05, 2.0, 0.1});
      base_rho_.emplace_back();
    } else if (!record.surfaces.empty()) {
      const std::vector<double>& rho =
          s.prepared().receivers()[static_cast<std::size_t>(record.surfaces[0])].reflectance;
      const double v = photometric_value(rho, s.prepared().photopic_weights());
      controls_.push_back(
          {LiveControlKind::reflectance, name, "reflectance of " + name, v, 0.0, 0.95, 0.05});
      base_rho_.push_back(rho);
      controls_.push_back({LiveControlKind::visible, name, name, 1.0, 0.0, 1.0, 1.0});
      base_rho_.emplace_back();
    }
  }
  for (const LiveControl& c : controls_) {
    wanted_.push_back(c.initial);
    applied_.push_back(c.initial);
  }
  const ProgressCallback user = options_.progress;
  options_.progress = [this, user](const ProgressEvent& event) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      progress_ = current_label_ + ": propagating... iteration " + std::to_string(event.iteration);
      if (event.residue_ratio > 0.0)
        progress_ += ", residue " + fmt::format("{:.3g} %", 100.0 * event.residue_ratio);
    }
    if (user) user(event);
  };
  options_.on_step = nullptr;
  publish_result(1);
  worker_ = std::thread([this] { worker_loop(); });
}

LiveSession::~LiveSession() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

double LiveSession::request(int control, double value) {
  const LiveControl& c = controls_.at(static_cast<std::size_t>(control));
  value = std::clamp(value, c.min, c.max);
  if (c.kind == LiveControlKind::visible) value = value >= 0.5 ? 1.0 : 0.0;
  double& wanted = wanted_[static_cast<std::size_t>(control)];
  if (value == wanted) return value;
  wanted = value;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_[control] = value;  // replaces a value that has not started: coalescing
  }
  wake_.notify_all();
  return value;
}

std::optional<MultiBlockResult> LiveSession::take_result(std::uint64_t& generation) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!result_ || result_generation_ <= generation) return std::nullopt;
  generation = result_generation_;
  std::optional<MultiBlockResult> out = std::move(result_);
  result_.reset();
  return out;
}

std::string LiveSession::progress_text() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

bool LiveSession::busy() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return running_ || !pending_.empty();
}

std::vector<LiveApplied> LiveSession::applied() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return log_;
}

void LiveSession::set_hold(bool on) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    hold_ = on;
  }
  wake_.notify_all();
}

bool LiveSession::wait_idle(double timeout_s) {
  std::unique_lock<std::mutex> lock(mutex_);
  return idle_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                        [this] { return !running_ && pending_.empty(); });
}

std::vector<Change> LiveSession::changes_for(int control, double from, double to) const {
  const LiveControl& c = controls_.at(static_cast<std::size_t>(control));
  switch (c.kind) {
    case LiveControlKind::sun_altitude:
    case LiveControlKind::sun_azimuth: {
      SunSpec sun = sun_.value_or(SunSpec{});
      (c.kind == LiveControlKind::sun_altitude ? sun.altitude_deg : sun.azimuth_deg) = to;
      return {live_change(SetSun{sun})};
    }
    case LiveControlKind::dimming: {
      return {live_change(ScaleFlux{c.layer, "", to / from})};
    }
    case LiveControlKind::reflectance: {
      SetReflectance change{c.layer, {}};
      const std::vector<double>& base = base_rho_.at(static_cast<std::size_t>(control));
      if (state_->prepared().bands() == 1 || !(c.initial > 0.0)) {
        change.reflectance = {to};
      } else {  // keep the colour: every band scaled alike
        for (const double b : base)
          change.reflectance.push_back(std::min(0.999, b * to / c.initial));
      }
      return {live_change(std::move(change))};
    }
    case LiveControlKind::visible: {
      if (to < 0.5) return {live_change(RemoveLayer{c.layer})};
      AddSurfaces add{c.layer, {}, original_.layers, original_.materials};
      const int l = original_.find_layer(c.layer);
      for (const InputSurface& s : original_.surfaces)
        if (s.layer == l) add.surfaces.push_back(s);
      std::vector<Change> out = {live_change(std::move(add))};
      // The surfaces come back with their material's reflectance: re-apply the control's.
      for (std::size_t k = 0; k < controls_.size(); ++k) {
        const LiveControl& r = controls_[k];
        if (r.kind != LiveControlKind::reflectance || r.layer != c.layer) continue;
        if (applied_[k] != r.initial) {
          const std::vector<Change> rho = changes_for(static_cast<int>(k), r.initial, applied_[k]);
          out.insert(out.end(), rho.begin(), rho.end());
        }
      }
      (void)from;
      return out;
    }
  }
  return {};
}

void LiveSession::worker_loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || (!hold_ && !pending_.empty()); });
    if (stop_) return;
    const auto next = pending_.begin();  // one control at a time; the others keep coalescing
    const int control = next->first;
    const double value = next->second;
    pending_.erase(next);
    running_ = true;
    lock.unlock();
    run_one(control, value);
    lock.lock();
    running_ = false;
    if (pending_.empty()) idle_.notify_all();
  }
}

void LiveSession::run_one(int control, double value) {
  const std::size_t k = static_cast<std::size_t>(control);
  const LiveControl& c = controls_[k];
  const double from = applied_[k];
  if (from == value) return;
  LiveApplied entry;
  entry.control = control;
  entry.value = value;
  entry.changes = changes_for(control, from, value);
  current_label_ = c.label + " " + live_value_text(c, from) + " -> " + live_value_text(c, value);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    progress_ = current_label_ + ": correcting...";
  }
  const auto start = Clock::now();
  try {
    for (const Change& change : entry.changes) {
      const ChangeStats stats = apply_change(*state_, change, options_);
      entry.iterations += stats.iterations;
      if (const auto* set_sun = std::get_if<SetSun>(&change.op)) sun_ = set_sun->sun;
    }
    applied_[k] = value;
  } catch (const std::exception& e) {
    entry.error = e.what();
  }
  entry.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::uint64_t generation = 0;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    generation = result_generation_ + 1;
    progress_ = entry.error.empty()
                    ? current_label_ + ": done in " + fmt::format("{:.2f} s", entry.seconds) +
                          " (" + std::to_string(entry.iterations) + " iterations)"
                    : current_label_ + ": not applied: " + entry.error;
    log_.push_back(entry);
  }
  publish_result(generation);
}

void LiveSession::publish_result(std::uint64_t generation) {
  MultiBlockResult result = build_result(*state_);
  const std::lock_guard<std::mutex> lock(mutex_);
  result_ = std::move(result);
  result_generation_ = generation;
}

}  // namespace imrad
