#include "cli/bench_amlgym.h"

#include <fmt/format.h>

#include "cli/command.h"
#include "experiments/amlgym_benchmark.h"

#ifndef DI_SHARED_AMLGYM_DIR
#define DI_SHARED_AMLGYM_DIR ""
#endif

namespace di::cli {

namespace {

struct AmlgymBenchFlags {
  bool json = false;
  bool no_predictive = false, no_solving = false;
  experiments::AmlgymOptions options;
};

std::string pair(double precision, double recall) {
  return fmt::format("{:.2f}/{:.2f}", precision, recall);
}

std::string pair(const std::optional<double>& precision, const std::optional<double>& recall) {
  auto one = [](const std::optional<double>& x) {
    return x ? fmt::format("{:.2f}", *x) : std::string("-");
  };
  return one(precision) + "/" + one(recall);
}

int run_amlgym_bench(AmlgymBenchFlags& f) {
  experiments::AmlgymOptions& o = f.options;
  o.predictive = !f.no_predictive;
  o.solving = !f.no_solving;
  if (o.dir.empty())
    throw InputError("give the AMLGym benchmark folder: --dir DIR");
  o.on_start = [](const std::string& what) { fmt::print(stderr, "bench amlgym: {}\n", what); };
  const std::vector<experiments::AmlgymRow> rows = experiments::run_amlgym_benchmark(o);
  int refused = 0;
  for (const auto& r : rows)
    refused += r.error.empty() ? 0 : 1;
  if (f.json) {
    fmt::print("{}\n", experiments::to_json(o, rows).dump());
    return refused == 0 ? kExitSuccess : kExitNegative;
  }
  fmt::print(
      "{:<12} {:<13} {:>6} {:>7} {:>8} {:>6} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7} {:>5}\n",
      "domain", "split", "traces", "actions", "learn_ms", "cpu_ms", "pre+ P/R", "pre- P/R",
      "eff+ P/R", "eff- P/R", "app P/R", "eff~ P/R", "solved", "false");
  for (const auto& r : rows) {
    if (!r.error.empty()) {
      fmt::print("{:<12} {:<13} refused: {}\n", r.domain, r.split, r.error);
      continue;
    }
    const auto& s = r.syntactic;
    fmt::print(
        "{:<12} {:<13} {:>6} {:>7} {:>8.1f} {:>6.1f} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>7} "
        "{:>5}\n",
        r.domain, r.split, r.traces, r.actions, 1000 * r.learning_s, 1000 * r.learning_cpu_s,
        pair(s.precision[0], s.recall[0]), pair(s.precision[1], s.recall[1]),
        pair(s.precision[2], s.recall[2]), pair(s.precision[3], s.recall[3]),
        o.predictive
            ? pair(r.predictive.applicability.avg_precision, r.predictive.applicability.avg_recall)
            : "-",
        o.predictive ? pair(r.predictive.effects.avg_precision, r.predictive.effects.avg_recall)
                     : "-",
        o.solving ? fmt::format("{:.2f}", r.solving.solving_ratio) : "-",
        o.solving ? fmt::format("{:.2f}", r.solving.false_plans_ratio) : "-");
    if (!r.unbuilt_actions.empty())
      fmt::print("  no trace shows: {}\n", fmt::join(r.unbuilt_actions, ", "));
    if (!r.effects_exact)
      fmt::print("  effects not exact for an operator the traces show\n");
    if (!r.safe)
      fmt::print(
          "  preconditions miss some of the reference's for an operator the traces show "
          "(unsafe)\n");
  }
  fmt::print(
      "P/R: precision/recall, means over the reference's operators (AMLGym's evaluator); "
      "app: predicted applicability, eff~: predicted effects; solved, false: ratios of the "
      "solving problems; learn_ms, cpu_ms: reading the traces and building the model, wall and "
      "processor time\n");
  if (refused > 0)
    fmt::print("{} of {} rows refused\n", refused, rows.size());
  return refused == 0 ? kExitSuccess : kExitNegative;
}

}  // namespace

void add_amlgym_bench(CLI::App& bench, int& exit_code) {
  auto f = std::make_shared<AmlgymBenchFlags>();
  experiments::AmlgymOptions& o = f->options;
  o.dir = DI_SHARED_AMLGYM_DIR;
  CLI::App* cmd = bench.add_subcommand(
      "amlgym",
      "The action-model-learning benchmark AMLGym: learn from its traces, score against its "
      "reference domains (syntactic, predictive, solving)");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->json(f->json);
  cmd->add_option("--dir", o.dir, "AMLGym's benchmark folder (domains/, trajectories/, problems/)")
      ->capture_default_str();
  cmd->add_option("--domain", o.domains, "Domains (default: every domains/*.pddl)");
  cmd->add_option("--split", o.splits, "Learning splits")->default_str("learning learning_hard");
  flags->count("--applicability-traces", o.max_applicability_traces, 0, 100000,
               "Applicability traces per domain (AMLGym: 100)");
  flags->seconds("--time-limit", o.planner_time_s, "Seconds per solving problem (AMLGym: 60)");
  cmd->add_flag("--no-predictive", f->no_predictive, "Skip predicted applicability and effects");
  cmd->add_flag("--no-solving", f->no_solving, "Skip the solving problems");
  cmd->add_option("--learned-dir", o.learned_dir,
                  "Write each learned domain to DIR/DOMAIN-SPLIT.pddl");
  cmd->callback([f, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_amlgym_bench(*f); });
  });
}

}  // namespace di::cli
