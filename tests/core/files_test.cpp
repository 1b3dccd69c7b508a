#include "core/files.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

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

// What write_file_atomically throws ("" when it does not).
std::string write_error(const std::string& path, const std::string& content = "new") {
  try {
    di::write_file_atomically(path, content);
  } catch (const di::InputError& e) {
    return e.what();
  }
  return "";
}

mode_t mode_of(const std::string& path) {
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0) << path;
  return st.st_mode & 07777;
}

TEST(Files, AtomicWriteGoesThroughSymlinksToTheirTarget) {
  const std::string dir = temp_dir();
  di::write_file_atomically(dir + "/target", "old");
  std::filesystem::create_symlink("target", dir + "/link");
  std::filesystem::create_symlink("link", dir + "/link2");  // a chain
  di::write_file_atomically(dir + "/link2", "new");
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/link2"));
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/link"));
  EXPECT_EQ(di::read_file(dir + "/target"), "new");
  EXPECT_EQ(di::resolve_output_path(dir + "/link2"), dir + "/target");
  // A dangling link creates its target, as the shell's `>` does.
  std::filesystem::create_symlink("absent", dir + "/dangling");
  di::write_file_atomically(dir + "/dangling", "made");
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/dangling"));
  EXPECT_EQ(di::read_file(dir + "/absent"), "made");
  std::filesystem::create_symlink("loop-b", dir + "/loop-a");
  std::filesystem::create_symlink("loop-a", dir + "/loop-b");
  EXPECT_NE(write_error(dir + "/loop-a").find("symbolic links"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Files, AtomicWriteKeepsTheModeOfAnExistingFileAndTheUmaskForANewOne) {
  const std::string dir = temp_dir();
  const std::string path = dir + "/kept";
  di::write_file_atomically(path, "old");
  ::chmod(path.c_str(), 0640);
  di::write_file_atomically(path, "new");
  EXPECT_EQ(mode_of(path), 0640u);
  ::chmod(path.c_str(), 0755);
  di::write_file_atomically(path, "newer");
  EXPECT_EQ(mode_of(path), 0755u);
  const mode_t mask = ::umask(027);
  di::write_file_atomically(dir + "/fresh", "x");
  ::umask(mask);
  EXPECT_EQ(mode_of(dir + "/fresh"), 0640u);
  std::filesystem::remove_all(dir);
}

TEST(Files, AtomicWriteRefusesWhatIsNeitherARegularFileNorAbsent) {
  const std::string dir = temp_dir();
  // A device node (through a symlink: no privileges needed to make one), a FIFO, a directory.
  std::filesystem::create_symlink("/dev/null", dir + "/null");
  ASSERT_EQ(::mkfifo((dir + "/fifo").c_str(), 0600), 0);
  std::filesystem::create_directory(dir + "/sub");
  for (const auto& [name, kind] : {std::pair{"null", "a character device"},
                                   std::pair{"fifo", "a FIFO"}, std::pair{"sub", "a directory"}}) {
    const std::string path = dir + "/" + name;
    const std::string error = write_error(path);
    EXPECT_NE(error.find(kind), std::string::npos) << error;
    EXPECT_NE(error.find(path + ":"), std::string::npos) << error;
    EXPECT_THROW(di::check_output_path(path), di::InputError) << path;
  }
  EXPECT_TRUE(std::filesystem::is_symlink(dir + "/null"));
  EXPECT_TRUE(std::filesystem::is_fifo(dir + "/fifo"));
  EXPECT_TRUE(std::filesystem::is_directory(dir + "/sub"));
  EXPECT_NO_THROW(di::check_output_path(dir + "/absent"));
  EXPECT_NO_THROW(di::check_output_path("-"));
  EXPECT_THROW(di::check_output_path(dir + "/no/such/dir/file"), di::InputError);
  std::filesystem::remove_all(dir);
}

TEST(Files, SameFileIsDeviceAndInodeThroughLinks) {
  const std::string dir = temp_dir();
  di::write_file_atomically(dir + "/a", "a");
  di::write_file_atomically(dir + "/b", "a");
  std::filesystem::create_symlink("a", dir + "/sym");
  std::filesystem::create_hard_link(dir + "/a", dir + "/hard");
  EXPECT_TRUE(di::same_file(dir + "/a", dir + "/sym"));
  EXPECT_TRUE(di::same_file(dir + "/hard", dir + "/sym"));
  EXPECT_TRUE(di::same_file(dir + "/a", dir + "/./a"));
  EXPECT_FALSE(di::same_file(dir + "/a", dir + "/b"));
  EXPECT_FALSE(di::same_file(dir + "/a", dir + "/absent"));
  EXPECT_FALSE(di::same_file("-", "-"));
  std::filesystem::remove_all(dir);
}

TEST(Errors, LocationIsPrefixedAsFileLineColumn) {
  di::InputError e(di::SourceLocation{"d.pddl", 3, 7}, "expected ')'");
  EXPECT_STREQ(e.what(), "d.pddl:3:7: expected ')'");
  EXPECT_EQ(e.detail(), "expected ')'");
  EXPECT_EQ(e.where().line, 3);
}

}  // namespace
