#pragma once
// Scratch folders of a test process, under the temporary directory: created empty, and
// removed when the process ends unless one of its tests failed (then they stay, for a look).
// ctest runs every test in a process of its own, so folders named by the process id would
// otherwise pile up, hundreds per run of the suite.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace tumble::test {

inline std::filesystem::path scratch_dir(const std::string& stem) {
  struct Registry {
    std::vector<std::filesystem::path> dirs;
    ~Registry() {
      if (::testing::UnitTest::GetInstance()->Failed()) return;
      for (const auto& d : dirs) {
        std::error_code ignored;  // nothing to do about a folder that cannot go
        std::filesystem::remove_all(d, ignored);
      }
    }
  };
  static Registry registry;
  const auto d = std::filesystem::temp_directory_path() / (stem + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  registry.dirs.push_back(d);
  return d;
}

}  // namespace tumble::test
