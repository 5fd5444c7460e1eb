#include "io/output/atomic_file.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "tests/io/temp_dir.hpp"

namespace imrad {
namespace {

using test::list_dir;
using test::read_text;

TEST(AtomicFile, WritesTextAndCreatesParentDirectories) {
  test::TempDir dir;
  const auto target = dir.path() / "a" / "b" / "out.txt";
  write_text_atomically(target, "hello\n");
  EXPECT_EQ(read_text(target), "hello\n");
  EXPECT_EQ(list_dir(target.parent_path()), std::vector<std::string>{"out.txt"});
}

TEST(AtomicFile, TempFileIsAHiddenSiblingOfTheTarget) {
  test::TempDir dir;
  const auto target = dir.path() / "out.csv";
  std::filesystem::path seen;
  write_atomically(target, [&](const std::filesystem::path& temp) {
    seen = temp;
    std::ofstream(temp) << "x";
    // While writing, only the temporary exists: the target appears only by the rename.
    EXPECT_FALSE(std::filesystem::exists(target));
  });
  EXPECT_EQ(seen.parent_path(), target.parent_path());
  EXPECT_EQ(seen.filename().string().rfind(".out.csv.tmp-", 0), 0u) << seen;
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"out.csv"});
  EXPECT_EQ(read_text(target), "x");
}

TEST(AtomicFile, ThrowingWriterLeavesOldFileIntactAndNoTemporary) {
  test::TempDir dir;
  const auto target = dir.path() / "stats.json";
  write_text_atomically(target, "old contents");
  EXPECT_THROW(write_atomically(target,
                                [&](const std::filesystem::path& temp) {
                                  std::ofstream(temp) << "half-writ";
                                  throw std::runtime_error("disk full");
                                }),
               std::runtime_error);
  EXPECT_EQ(read_text(target), "old contents");
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"stats.json"});
}

TEST(AtomicFile, OverwritesAnExistingFile) {
  test::TempDir dir;
  const auto target = dir.path() / "t.txt";
  write_text_atomically(target, "first, longer text");
  write_text_atomically(target, "second");
  EXPECT_EQ(read_text(target), "second");
  EXPECT_EQ(list_dir(dir.path()), std::vector<std::string>{"t.txt"});
}

}  // namespace
}  // namespace imrad
