// domain-infer evaluate: the paper's evaluation (issue 14) as one command: the flags become an
// Evaluation (experiments/evaluation.h) run by an evaluation session (experiments/
// evaluation_session.h: the folder, --resume, the cells on all cores and, under `mpirun -np N`,
// across processes); this file prints its progress and its outcome.
#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <memory>

#include "cli/command.h"
#include "core/error.h"
#include "experiments/evaluation.h"
#include "experiments/evaluation_session.h"
#include "experiments/mpi_channel.h"
#include "tamp/vocabulary.h"

#ifndef DI_VERSION
#define DI_VERSION "unknown"
#endif

namespace di::cli {

namespace {

struct EvaluateFlags {
  std::vector<std::string> experiments;
  std::vector<std::string> tasks;
  std::string out = "evaluation";
  int problems_per_count = 10;
  std::string objects = "2-9";
  std::vector<int> scale_objects{10, 12, 15, 20};
  std::vector<int> validation_sizes{1, 2, 3, 4, 5};
  int rib_seeds = 5;
  double time_limit = 30;
  std::uint64_t seed = 30000;
  std::string scale_bc = "logical";
  std::string model;
  std::string policies;
  int demos_per_size = 5;
  int demos_fresh = 2;
  std::string refine = "prior";
  std::string prior;
  bool physics = false;
  int threads = 0;
  bool resume = false;
  bool json = false;
};

std::atomic<int> g_signal{0};

extern "C" void on_signal(int signal) {
  g_signal.store(signal);
}

int run_evaluate(const EvaluateFlags& f, experiments::MpiChannel* channel) {
  experiments::EvaluationOptions options;
  options.experiments = f.experiments;
  options.tasks = f.tasks;
  options.problems_per_count = f.problems_per_count;
  std::tie(options.min_objects, options.max_objects) = parse_range(f.objects, "--objects");
  options.scale_objects = f.scale_objects;
  options.validation_sizes = f.validation_sizes;
  options.rib_seeds = f.rib_seeds;
  options.time_limit = f.time_limit;
  options.seed = f.seed;
  options.scale_bc = f.scale_bc;
  options.model_path = f.model;
  options.policy_dir = f.policies;
  options.demos_per_size = f.demos_per_size;
  options.demos_fresh = f.demos_fresh;
  // Checks the flags and the prior file before any work (the evaluation loads it again).
  options.refine =
      refine_options(f.refine, f.prior, tamp::Vocabulary::standard().signature()).enabled;
  options.prior_path = f.prior;
  options.physics = f.physics;
  const experiments::Evaluation evaluation(options);

  experiments::SessionOptions session;
  session.out = f.out;
  session.resume = f.resume;
  session.threads = f.threads;
  session.command = command_line();
  session.version = DI_VERSION;
  session.versions =
      fmt::format("GCC {}, {}", __VERSION__, experiments::MpiChannel::library_version());
  session.stop_requested = [] { return g_signal.load() != 0; };
  const bool terminal = isatty(STDERR_FILENO) != 0;
  double last_line = 0;
  session.on_progress = [&](const experiments::SessionProgress& p) {
    if (terminal) {
      fmt::print(stderr, "\r{:<78}", p.line());
    } else if (p.elapsed_s - last_line >= 60 || p.finished == p.total) {
      fmt::print(stderr, "{}\n", p.line());
      last_line = p.elapsed_s;
    }
  };
  const experiments::SessionResult r =
      experiments::run_evaluation_session(evaluation, session, channel);
  if (channel && channel->rank() != 0)
    return kExitSuccess;
  if (terminal)
    fmt::print(stderr, "\n");

  if (f.json) {
    fmt::print("{}\n", Json({{"solved", r.completed},
                             {"interrupted", !r.completed},
                             {"out", f.out},
                             {"rows", r.rows},
                             {"cells", r.cells},
                             {"cells_run", r.cells_run},
                             {"cells_resumed", r.cells_resumed},
                             {"processes", r.processes},
                             {"threads", r.threads},
                             {"wall_s", r.wall_s},
                             {"files", r.files}})
                           .dump());
  } else {
    fmt::print("evaluate: {} of {} cells run ({} resumed) in {} on {} process(es) x {} thread(s)\n",
               r.cells_run, r.cells, r.cells_resumed, experiments::duration_text(r.wall_s),
               r.processes, r.threads);
    fmt::print("wrote {}/{}\n", f.out, fmt::join(r.files, ", "));
  }
  if (!r.completed) {
    fmt::print(stderr,
               "error: interrupted (signal {}): {} rows kept in {}/results.json; run again with "
               "--resume to finish\n",
               g_signal.load(), r.rows, f.out);
    return kExitLimit;
  }
  return kExitSuccess;
}

}  // namespace

void add_evaluate_command(CLI::App& app, int& exit_code) {
  auto f = std::make_shared<EvaluateFlags>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "The paper's evaluation (fig4, fig5, fig6, table1, scale, demos): results.json, results.csv, "
      "SVG "
      "figures and report.html; on all cores, and across processes under mpirun");
  auto flags = std::make_shared<FlagSet>(*cmd);
  cmd->add_option("--experiments", f->experiments,
                  "Experiments, comma-separated (default: fig4,fig5,fig6,table1,scale,demos)")
      ->delimiter(',');
  flags
      ->inputs("--tasks", f->tasks,
               "Only these tasks (default: each experiment's own): names or task files (task@1); "
               "a task that is not the paper's takes Table I's protocol")
      ->delimiter(',');
  flags
      ->output_files_in("--out", f->out, "Folder of the results, figures and report",
                        experiments::evaluation_output_files())
      ->capture_default_str();
  flags->count("--problems-per-count", f->problems_per_count, 1, 500,
               "Test problems per task and object count");
  cmd->add_option("--objects", f->objects, "Object counts of fig4, fig6 and table1: MIN-MAX")
      ->capture_default_str();
  cmd->add_option("--scale-objects", f->scale_objects, "Object counts of scale, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--validation-sizes", f->validation_sizes, "|Q_v| of fig6, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  flags->count("--rib-seeds", f->rib_seeds, 0, 100, "Seeds RIB is run from in fig5");
  flags->seconds("--time-limit", f->time_limit, "Seconds per problem");
  flags->seed("--seed", f->seed,
              "First test problem seed (the demonstration is seed + 500, Q_v seed + 600, ...)");
  flags->choice("--scale-bc", f->scale_bc, {"logical", "continuous", "hybrid"},
                "The BC baseline of scale");
  flags->input("--model", f->model, "Relevance estimators (default: data/models/relevance.pt)");
  flags->input("--policies", f->policies, "Folder of the BC policies (default: data/models/bc)");
  flags->count("--demos-per-size", f->demos_per_size, 1, 10, "demos: demonstration seeds per size");
  flags->count("--demos-fresh", f->demos_fresh, 0, 10,
               "demos: fresh problems per run at the paper's and at the task's largest size");
  add_refine_options(*flags, f->refine, f->prior);
  flags->count("--threads", f->threads, 0, 1024,
               "Threads per process (0: the cores, divided among the processes of this machine)");
  cmd->add_flag("--physics", f->physics,
                "fig4 and table1: solve ours' problems in the physical world (MuJoCo) too, as "
                "method ours-physics beside the kinematic solves");
  cmd->add_flag("--resume", f->resume, "Go on with DIR/results.json: skip the cells it has");
  flags->json(f->json);
  cmd->callback([f, flags, &exit_code] {
    std::unique_ptr<experiments::MpiChannel> channel;
    exit_code = guarded(*flags, [&] {
      channel = experiments::MpiChannel::open_if_launched();
      std::signal(SIGINT, on_signal);
      std::signal(SIGTERM, on_signal);
      return run_evaluate(*f, channel.get());
    });
    // An error or an interruption on one process ends the whole job; the others would wait.
    if (channel && channel->size() > 1 && exit_code != kExitSuccess) {
      std::fflush(stdout);
      std::fflush(stderr);
      channel->abort(exit_code);
    }
    // Interrupted: cells may still be running on worker threads; end without waiting for them.
    if (g_signal.load() != 0) {
      std::fflush(stdout);
      std::fflush(stderr);
      std::_Exit(exit_code);
    }
  });
}

}  // namespace di::cli
