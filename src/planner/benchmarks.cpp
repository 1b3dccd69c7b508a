#include "planner/benchmarks.h"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/data_dir.h"
#include "core/files.h"
#include "core/rng.h"

namespace di::planner {

std::string shipped_domain(const std::string& name) {
  return read_file(data_path("pddl/" + name + "/domain.pddl"));
}

namespace {

// Random towers: each block goes on the table or on top of a tower built so far.
std::vector<std::vector<int>> random_towers(int blocks, Rng& rng) {
  std::vector<std::vector<int>> towers;
  std::vector<int> order(static_cast<std::size_t>(blocks));
  for (int i = 0; i < blocks; ++i)
    order[static_cast<std::size_t>(i)] = i;
  std::shuffle(order.begin(), order.end(), rng.engine());
  for (int b : order) {
    auto choice = rng.uniform_int(0, static_cast<std::int64_t>(towers.size()));
    if (choice == static_cast<std::int64_t>(towers.size()))
      towers.push_back({b});
    else
      towers[static_cast<std::size_t>(choice)].push_back(b);
  }
  return towers;
}

}  // namespace

std::string blocksworld_problem(int blocks, std::uint64_t seed) {
  Rng rng(seed);
  auto name = [](int b) { return fmt::format("b{}", b + 1); };
  std::string s = fmt::format(
      "(define (problem blocks-{}-{})\n  (:domain blocksworld)\n  (:objects", blocks, seed);
  for (int b = 0; b < blocks; ++b)
    s += " " + name(b);
  s += " - block)\n  (:init (handempty)";
  for (const auto& tower : random_towers(blocks, rng)) {
    s += " (ontable " + name(tower.front()) + ")";
    for (std::size_t i = 1; i < tower.size(); ++i)
      s += " (on " + name(tower[i]) + " " + name(tower[i - 1]) + ")";
    s += " (clear " + name(tower.back()) + ")";
  }
  s += ")\n  (:goal (and";
  for (const auto& tower : random_towers(blocks, rng)) {
    for (std::size_t i = 1; i < tower.size(); ++i)
      s += " (on " + name(tower[i]) + " " + name(tower[i - 1]) + ")";
    s += " (ontable " + name(tower.front()) + ")";
  }
  s += ")))\n";
  return s;
}

std::string hanoi_problem(int discs) {
  auto disc = [](int d) { return fmt::format("d{}", d); };  // d1 is the smallest
  std::string s = fmt::format(
      "(define (problem hanoi-{})\n  (:domain hanoi)\n  (:objects peg1 peg2 peg3 - peg", discs);
  for (int d = 1; d <= discs; ++d)
    s += " " + disc(d);
  s += " - disc)\n  (:init (clear peg2) (clear peg3) (clear d1)";
  s += fmt::format(" (on {} peg1)", disc(discs));
  for (int d = 1; d < discs; ++d)
    s += fmt::format(" (on {} {})", disc(d), disc(d + 1));
  for (int d = 1; d <= discs; ++d) {
    for (const char* peg : {"peg1", "peg2", "peg3"})
      s += fmt::format(" (smaller {} {})", disc(d), peg);
    for (int e = d + 1; e <= discs; ++e)
      s += fmt::format(" (smaller {} {})", disc(d), disc(e));
  }
  s += ")\n  (:goal (and";
  s += fmt::format(" (on {} peg3)", disc(discs));
  for (int d = 1; d < discs; ++d)
    s += fmt::format(" (on {} {})", disc(d), disc(d + 1));
  s += ")))\n";
  return s;
}

std::string gripper_problem(int balls) {
  std::string s = fmt::format(
      "(define (problem gripper-{})\n  (:domain gripper)\n  (:objects rooma roomb - room left "
      "right - gripper",
      balls);
  for (int b = 1; b <= balls; ++b)
    s += fmt::format(" ball{}", b);
  s += " - ball)\n  (:init (at-robby rooma) (free left) (free right)";
  for (int b = 1; b <= balls; ++b)
    s += fmt::format(" (at ball{} rooma)", b);
  s += ")\n  (:goal (and";
  for (int b = 1; b <= balls; ++b)
    s += fmt::format(" (at ball{} roomb)", b);
  s += ")))\n";
  return s;
}

int gripper_optimal_length(int balls) {
  // Each full trip carries two balls: pick, pick, move, drop, drop, move back (not after the last).
  int trips = (balls + 1) / 2;
  return balls * 2 + trips * 2 - 1;
}

std::string logistics_problem(int cities, int packages, std::uint64_t seed) {
  Rng rng(seed);
  std::string s = fmt::format(
      "(define (problem logistics-{}-{}-{})\n  (:domain logistics)\n  (:objects plane1 - airplane",
      cities, packages, seed);
  for (int c = 1; c <= cities; ++c)
    s += fmt::format(" city{0} - city truck{0} - truck apt{0} - airport pos{0} - location", c);
  for (int p = 1; p <= packages; ++p)
    s += fmt::format(" pkg{} - package", p);
  s += ")\n  (:init (at plane1 apt1)";
  for (int c = 1; c <= cities; ++c)
    s += fmt::format(" (in-city apt{0} city{0}) (in-city pos{0} city{0}) (at truck{0} pos{0})", c);
  auto random_place = [&] {
    auto c = rng.uniform_int(1, cities);
    return rng.bernoulli(0.5) ? fmt::format("apt{}", c) : fmt::format("pos{}", c);
  };
  for (int p = 1; p <= packages; ++p)
    s += fmt::format(" (at pkg{} {})", p, random_place());
  s += ")\n  (:goal (and";
  for (int p = 1; p <= packages; ++p)
    s += fmt::format(" (at pkg{} {})", p, random_place());
  s += ")))\n";
  return s;
}

std::vector<BenchmarkCase> planner_benchmark_cases(const std::optional<std::string>& ipc_dir) {
  std::vector<BenchmarkCase> cases;
  const std::string blocks = shipped_domain("blocksworld");
  for (int n : {5, 10, 15, 20, 30, 40})
    cases.push_back(
        {fmt::format("blocksworld-{}", n), blocks, blocksworld_problem(n, 1), "generated"});
  const std::string hanoi = shipped_domain("hanoi");
  for (int n : {3, 4, 5, 6, 7, 8, 9, 10})
    cases.push_back({fmt::format("hanoi-{}", n), hanoi, hanoi_problem(n), "generated"});
  const std::string gripper = shipped_domain("gripper");
  for (int n : {4, 10, 20, 40})
    cases.push_back({fmt::format("gripper-{}", n), gripper, gripper_problem(n), "generated"});
  const std::string logistics = shipped_domain("logistics");
  for (auto [c, p] : {std::pair{2, 4}, std::pair{4, 8}, std::pair{6, 15}})
    cases.push_back(
        {fmt::format("logistics-{}-{}", c, p), logistics, logistics_problem(c, p, 1), "generated"});

  namespace fs = std::filesystem;
  std::error_code ec;
  if (!ipc_dir || !fs::is_directory(*ipc_dir, ec))
    return cases;
  std::vector<fs::path> domains;
  for (const auto& entry : fs::directory_iterator(*ipc_dir, ec))
    if (entry.is_directory() && fs::exists(entry.path() / "domain.pddl"))
      domains.push_back(entry.path());
  std::sort(domains.begin(), domains.end());
  for (const auto& dir : domains) {
    std::string domain_text = read_file((dir / "domain.pddl").string());
    std::vector<fs::path> problems;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.path().extension() == ".pddl" && entry.path().filename() != "domain.pddl")
        problems.push_back(entry.path());
    std::sort(problems.begin(), problems.end());
    for (const auto& p : problems)
      cases.push_back({"ipc/" + dir.filename().string() + "/" + p.stem().string(), domain_text,
                       read_file(p.string()), p.string()});
  }
  return cases;
}

}  // namespace di::planner

