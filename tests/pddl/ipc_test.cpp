// Real IPC files (the repository's sample in tests/data/ipc, and ../shared/benchmarks/ipc where a
// developer has it): every domain and problem parses, and writing then parsing again gives an
// equal model.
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

std::vector<fs::path> domain_dirs(const fs::path& ipc_dir) {
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(ipc_dir)) {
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

struct Counts {
  int domains = 0;
  int problems = 0;
};

// Parses every domain and problem under `ipc_dir` and checks that each round-trips through the
// writer.
Counts round_trip_every_file(const fs::path& ipc_dir) {
  Counts counts;
  for (const fs::path& dir : domain_dirs(ipc_dir)) {
    SCOPED_TRACE(dir.string());
    Domain d = load_domain((dir / "domain.pddl").string());
    EXPECT_FALSE(d.actions.empty());
    std::string written = write_domain(d);
    Domain again = parse_domain(written, "written domain");
    EXPECT_EQ(again, d) << written;
    EXPECT_EQ(write_domain(again), written);
    ++counts.domains;
    for (const fs::path& file : problem_files(dir)) {
      SCOPED_TRACE(file.string());
      Problem p = load_problem(file.string(), d);
      EXPECT_FALSE(p.goal.empty());
      std::string wp = write_problem(d, p);
      EXPECT_EQ(parse_problem(wp, again, "written problem"), p) << wp;
      ++counts.problems;
    }
  }
  return counts;
}

TEST(Ipc, TheSampleParsesAndRoundTrips) {
  const Counts counts = round_trip_every_file(fs::path(DI_SOURCE_DIR) / "tests" / "data" / "ipc");
  EXPECT_EQ(counts.domains, 4);
  EXPECT_EQ(counts.problems, 12);
}

TEST(Ipc, EverySharedDomainAndProblemParsesAndRoundTrips) {
  const fs::path shared = fs::path(DI_SHARED_DIR) / "benchmarks" / "ipc";
  if (!fs::exists(shared))
    GTEST_SKIP() << "../shared/benchmarks/ipc absent: only the repository's IPC sample is tested";
  const Counts counts = round_trip_every_file(shared);
  EXPECT_GE(counts.domains, 4);
  EXPECT_GE(counts.problems, 40);
}

}  // namespace
}  // namespace di::pddl
