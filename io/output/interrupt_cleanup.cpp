#include "io/output/interrupt_cleanup.hpp"

#include <pthread.h>

#include <csignal>
#include <mutex>
#include <set>
#include <system_error>
#include <thread>

namespace imrad {
namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}

std::set<std::filesystem::path>& registry() {
  static std::set<std::filesystem::path> paths;
  return paths;
}

sigset_t interrupt_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// Waits for SIGINT or SIGTERM, removes the temporaries (holding the registry, so no write
// starts a new one meanwhile), then lets the signal's default action end the process: the
// exit status says which signal it was, as without the watcher.
[[noreturn]] void watch(sigset_t signals) {
  int signal_number = SIGTERM;
  while (sigwait(&signals, &signal_number) != 0) {
  }
  std::lock_guard<std::mutex> hold(registry_mutex());
  for (const std::filesystem::path& path : registry()) {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
  std::signal(signal_number, SIG_DFL);
  pthread_sigmask(SIG_UNBLOCK, &signals, nullptr);
  std::raise(signal_number);
  std::_Exit(128 + signal_number);  // not reached: the default action terminates
}

}  // namespace

void clean_up_temporaries_on_interrupt() {
  const sigset_t signals = interrupt_signals();
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  std::thread(watch, signals).detach();
}

TemporaryInFlight::TemporaryInFlight(std::filesystem::path path) : path_(std::move(path)) {
  std::lock_guard<std::mutex> hold(registry_mutex());
  registry().insert(path_);
}

TemporaryInFlight::~TemporaryInFlight() {
  std::lock_guard<std::mutex> hold(registry_mutex());
  registry().erase(path_);
}

}  // namespace imrad
