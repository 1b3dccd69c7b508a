// Issue 22, item 1: every subcommand's declared path flags (FlagSet::input, output, ...) are
// walked, and each input is given as each output: every combination must be refused before any
// work (exit 2), leaving the file as it was. The subcommands are built in process to read their
// declarations; the checks run the executable.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/flags.h"
#include "core/files.h"
#include "tests/cli/cli_support.h"

namespace {

using namespace di::cli_test;
using di::cli::FlagSet;
namespace fs = std::filesystem;

// The subcommand path of `cmd` below the app: "bench tasks".
std::string command_path(const CLI::App* cmd) {
  std::string path;
  for (const CLI::App* c = cmd; c != nullptr && c->get_parent() != nullptr; c = c->get_parent())
    path = c->get_name() + (path.empty() ? "" : " " + path);
  return path;
}

struct Declared {
  std::string command;
  const CLI::App* app = nullptr;
  std::vector<FlagSet::PathFlag> paths;
};

// Every subcommand's declared path flags, from the commands themselves.
std::vector<Declared> declared_commands() {
  static CLI::App app;
  static int exit_code = 0;
  static const bool built = [] {
    di::cli::add_all_commands(app, exit_code);
    return true;
  }();
  (void)built;
  std::vector<Declared> out;
  for (const FlagSet* flags : FlagSet::all())
    out.push_back({command_path(&flags->command()), &flags->command(), flags->path_flags()});
  return out;
}

bool is_output(FlagSet::PathRole role) {
  return role != FlagSet::PathRole::kInput;
}

struct FileState {
  std::string content;
  struct timespec mtime {};
};

FileState state_of(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return {di::read_file(path), st.st_mtim};
}

// The first name of a folder flag's files, for putting an input there.
std::string planned_file(const std::string& command, const std::string& flag) {
  if (command == "evaluate" && flag == "--out")
    return "report.html";
  return "scene_gt.json";
}

TEST(IoPlanCliSlow, EveryInputGivenAsEveryOutputOfEverySubcommandIsRefusedBeforeAnyWork) {
  const std::string dir = temp_path("io-walk");
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Any existing file will do: the plan is checked before anything is read.
  const std::string other = dir + "/other.json";
  di::write_file_atomically(other, "{}\n");
  int pairs = 0;
  std::set<std::string> covered;
  for (const Declared& d : declared_commands()) {
    for (const FlagSet::PathFlag& in : d.paths) {
      if (is_output(in.role))
        continue;
      for (const FlagSet::PathFlag& out : d.paths) {
        if (!is_output(out.role))
          continue;
        const std::string case_dir = dir + "/" + std::to_string(pairs++);
        fs::create_directories(case_dir);
        std::string input = case_dir + "/input.json";
        std::string target = input;
        if (out.role != FlagSet::PathRole::kOutput) {
          // A folder output: the input lies in it, as one of the files it writes.
          fs::create_directories(case_dir + "/out");
          input = case_dir + "/out/" + planned_file(d.command, out.name);
          target = case_dir + "/out";
        }
        di::write_file_atomically(input, "{\"precious\": true}\n");
        const FileState before = state_of(input);
        const auto arg = [](const FlagSet::PathFlag& f, const std::string& value) {
          return f.positional ? value : f.name + " " + value;
        };
        std::string args = d.command + " " + arg(in, input) + " " + arg(out, target);
        // The other required options: other inputs get another file; the rest a plain value.
        for (const CLI::Option* o : d.app->get_options()) {
          if (!o->get_required())
            continue;
          const std::string name =
              o->get_name(false, true).empty() ? o->get_name() : o->get_name(false, true);
          bool given = false;
          for (const FlagSet::PathFlag& p : {in, out})
            given = given || o->check_name(p.name);
          if (given)
            continue;
          bool is_path = false;
          for (const FlagSet::PathFlag& p : d.paths)
            is_path = is_path || o->check_name(p.name);
          ASSERT_TRUE(is_path) << d.command << ": required option " << o->get_name()
                               << " has no value in this test";
          const std::string flag = o->get_lnames().empty() ? "" : "--" + o->get_lnames().front();
          args += " " + (flag.empty() ? other : flag + " " + other);
        }
        const Outcome r = run(args);
        EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
        EXPECT_TRUE(r.err.find("refusing to overwrite an input") != std::string::npos ||
                    r.err.find("lies in this folder") != std::string::npos)
            << args << "\n"
            << r.err;
        const FileState after = state_of(input);
        EXPECT_EQ(after.content, before.content) << args;
        EXPECT_EQ(after.mtime.tv_sec, before.mtime.tv_sec) << args;
        EXPECT_EQ(after.mtime.tv_nsec, before.mtime.tv_nsec) << args;
        covered.insert(d.command);
      }
    }
  }
  // 35 pairs today: render 2, infer 10, solve 4, record 1, generate 4, train 1, bc train 2,
  // predict 3, import-track 5, export-track 1, evaluate 2.
  EXPECT_GE(pairs, 35);
  std::printf("%d input/output pairs of %zu subcommands walked\n", pairs, covered.size());
  // The subcommands that read and write files are all walked (a new one joins by declaring its
  // flags; this list only guards against the walk finding nothing).
  for (const std::string c : {"render", "infer", "solve", "record", "generate", "train", "bc train",
                              "predict", "import-track", "export-track", "evaluate"})
    EXPECT_TRUE(covered.contains(c)) << c;
  fs::remove_all(dir);
}

// An output flag must be declared as one, or the walk above cannot see it.
TEST(IoPlanCli, EveryOutputLikeOptionIsADeclaredPathFlag) {
  for (const Declared& d : declared_commands()) {
    for (const CLI::Option* o : d.app->get_options()) {
      for (const std::string name :
           {"-o", "--output", "--out", "--render", "--pddl", "--failure-output"}) {
        if (!o->check_name(name))
          continue;
        bool declared = false;
        for (const FlagSet::PathFlag& p : d.paths)
          declared = declared || (o->check_name(p.name) && is_output(p.role));
        EXPECT_TRUE(declared) << d.command << " " << name;
      }
    }
  }
}

// Outputs are checked for writability before any work: a user who cannot write into the folder
// is told so at once (run as "nobody" when the test runs as root, who may write anywhere).
TEST(IoPlanCli, AnOutputInAFolderThisUserCannotWriteIsRefusedBeforeAnyWork) {
  const std::string dir = temp_path("read-only");
  fs::remove_all(dir);
  fs::create_directories(dir + "/ro");
  ::chmod(dir.c_str(), 0755);
  ::chmod((dir + "/ro").c_str(), 0555);
  const std::string as_user =
      ::geteuid() == 0 ? "setpriv --reuid=65534 --regid=65534 --clear-groups " : "";
  if (!as_user.empty() && std::system("command -v setpriv >/dev/null") != 0)
    GTEST_SKIP() << "running as root without setpriv: cannot test as another user";
  for (const std::string& args : {"infer --demo " + shipped("demos/stacking-n3-s0.json") +
                                      " --task stacking -o " + dir + "/ro/x.pddl",
                                  "record --task stacking --objects 2 -o " + dir + "/ro/d.json"}) {
    const std::string cmd = as_user + std::string(DI_BINARY_DIR) + "/domain-infer " + args +
                            " > /dev/null 2> " + dir + "/err.txt";
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw)) << cmd;
    EXPECT_EQ(WEXITSTATUS(raw), 2) << cmd << "\n" << di::read_file(dir + "/err.txt");
    EXPECT_NE(di::read_file(dir + "/err.txt").find("cannot write into the directory"),
              std::string::npos)
        << di::read_file(dir + "/err.txt");
  }
  ::chmod((dir + "/ro").c_str(), 0755);
  fs::remove_all(dir);
}

}  // namespace
