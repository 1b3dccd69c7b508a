#include "core/io_plan.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/input_limits.h"

namespace {

namespace fs = std::filesystem;

class IoPlanTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() /
            ("di-io-plan-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string at(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

std::string refusal(const di::IoPlan& plan) {
  try {
    plan.check();
  } catch (const di::InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(IoPlanTest, AnInputAsAnOutputIsRefusedThroughLinksAndHardLinks) {
  di::write_file_atomically(at("in.json"), "{}");
  fs::create_symlink("in.json", at("link.json"));
  fs::create_hard_link(at("in.json"), at("hard.json"));
  for (const std::string out : {"in.json", "link.json", "hard.json"}) {
    di::IoPlan plan;
    plan.input("--demo", at("in.json"));
    plan.output("-o", at(out));
    EXPECT_NE(refusal(plan).find("refusing to overwrite an input"), std::string::npos) << out;
  }
  di::IoPlan fine;
  fine.input("--demo", at("in.json"));
  fine.output("-o", at("out.json"));
  EXPECT_EQ(refusal(fine), "");
}

TEST_F(IoPlanTest, OutputsAreWritableFilesNoTwoTheSameAndOneToStandardOutputAtMost) {
  fs::create_directory(at("sub"));
  ASSERT_EQ(::mkfifo(at("fifo").c_str(), 0600), 0);
  for (const std::string bad : {"sub", "fifo", "missing/x.json"}) {
    di::IoPlan plan;
    plan.output("-o", at(bad));
    EXPECT_NE(refusal(plan), "") << bad;
  }
  di::IoPlan twice;
  twice.output("-o", at("a.json"));
  twice.output("--pddl", at("./a.json"));
  EXPECT_NE(refusal(twice).find("name the same file"), std::string::npos);
  di::IoPlan two_stdout;
  two_stdout.output("-o", "-");
  two_stdout.output("--pddl", "-");
  EXPECT_NE(refusal(two_stdout).find("only one output"), std::string::npos);
  di::IoPlan json;
  json.output("-o", "-");
  json.take_standard_output("--json");
  EXPECT_NE(refusal(json).find("--json prints to standard output"), std::string::npos);
}

TEST_F(IoPlanTest, AFolderOutputMayNotHoldAnInputOrForeignFiles) {
  fs::create_directory(at("out"));
  di::write_file_atomically(at("out/scene_gt.json"), "[]");
  di::write_file_atomically(at("demo.json"), "{}");
  const std::vector<std::string> files = {"scene_gt.json", "objects.json"};
  // The input inside the folder that would be replaced.
  di::IoPlan inside;
  inside.input("demonstration", at("out/scene_gt.json"));
  inside.output_folder("-o", at("out"), files);
  EXPECT_NE(refusal(inside).find("lies in this folder"), std::string::npos) << refusal(inside);
  // A file of the folder that links to the input.
  fs::create_symlink("../demo.json", at("out/objects.json"));
  di::IoPlan linked;
  linked.input("demonstration", at("demo.json"));
  linked.output_folder("-o", at("out"), files);
  EXPECT_NE(refusal(linked).find("refusing to overwrite an input"), std::string::npos)
      << refusal(linked);
  fs::remove(at("out/objects.json"));
  // A folder of the user's with other files in it is not replaced.
  di::write_file_atomically(at("out/notes.txt"), "mine");
  di::IoPlan foreign;
  foreign.input("demonstration", at("demo.json"));
  foreign.output_folder("-o", at("out"), files);
  EXPECT_NE(refusal(foreign).find("notes.txt"), std::string::npos) << refusal(foreign);
  fs::remove(at("out/notes.txt"));
  EXPECT_EQ(refusal(foreign), "");
  // A file where the folder should be.
  di::IoPlan file;
  file.output_folder("-o", at("demo.json"), files);
  EXPECT_NE(refusal(file).find("not a folder"), std::string::npos);
}

TEST_F(IoPlanTest, FilesWrittenIntoAKeptFolderAreCheckedOneByOne) {
  fs::create_directory(at("eval"));
  ASSERT_EQ(::mkfifo(at("eval/results.csv").c_str(), 0600), 0);
  di::IoPlan fifo;
  fifo.output_files_in("--out", at("eval"), {"results.json", "results.csv"});
  EXPECT_NE(refusal(fifo).find("FIFO"), std::string::npos) << refusal(fifo);
  fs::remove(at("eval/results.csv"));
  di::write_file_atomically(at("eval/report.html"), "<html>");
  di::IoPlan model;
  model.input("--model", at("eval/report.html"));
  model.output_files_in("--out", at("eval"), {"results.json", "report.html"});
  EXPECT_NE(refusal(model).find("refusing to overwrite an input"), std::string::npos);
  di::IoPlan elsewhere;
  elsewhere.output_files_in("--out", at("eval/new"), {"results.json"});
  EXPECT_EQ(refusal(elsewhere), "");
  di::IoPlan under_file;
  di::write_file_atomically(at("plain"), "x");
  under_file.output_files_in("--out", at("plain/new"), {"results.json"});
  EXPECT_NE(refusal(under_file), "");
}

TEST_F(IoPlanTest, AStagedFolderAppearsWholeOnCommitAndNotAtAllOtherwise) {
  {
    di::StagedFolder folder(at("track"));
    di::write_file_atomically(folder.file("a.json"), "1");
    EXPECT_FALSE(fs::exists(at("track")));
  }  // no commit: nothing left, not even the staging folder
  EXPECT_FALSE(fs::exists(at("track")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 0);
  {
    di::StagedFolder folder(at("track"));
    di::write_file_atomically(folder.file("a.json"), "1");
    di::write_file_atomically(folder.file("b.json"), "2");
    folder.commit();
  }
  EXPECT_EQ(di::read_file(at("track/b.json")), "2");
  {
    // Replacing an existing folder: the old files go, the new ones come, in one rename.
    di::StagedFolder folder(at("track"));
    di::write_file_atomically(folder.file("a.json"), "3");
    folder.commit();
  }
  EXPECT_EQ(di::read_file(at("track/a.json")), "3");
  EXPECT_FALSE(fs::exists(at("track/b.json")));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator{}), 1);
}

TEST_F(IoPlanTest, ASecondLockOnAFolderIsRefusedWhileTheFirstIsHeld) {
  {
    const di::FolderLock first(dir_, "--out");
    try {
      const di::FolderLock second(dir_, "--out");
      FAIL() << "the second lock was granted";
    } catch (const di::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos)
          << e.what();
    }
  }
  EXPECT_NO_THROW(di::FolderLock again(dir_, "--out"));
}

TEST_F(IoPlanTest, ReadsAreCappedAndTheCapNamesTheFlag) {
  di::write_file_atomically(at("big"), std::string(5000, 'x'));
  const std::size_t before = di::max_input_bytes();
  di::set_max_input_bytes(4096);
  try {
    di::read_file(at("big"));
    ADD_FAILURE() << "read past the cap";
  } catch (const di::LimitError& e) {
    EXPECT_EQ(e.where().file, at("big"));
    EXPECT_NE(e.message().find("--max-input-mb"), std::string::npos) << e.what();
  }
  di::set_max_input_bytes(before);
  EXPECT_EQ(di::read_file(at("big")).size(), 5000u);
}

TEST_F(IoPlanTest, AParseThatWouldNotFitInMemoryIsRefusedBeforeItStarts) {
  const auto available = di::available_memory_bytes();
  ASSERT_TRUE(available.has_value());
  EXPECT_THROW(di::check_memory_estimate(*available + (std::size_t{1} << 30), "a test"),
               di::LimitError);
  EXPECT_NO_THROW(di::check_memory_estimate(1 << 20, "a test"));
}

}  // namespace
