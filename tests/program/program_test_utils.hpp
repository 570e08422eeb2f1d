#pragma once
/// \file
/// \brief Helpers of the program tests: fresh scratch folders, small files, the CSV and
/// JSON outputs read back, and the message a case text is refused with.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "case_parser.hpp"

namespace squall::program::test {

/// \brief An empty folder `name` under the test's working folder, made afresh.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::current_path() / ("scratch-" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& p, std::string_view text) {
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// \brief Whether the file at p starts with the PNG signature.
inline bool is_png(const std::filesystem::path& p) { return read_text(p).substr(0, 8) == "\x89PNG\r\n\x1a\n"; }

/// \brief Whether text ends with tail (a log's last line).
inline bool ends_with(const std::string& text, const std::string& tail) {
  return text.size() >= tail.size() && text.compare(text.size() - tail.size(), tail.size(), tail) == 0;
}

/// \brief The numeric rows of CSV text after its header line (returned in `header`).
inline std::vector<std::vector<double>> csv_rows(const std::string& text, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> r;
    std::istringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) r.push_back(std::stod(f));
    rows.push_back(r);
  }
  return rows;
}

/// \brief csv_rows of the file `p`.
inline std::vector<std::vector<double>> read_csv(const std::filesystem::path& p, std::string& header) {
  return csv_rows(read_text(p), header);
}

/// \brief The columns of CSV text by name: `names` gets the header's names, the result
/// one vector per column.
inline std::vector<std::vector<double>> csv_columns(const std::string& text, std::vector<std::string>& names) {
  std::istringstream in(text);
  std::string line, tok;
  std::getline(in, line);
  names.clear();
  for (std::istringstream h(line); std::getline(h, tok, ',');) names.push_back(tok);
  std::vector<std::vector<double>> cols(names.size());
  while (std::getline(in, line)) {
    std::istringstream r(line);
    for (std::size_t c = 0; c < names.size() && std::getline(r, tok, ','); ++c) cols[c].push_back(std::stod(tok));
  }
  return cols;
}

/// \brief Column `name` of csv_columns' result; throws when there is none.
inline std::vector<double> column(const std::vector<std::vector<double>>& cols, const std::vector<std::string>& names,
                                  const std::string& name) {
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return cols[c];
  throw std::runtime_error("no column " + name);
}

/// \brief The number of `"key":` in JSON text (summary.json); throws when it is absent.
inline double json_field(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\":");
  if (at == std::string::npos) throw std::runtime_error("no \"" + key + "\" in the JSON text");
  return std::stod(text.substr(text.find(':', at) + 1));
}

/// \brief The message case text is refused with as case.toml in /cases, "" when it parses.
inline std::string case_error_of(const std::string& text) {
  try {
    (void)parse_case_text(text, "case.toml", "/cases");
  } catch (const case_error& e) {
    return e.what();
  }
  return "";
}

/// \brief A modes file of one chordwise bending mode of an airfoil, dy = (x - 0.25)^2 on
/// nine nodes of its chord line (grid units), `hz` Hz and generalised mass `kg` per unit
/// displacement (both written to round-trip).
inline std::string camber_modes(double hz, double kg) {
  std::ostringstream s;
  s.precision(17);
  s << "squall-modes 1\nunits grid\nnormalisation generalised-mass\nnodes 9\n";
  for (int i = 0; i <= 8; ++i) s << i / 8.0 << " 0 0\n";
  s << "mode 1 frequency_hz " << hz << " generalised_mass " << kg << "\n";
  for (int i = 0; i <= 8; ++i) s << "0 " << (i / 8.0 - 0.25) * (i / 8.0 - 0.25) << " 0\n";
  return s.str();
}

/// \brief Removes this process's scratch folders at exit.
struct scratch_cleanup {
  ~scratch_cleanup() {
    std::error_code ec;
    std::filesystem::remove_all(std::filesystem::current_path() / ("scratch-" + std::to_string(::getpid())), ec);
  }
};

}  // namespace squall::program::test
