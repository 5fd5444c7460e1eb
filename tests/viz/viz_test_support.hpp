#pragma once
// Shared by the viewer tests: scratch folders, running the imrad command, reading PNGs back.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace imrad::viz_test {

// A fresh folder per test, removed afterwards.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name =
        "imrad_viz_tests-" + std::to_string(static_cast<long>(::getpid())) + "-" + tag;
    if (info != nullptr) name += std::string("-") + info->test_suite_name() + "-" + info->name();
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct RunResult {
  int status = -1;
  std::string out, err;
};

// Runs `imrad ARGS` (prefix: e.g. "env -u DISPLAY") with stdout and stderr captured in dir.
inline RunResult run_imrad(const std::string& args, const std::filesystem::path& dir,
                           const std::string& prefix = "") {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = prefix + " '" + IMRAD_EXE + "' " + args + " > '" + out.string() +
                              "' 2> '" + err.string() + "'";
  const int raw = std::system(command.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

// Debian's VTK renders through X even off screen; scripts/test provides one with xvfb-run.
inline bool has_display() {
  const char* display = std::getenv("DISPLAY");
  return display != nullptr && *display != '\0';
}

// In CI (CI set) a missing display is a failure: the viewer's tests must run there. Elsewhere
// (a developer's ctest without xvfb-run) they skip.
inline bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && *ci != '\0' && std::string(ci) != "false";
}

}  // namespace imrad::viz_test

#define IMRAD_REQUIRE_DISPLAY()                                                                  \
  do {                                                                                           \
    if (!imrad::viz_test::has_display()) {                                                       \
      if (imrad::viz_test::in_ci()) GTEST_FAIL() << "no X display in CI: run under xvfb-run -a"; \
      GTEST_SKIP() << "no X display (DISPLAY unset): run under xvfb-run -a";                     \
    }                                                                                            \
  } while (false)

namespace imrad::viz_test {

using Rgb = std::array<int, 3>;

struct Image {
  int width = 0, height = 0;
  std::vector<Rgb> pixels;  // row 0 at the bottom (VTK's order)
  const Rgb& at(int x, int y) const {
    return pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                  static_cast<std::size_t>(x)];
  }
};

inline Image read_png(const std::filesystem::path& path) {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.string().c_str());
  reader->Update();
  Image image;
  int dims[3] = {0, 0, 0};
  reader->GetOutput()->GetDimensions(dims);
  image.width = dims[0];
  image.height = dims[1];
  auto* scalars =
      vtkUnsignedCharArray::SafeDownCast(reader->GetOutput()->GetPointData()->GetScalars());
  if (scalars == nullptr) return image;
  const int components = scalars->GetNumberOfComponents();
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i) {
    Rgb rgb{};
    for (int c = 0; c < 3; ++c)
      rgb[static_cast<std::size_t>(c)] =
          scalars->GetValue(i * components + std::min(c, components - 1));
    image.pixels.push_back(rgb);
  }
  return image;
}

inline bool near(const Rgb& a, const Rgb& b, int tolerance) {
  for (std::size_t c = 0; c < 3; ++c) {
    if (std::abs(a[c] - b[c]) > tolerance) return false;
  }
  return true;
}

}  // namespace imrad::viz_test
