// Real IPC files (../shared/benchmarks/ipc): every domain and problem parses, and writing then
// parsing again gives an equal model.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "core/files.h"
#include "pddl/parser.h"
#include "pddl/writer.h"

namespace di::pddl {
namespace {

namespace fs = std::filesystem;

fs::path ipc_dir() {
  return fs::path(DI_SHARED_DIR) / "benchmarks" / "ipc";
}

std::vector<fs::path> domain_dirs() {
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(ipc_dir())) {
    if (entry.is_directory() && fs::exists(entry.path() / "domain.pddl"))
      dirs.push_back(entry.path());
  }
  std::sort(dirs.begin(), dirs.end());
  return dirs;
}

std::vector<fs::path> problem_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".pddl" && entry.path().filename() != "domain.pddl") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(Ipc, EveryDomainAndProblemParsesAndRoundTrips) {
  if (!fs::exists(ipc_dir()))
    GTEST_SKIP() << "shared benchmarks absent";
  int domains = 0, problems = 0;
  for (const fs::path& dir : domain_dirs()) {
    SCOPED_TRACE(dir.string());
    Domain d = load_domain((dir / "domain.pddl").string());
    EXPECT_FALSE(d.actions.empty());
    std::string written = write_domain(d);
    Domain again = parse_domain(written, "written domain");
    EXPECT_EQ(again, d) << written;
    EXPECT_EQ(write_domain(again), written);
    ++domains;
    for (const fs::path& file : problem_files(dir)) {
      SCOPED_TRACE(file.string());
      Problem p = load_problem(file.string(), d);
      EXPECT_FALSE(p.goal.empty());
      std::string wp = write_problem(d, p);
      EXPECT_EQ(parse_problem(wp, again, "written problem"), p) << wp;
      ++problems;
    }
  }
  EXPECT_GE(domains, 4);
  EXPECT_GE(problems, 40);
}

}  // namespace
}  // namespace di::pddl
