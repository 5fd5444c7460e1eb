// The solver settings table: the docs' settings table is the one the code makes, and every
// default lies in its own range.
#include "solver/scene/solver_settings_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace imrad {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(SolverSettingsTable, TheDocsShowTheTableTheCodeMakes) {
  const std::string path = std::string(IMRAD_SOURCE_DIR) + "/docs/user/scene-format.md";
  const std::string doc = read_file(path);
  const std::string begin = "<!-- solver settings table: made by solver_settings_markdown() -->\n";
  const std::string end = "<!-- end of solver settings table -->";
  const auto a = doc.find(begin);
  const auto b = doc.find(end);
  ASSERT_NE(a, std::string::npos) << path << " has no solver settings table";
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(doc.substr(a + begin.size(), b - a - begin.size()), solver_settings_markdown())
      << "paste this table into " << path << ":\n"
      << solver_settings_markdown();
}

TEST(SolverSettingsTable, EveryDefaultLiesInItsRangeOrChoices) {
  const SolverSettings defaults;
  for (const SolverSettingInfo& info : solver_setting_table()) {
    const std::string text = info.value_text(defaults);
    if (info.is_text()) {
      bool listed = false;
      for (std::string_view c : info.choices)
        listed = listed || (text.size() == c.size() + 2 && text.substr(1, c.size()) == c);
      EXPECT_TRUE(listed) << info.key;
    } else {
      EXPECT_TRUE(info.range.contains(std::stod(text))) << info.key;
    }
    EXPECT_EQ(find_solver_setting(info.key), &info);
  }
  EXPECT_EQ(find_solver_setting("relative_eror"), nullptr);
}

}  // namespace
}  // namespace imrad
