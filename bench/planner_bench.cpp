// Micro-benchmarks of the in-process planner on the small problems the domain search lives on:
// parse + ground + search, the cost of one planner call.
#include <benchmark/benchmark.h>

#include "pddl/parser.h"
#include "planner/benchmarks.h"
#include "planner/planner.h"

namespace {

void solve_text(benchmark::State& state, const std::string& domain_text,
                const std::string& problem_text, di::planner::SearchKind search) {
  di::planner::Options options;
  options.search = search;
  for (auto _ : state) {
    auto domain = di::pddl::parse_domain(domain_text);
    auto problem = di::pddl::parse_problem(problem_text, domain);
    auto result = di::planner::solve(domain, problem, options);
    if (!result.solved())
      state.SkipWithError("not solved");
    benchmark::DoNotOptimize(result);
  }
}

void BM_Blocksworld(benchmark::State& state) {
  solve_text(state, di::planner::shipped_domain("blocksworld"),
             di::planner::blocksworld_problem(static_cast<int>(state.range(0)), 1),
             di::planner::SearchKind::kGbfsFF);
}
BENCHMARK(BM_Blocksworld)->Arg(5)->Arg(10)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_Hanoi(benchmark::State& state) {
  solve_text(state, di::planner::shipped_domain("hanoi"),
             di::planner::hanoi_problem(static_cast<int>(state.range(0))),
             di::planner::SearchKind::kGbfsFF);
}
BENCHMARK(BM_Hanoi)->Arg(3)->Arg(5)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_HanoiAstar(benchmark::State& state) {
  solve_text(state, di::planner::shipped_domain("hanoi"),
             di::planner::hanoi_problem(static_cast<int>(state.range(0))),
             di::planner::SearchKind::kAstar);
}
BENCHMARK(BM_HanoiAstar)->Arg(3)->Arg(4)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
