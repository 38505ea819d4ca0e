// The fixture of the tests/cli tests that write their own input files: a
// scratch directory of its own for each test, empty at the start.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_pathcast.h"

namespace pathcast::testing {

class ScratchTest : public ::testing::Test {
 protected:
  // dir_ = the scratch directory / PREFIX_<this test's name>, made empty.
  void make_dir(const std::string& prefix) {
    dir_ = std::filesystem::path(scratch_dir()) /
           (prefix + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }

  // Writes `text` to dir_/`name`; returns the file's path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path file = dir_ / name;
    std::ofstream(file) << text;
    return file.string();
  }

  std::filesystem::path dir_;
};

}  // namespace pathcast::testing
