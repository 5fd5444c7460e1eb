// Faults while writing (SPEC.md §3): a full disk (simulated with a file-size limit, whose
// writes fail as a full disk's do) is one line naming the file and the reason, exit 1; SIGTERM
// ends a run as Ctrl-C does. Either way no partial file and no temporary is left: every file
// in the output folder is complete, and the series names only files that exist.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <algorithm>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/apps/cli_runner.hpp"

extern char** environ;

namespace imrad {
namespace {

using testing::read_file;
using testing::run_imrad_command;
using testing::scratch_dir;

const std::string kScenes = std::string(IMRAD_SOURCE_DIR) + "/data/scenes/";

bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() &&
         text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

// Every file is complete and no temporary (".NAME.tmp-PID-N") is left.
void expect_only_complete_files(const std::filesystem::path& out) {
  if (!std::filesystem::exists(out)) return;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(out)) {
    const std::string name = entry.path().filename().string();
    EXPECT_NE(name.front(), '.') << "temporary left: " << entry.path();
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    const std::string text = read_file(entry.path());
    if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(text)) << "incomplete: " << entry.path();
    } else if (ext == ".vtu" || ext == ".vtm" || ext == ".pvd") {
      EXPECT_TRUE(ends_with(text, "</VTKFile>\n")) << "incomplete: " << entry.path();
    }
  }
  // The series lists complete steps only.
  const std::string series = read_file(out / "solve.pvd");
  const std::string attribute = "file=\"";
  for (std::size_t at = series.find(attribute); at != std::string::npos;
       at = series.find(attribute, at + 1)) {
    const std::size_t begin = at + attribute.size();
    const std::string file = series.substr(begin, series.find('"', begin) - begin);
    EXPECT_TRUE(std::filesystem::exists(out / file)) << file;
  }
}

// A full disk, at several points of a solve that saves its state too: the first write that
// fails names its file and the system's reason, exit 1. (ulimit -f: writes past the limit
// fail with EFBIG once SIGXFSZ is ignored, as writes to a full disk fail with ENOSPC.)
TEST(Faults, AFullDiskIsOneLineExitOneAndNoPartialFile) {
  const auto dir = scratch_dir("full_disk");
  int failed_runs = 0;
  for (const int limit_kb : {1, 4, 8, 16, 32, 64}) {
    const auto out = dir / ("out_" + std::to_string(limit_kb));
    const std::string command = "bash -c \"trap '' XFSZ; ulimit -f " + std::to_string(limit_kb) +
                                "; exec '" + IMRAD_EXE + "' solve '" + kScenes +
                                "occluder.json' -o '" + out.string() + "' --save-state '" +
                                (out / "solved.state").string() + "' --quiet\"";
    const auto r = run_imrad_command(command, dir);
    SCOPED_TRACE("limit " + std::to_string(limit_kb) + " KB");
    expect_only_complete_files(out);
    if (r.status == 0) continue;  // everything fitted
    ++failed_runs;
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(r.err.rfind("imrad: cannot write " + out.string(), 0), 0u) << r.err;
    EXPECT_TRUE(r.err.find("File too large") != std::string::npos ||
                r.err.find("No space left on device") != std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_GE(failed_runs, 3);
}

// Starts `imrad solve SCENE -o OUT --quiet`, its stdout discarded, its stderr to `err` (or
// discarded).
pid_t start_solve(const std::string& scene, const std::filesystem::path& out,
                  const std::filesystem::path& err = "/dev/null") {
  std::vector<std::string> args = {IMRAD_EXE, "solve", scene, "-o", out.string(), "--quiet"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t quiet;
  posix_spawn_file_actions_init(&quiet);
  posix_spawn_file_actions_addopen(&quiet, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&quiet, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, IMRAD_EXE, &quiet, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&quiet);
  return spawned == 0 ? pid : -1;
}

// Whether a temporary (a name starting with '.') is in `out` now.
bool temporary_in(const std::filesystem::path& out) {
  std::error_code ec;
  for (auto it = std::filesystem::recursive_directory_iterator(out, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
    if (it->path().filename().string().front() == '.') return true;
  return false;
}

// Sends the signal, waits for the process and checks it ended by that signal.
void expect_ended_by(pid_t pid, int signal_number) {
  ASSERT_EQ(::kill(pid, signal_number), 0);
  int raw = 0;
  ASSERT_EQ(::waitpid(pid, &raw, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(raw)) << "status " << raw;
  EXPECT_EQ(WTERMSIG(raw), signal_number);
}

// SIGTERM and SIGINT at several moments of a run with changes (a time step after each): the
// process ends by the signal, and what it leaves is complete.
TEST(Faults, SigtermEndsARunAsCtrlCDoesAndLeavesNoPartialFile) {
  const auto dir = scratch_dir("sigterm");
  const std::string scene = kScenes + "daylit_office_changes.json";
  int k = 0;
  for (const int delay_ms : {300, 1200, 2500, 4000}) {
    const int signal_number = (k++ % 2 == 0) ? SIGTERM : SIGINT;
    const auto out = dir / ("out_" + std::to_string(delay_ms));
    const pid_t pid = start_solve(scene, out);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
    SCOPED_TRACE("signal " + std::to_string(signal_number) + " after " + std::to_string(delay_ms) +
                 " ms");
    expect_ended_by(pid, signal_number);
    expect_only_complete_files(out);
  }
}

// The signal arrives while a file is being written (its temporary seen in the folder): the
// temporary goes with the process.
TEST(Faults, ASignalDuringAWriteLeavesNoTemporary) {
  const auto dir = scratch_dir("signal_in_write");
  const std::string scene = kScenes + "daylit_office_changes.json";
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const auto out = dir / ("out_" + std::to_string(signal_number));
    const pid_t pid = start_solve(scene, out);
    ASSERT_GT(pid, 0);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!temporary_in(out) && std::chrono::steady_clock::now() < give_up) {
    }
    SCOPED_TRACE("signal " + std::to_string(signal_number));
    expect_ended_by(pid, signal_number);
    expect_only_complete_files(out);
  }
}

// The output folder deleted while the run writes into it: the next write is one line naming
// the folder and exit 1, not a folder made again with a series naming steps that are gone.
TEST(Faults, AnOutputFolderThatVanishesIsOneLineExitOne) {
  const auto dir = scratch_dir("vanished");
  const auto out = dir / "out";
  const auto err = dir / "stderr.txt";
  const pid_t pid = start_solve(kScenes + "daylit_office_changes.json", out, err);
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(out / "steps" / "step_0000.vtm") &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // The run writes on meanwhile: a temporary it renames away can fail the removal, so again.
  std::error_code ec;
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::filesystem::remove_all(out, ec);
    if (!ec) break;
  }
  ASSERT_FALSE(ec) << ec.message();
  int raw = 0;
  ASSERT_EQ(::waitpid(pid, &raw, 0), pid);
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  const std::string message = read_file(err);
  // The folder itself, or the file being written when it went.
  EXPECT_EQ(message.rfind("imrad: cannot write " + out.string(), 0), 0u) << message;
  EXPECT_NE(message.find(": No such file or directory\n"), std::string::npos) << message;
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  expect_only_complete_files(out);
}

}  // namespace
}  // namespace imrad
