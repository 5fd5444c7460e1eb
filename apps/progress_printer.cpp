#include "apps/progress_printer.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>

namespace imrad {

ProgressPrinter::ProgressPrinter(bool quiet)
    : quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressPrinter::~ProgressPrinter() {
  if (line_open_) std::fputs("\n", stderr);
}

ProgressCallback ProgressPrinter::callback() {
  return [this](const ProgressEvent& e) { print(e); };
}

void ProgressPrinter::message(const std::string& text) {
  if (quiet_) return;
  if (line_open_) std::fputs("\n", stderr);
  line_open_ = false;
  std::fputs(("imrad: " + text + "\n").c_str(), stderr);
}

void ProgressPrinter::print(const ProgressEvent& e) {
  if (quiet_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string line = fmt::format("[{:7.1f} s] {}", elapsed, e.phase);
  if (!e.layer.empty()) line += fmt::format(" layer '{}'", e.layer);
  if (e.iteration > 0) line += fmt::format(" iteration {}", e.iteration);
  if (e.total > 0) line += fmt::format(" {}/{} receivers", e.done, e.total);
  if (e.residue_ratio > 0.0) line += fmt::format(" residue {:.4g}", e.residue_ratio);
  if (e.threshold > 0.0) line += fmt::format(" threshold {:.3g}", e.threshold);
  if (e.shot_s > 0.0) line += fmt::format(" shot {:.2f} s", e.shot_s);
  if (e.estimate_s > 0.0) line += fmt::format(", about {:.0f} s to go", e.estimate_s);
  if (terminal_) {
    std::fputs(("\r\033[K" + line).c_str(), stderr);
    line_open_ = true;
  } else {
    std::fputs((line + "\n").c_str(), stderr);
  }
  std::fflush(stderr);
}

}  // namespace imrad
