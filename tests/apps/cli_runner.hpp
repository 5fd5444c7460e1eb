#pragma once
// Runs the built imrad command in a scratch folder and captures its exit status and stderr.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace imrad::testing {

struct CommandResult {
  int status = -1;
  std::string err;
};

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("imrad_cli_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs a shell command line (which starts imrad itself) in `dir`'s terms: stderr and stdout
// to dir/stderr.txt and dir/stdout.txt.
inline CommandResult run_imrad_command(const std::string& command_line,
                                       const std::filesystem::path& dir) {
  const auto err_path = dir / "stderr.txt";
  const std::string command =
      command_line + " 2> '" + err_path.string() + "' > '" + (dir / "stdout.txt").string() + "'";
  const int raw = std::system(command.c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = read_file(err_path);
  return r;
}

inline CommandResult run_imrad(const std::string& args, const std::filesystem::path& dir) {
  return run_imrad_command(std::string("'") + IMRAD_EXE + "' " + args, dir);
}

// Parses a CSV with a header row into column name → values.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  double at(std::size_t row, const std::string& column) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == column) return rows.at(row).at(c);
    throw std::runtime_error("no column " + column);
  }
};

inline Csv read_csv(const std::filesystem::path& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string field;
    std::vector<std::string> fields;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    if (first) {
      csv.header = fields;
      first = false;
      continue;
    }
    std::vector<double> row;
    for (const std::string& f : fields) row.push_back(std::stod(f));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace imrad::testing
