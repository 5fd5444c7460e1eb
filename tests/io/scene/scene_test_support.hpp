#pragma once
// Helpers for the scene-loader tests: a private temporary folder to write scenes, OBJ and MTL
// files into, and a check that a bad input fails with one InputError line.
#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>

#include "io/input_error.hpp"
#include "io/scene/scene_loader.hpp"

namespace imrad::test {

class SceneDir {
 public:
  SceneDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("imrad-scene-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~SceneDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  SceneDir(const SceneDir&) = delete;
  SceneDir& operator=(const SceneDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

  std::filesystem::path write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = path_ / name;
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }

  // Parses `json` as if it were "scene.json" in this folder (short names in messages).
  Scene parse(const std::string& json) const { return parse_scene(json, "scene.json", path_); }
  SceneFile parse_file(const std::string& json) const {
    return parse_scene_file(json, "scene.json", path_);
  }

 private:
  std::filesystem::path path_;
};

// The message of the InputError `action` throws ("" and a test failure if none).
inline std::string input_error_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& error) {
    return error.what();
  } catch (const std::exception& error) {
    ADD_FAILURE() << "expected InputError, got another exception: " << error.what();
    return {};
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return {};
}

// The message is one line and contains every one of `parts`.
inline void expect_one_line_with(const std::string& message,
                                 std::initializer_list<std::string> parts) {
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const std::string& part : parts)
    EXPECT_NE(message.find(part), std::string::npos) << "missing '" << part << "' in: " << message;
}

inline std::string scene_error(const SceneDir& dir, const std::string& json) {
  return input_error_of([&] { dir.parse(json); });
}

}  // namespace imrad::test
