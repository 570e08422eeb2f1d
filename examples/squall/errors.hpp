#pragma once
/// \file
/// \brief The program's error types and the exit status each maps to (design.md: 0 done,
/// 2 bad input, 3 diverged; 4 a part not implemented yet; 1 anything unexpected). Bad
/// input of any kind is a squall::input_error (io/input_error.hpp), also from the library.

#include <exception>
#include <stdexcept>
#include <string>

#include "squall/io/input_error.hpp"

namespace squall::program {

/// \brief Exit statuses of the squall program.
enum exit_status : int {
  exit_ok = 0,               ///< done (a steady run that stopped at `iterations` included)
  exit_internal = 1,         ///< unexpected failure (I/O error writing outputs, bug)
  exit_bad_input = 2,        ///< case file, grid, modes or command line rejected
  exit_diverged = 3,         ///< NaN or non-positive density/pressure
  exit_not_implemented = 4,  ///< the requested part of the program is not written yet
};

/// \brief An error in a case file. what() is `case.toml:12: WHAT` (or `case.toml:12:7:`
/// with a column, `case.toml: WHAT` without a line), the form editors jump to; file()
/// is the case file and location() "line 12" as squall::input_error has them.
class case_error : public input_error {
 public:
  case_error(std::string source, int line, const std::string& what, int column = 0)
      : input_error(source, line > 0 ? "line " + std::to_string(line) : std::string(), what),
        m_line(line),
        m_message(source + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                  (line > 0 && column > 0 ? ":" + std::to_string(column) : std::string()) + ": " + what) {}
  const char* what() const noexcept override { return m_message.c_str(); }
  /// \brief The case file (path as given, or `builtin:NAME`).
  const std::string& source() const noexcept { return file(); }
  /// \brief 1-based line in the case file, 0 when the error is not tied to a line.
  int line() const noexcept { return m_line; }

 private:
  int m_line = 0;
  std::string m_message;
};

/// \brief A command-line error (unknown command or option, missing value): exit 2.
class usage_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief The solution diverged (exit 3); the message names block, cell and iteration.
class diverged_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A part of the program that is not written yet (exit 4).
class not_implemented_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief An output could not be written (exit 1): disk full, permission denied.
class output_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief What an error that ends a command means: the words the console and run.log
/// introduce its message with, and the exit status, both by its kind.
struct error_report {
  const char* prefix;
  exit_status status;
};
inline error_report report_of(const std::exception& e) {
  if (dynamic_cast<const usage_error*>(&e)) return {"squall: ", exit_bad_input};
  if (dynamic_cast<const input_error*>(&e)) return {"squall: error: ", exit_bad_input};
  if (dynamic_cast<const diverged_error*>(&e)) return {"squall: diverged: ", exit_diverged};
  if (dynamic_cast<const not_implemented_error*>(&e)) return {"squall: not implemented yet: ", exit_not_implemented};
  return {"squall: internal error: ", exit_internal};
}

}  // namespace squall::program
