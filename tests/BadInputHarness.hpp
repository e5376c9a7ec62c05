#pragma once
// Shared by the bad-input tests (tests/scenes/test_bad_input.cpp,
// tests/analysis/test_bad_input_foreign.cpp): scratch files, running the real tumble binary
// with a time limit, and the catalogue rows of docs/reliability.md (TUMBLE_CATALOGUE=FILE).
#include <sys/wait.h>
#include <unistd.h>

#include "tests/ScratchDirs.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tumble::test {

namespace fs = std::filesystem;

inline const fs::path kBad = fs::path(TUMBLE_TEST_DATA) / "bad";

inline fs::path work_dir() {
  static const fs::path d = scratch_dir("tumble-bad");
  return d;
}

inline void write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
}

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Replaces every occurrence of from in s.
inline std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}

// One-line substitution in a text that must contain from.
inline std::string edit(std::string t, const std::string& from, const std::string& to) {
  const auto p = t.find(from);
  if (p == std::string::npos) ADD_FAILURE() << "base text lacks '" << from << "'";
  else t.replace(p, from.size(), to);
  return t;
}

struct Outcome {
  bool signalled = false;
  int signal = 0;
  int status = -1;
  std::string err;   // standard error
};

inline Outcome run_tumble(const std::string& args, const std::string& id) {
  const fs::path err = work_dir() / (id + ".stderr");
  const std::string cmd = "timeout -s KILL 120 " + std::string(TUMBLE_BINARY) + " " + args + " > /dev/null 2> '" + err.string() + "' < /dev/null";
  const int rc = std::system(cmd.c_str());
  Outcome o;
  if (rc == -1) return o;
  // system() runs sh -c: a signal in tumble shows as 128 + N from the shell.
  if (WIFSIGNALED(rc)) { o.signalled = true; o.signal = WTERMSIG(rc); }
  else if (WIFEXITED(rc)) {
    o.status = WEXITSTATUS(rc);
    if (o.status > 128) { o.signalled = true; o.signal = o.status - 128; }
  }
  o.err = slurp(err);
  return o;
}

// The message as the docs show it: the scratch folder stripped, one line.
inline std::string shown(std::string m) {
  m = replace_all(m, work_dir().string() + "/", "");
  m = replace_all(m, kBad.string() + "/", "tests/data/bad/");
  while (!m.empty() && (m.back() == '\n' || m.back() == '\r')) m.pop_back();
  m = replace_all(m, "\n", " / ");
  m = replace_all(m, "|", "\\|");
  std::string out;   // bytes outside printable ASCII as \xNN (binary garbage quoted back)
  for (unsigned char ch : m) {
    if (ch >= 32 && ch < 127) { out += static_cast<char>(ch); continue; }
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", ch);
    out += buf;
  }
  return out;
}

inline void catalogue(const std::string& id, const std::string& what, const std::string& result) {
  const char* path = std::getenv("TUMBLE_CATALOGUE");
  if (!path || !*path) return;
  std::ofstream(path, std::ios::app) << "| " << id << " | " << what << " | " << result << " |\n";
}

}  // namespace tumble::test
