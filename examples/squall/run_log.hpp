#pragma once
/// \file
/// \brief run.log: what a run prints, also kept in its output folder (issue: "a run
/// log"), so the folder says how its files came about after the terminal is gone. A
/// stream buffer that writes to two others (the console's and the file's); the log is
/// a running record, flushed line by line, not a result file: it is not renamed into
/// place, and under mpirun only rank 0 writes it (the others print nothing).

#include <exception>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <streambuf>
#include <string>

#include "errors.hpp"

namespace squall::program {

/// \brief Writes every character to both buffers.
class tee_buf : public std::streambuf {
 public:
  tee_buf(std::streambuf* a, std::streambuf* b) : m_a(a), m_b(b) {}

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    const bool ok_a = m_a->sputc(ch) != traits_type::eof();
    if (m_b) m_b->sputc(ch);  // a full disk loses the log, never the run
    if (ch == '\n' && m_b) m_b->pubsync();
    return ok_a ? c : traits_type::eof();
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    const std::streamsize w = m_a->sputn(s, n);
    if (m_b) {
      m_b->sputn(s, n);
      m_b->pubsync();
    }
    return w;
  }
  int sync() override {
    if (m_b) m_b->pubsync();
    return m_a->pubsync();
  }

 private:
  std::streambuf* m_a;
  std::streambuf* m_b;
};

/// \brief `out` teed into DIR/run.log for the lifetime of the object; a restart appends
/// to the log of the run it continues.
class run_log {
 public:
  run_log(std::ostream& out, const std::filesystem::path& dir, bool write_file, bool append)
      : m_file(write_file ? std::ofstream(dir / "run.log", std::ios::binary | (append ? std::ios::app : std::ios::trunc))
                          : std::ofstream()),
        m_buf(out.rdbuf(), m_file.is_open() ? m_file.rdbuf() : nullptr),
        m_stream(&m_buf) {}
  std::ostream& stream() { return m_stream; }
  /// \brief The run's error, as the last line of the log, introduced as on the console
  /// (which gets it from the caller's handler).
  void error(const std::exception& e) {
    if (m_file.is_open()) m_file << report_of(e).prefix << e.what() << "\n" << std::flush;
  }

 private:
  std::ofstream m_file;
  tee_buf m_buf;
  std::ostream m_stream;
};

/// \brief Run f(log stream) with the log teed into DIR/run.log; an exception's message is
/// appended to the file before it goes on to the caller.
template <class F>
int with_run_log(std::ostream& out, const std::filesystem::path& dir, bool write_file, bool append, F&& f) {
  run_log log(out, dir, write_file, append);
  try {
    const int status = f(log.stream());
    log.stream().flush();
    return status;
  } catch (const std::exception& e) {
    log.stream().flush();
    log.error(e);
    throw;
  }
}

}  // namespace squall::program
