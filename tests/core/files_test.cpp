#include "core/files.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"

namespace {

std::string temp_dir() {
  auto dir = std::filesystem::temp_directory_path() /
             ("di-core-test-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
              "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::create_directories(dir);
  return dir.string();
}

TEST(Files, AtomicWriteReplacesWholeFileAndLeavesNoTemporary) {
  std::string dir = temp_dir();
  std::string path = dir + "/out.txt";
  di::write_file_atomically(path, "first");
  di::write_file_atomically(path, "second, longer");
  EXPECT_EQ(di::read_file(path), "second, longer");
  int entries = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    (void)e;
    ++entries;
  }
  EXPECT_EQ(entries, 1);
  std::filesystem::remove_all(dir);
}

TEST(Files, WriteIntoMissingDirectoryIsAnInputErrorAndCreatesNothing) {
  std::string dir = temp_dir();
  EXPECT_THROW(di::write_file_atomically(dir + "/no/such/dir/out.txt", "x"), di::InputError);
  EXPECT_FALSE(std::filesystem::exists(dir + "/no"));
  std::filesystem::remove_all(dir);
}

TEST(Files, ReadingMissingFileOrDirectoryNamesThePath) {
  try {
    di::read_file("/nonexistent/file.pddl");
    FAIL() << "expected an InputError";
  } catch (const di::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/file.pddl"), std::string::npos);
  }
  EXPECT_THROW(di::read_file("/tmp"), di::InputError);
}

TEST(Errors, LocationIsPrefixedAsFileLineColumn) {
  di::InputError e(di::SourceLocation{"d.pddl", 3, 7}, "expected ')'");
  EXPECT_STREQ(e.what(), "d.pddl:3:7: expected ')'");
  EXPECT_EQ(e.detail(), "expected ')'");
  EXPECT_EQ(e.where().line, 3);
}

}  // namespace