#include "core/error.h"
#include "core/timer.h"
#include "pddl/parser.h"
#include "pddl/validator.h"
#include "planner/planner.h"

namespace di::planner {

BenchmarkResult run_benchmark_case(const BenchmarkCase& c, double time_limit_s, double budget_s,
                                   int min_repetitions, int max_repetitions) {
  BenchmarkResult r;
  r.name = c.name;
  std::vector<double> times;
  Stopwatch total;
  Options options;
  options.limits.time_s = time_limit_s;
  while (static_cast<int>(times.size()) < max_repetitions &&
         (static_cast<int>(times.size()) < min_repetitions || total.seconds() < budget_s)) {
    Stopwatch one;
    pddl::Domain domain;
    pddl::Problem problem;
    try {
      domain = pddl::parse_domain(c.domain_text, c.name + "/domain");
      problem = pddl::parse_problem(c.problem_text, domain, c.name);
    } catch (const InputError& e) {
      r.status = std::string("bad input: ") + e.what();
      break;
    }
    Result result = solve(domain, problem, options);
    times.push_back(one.milliseconds());
    if (times.size() == 1) {
      r.solved = result.solved();
      r.status = to_string(result.status);
      r.length = static_cast<int>(result.plan.size());
      r.expanded = result.stats.expanded;
      r.valid = r.solved && pddl::validate(domain, problem, result.plan).valid;
      if (!r.solved)
        break;  // a failure or a limit: once is enough
    }
  }
  r.repetitions = static_cast<int>(times.size());
  if (times.empty())
    return r;
  std::sort(times.begin(), times.end());
  r.min_ms = times.front();
  r.median_ms = times.size() % 2 == 1 ? times[times.size() / 2]
                                      : (times[times.size() / 2 - 1] + times[times.size() / 2]) / 2;
  return r;
}

std::vector<BenchmarkCase> limit_benchmark_cases() {
  const std::string blocks = shipped_domain("blocksworld");
  std::vector<BenchmarkCase> cases;
  for (int n : {200, 400})
    cases.push_back(
        {fmt::format("blocksworld-{}", n), blocks, blocksworld_problem(n, 1), "generated"});
  return cases;
}

LimitResult run_limit_case(const BenchmarkCase& c, const std::string& search, double limit_s) {
  const pddl::Domain domain = pddl::parse_domain(c.domain_text, c.name + "/domain");
  const pddl::Problem problem = pddl::parse_problem(c.problem_text, domain, c.name);
  Options options;
  options.search = parse_search_kind(search);
  options.limits.time_s = limit_s;
  LimitResult r;
  r.name = c.name;
  r.search = search;
  r.limit_s = limit_s;
  Stopwatch clock;
  const Result result = solve(domain, problem, options);
  r.elapsed_s = clock.seconds();
  r.grounding_s = result.stats.grounding_s;
  r.search_s = result.stats.search_s;
  r.status = to_string(result.status);
  return r;
}

}  // namespace di::planner
