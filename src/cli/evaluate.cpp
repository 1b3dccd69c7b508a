// domain-infer evaluate: the paper's evaluation (issue 14) as one command: the cells of
// experiments/evaluation.h run on all cores and, under `mpirun -np N`, across processes
// (experiments/cell_runner.h); rank 0 gathers the rows into DIR/results.json (written atomically
// at most once a second as rows arrive, and at the end), then writes results.csv, one SVG per
// figure and report.html. --resume skips the cells already in results.json.
#include <fmt/core.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include "cli/command.h"
#include "core/error.h"
#include "core/files.h"
#include "core/io_plan.h"
#include "core/timer.h"
#include "experiments/cell_runner.h"
#include "experiments/evaluation.h"
#include "experiments/evaluation_report.h"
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

std::string first_line_of(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const auto colon = line.find(':');
      std::string v = colon == std::string::npos ? line : line.substr(colon + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t'))
        v.erase(v.begin());
      return v;
    }
  return "";
}

std::string machine_description() {
  utsname u{};
  uname(&u);
  return fmt::format("{}, {} cores, {} memory, {} {} {}",
                     first_line_of("/proc/cpuinfo", "model name"),
                     std::thread::hardware_concurrency(),
                     first_line_of("/proc/meminfo", "MemTotal"), u.sysname, u.release, u.machine);
}

std::string now_text() {
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&t));
  return buffer;
}

int default_threads() {
  int local_ranks = 1;
  if (const char* s = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE"))
    local_ranks = std::max(1, std::atoi(s));
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / local_ranks);
}

// "12 min 5 s", "40 s".
std::string duration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  return s >= 60 ? fmt::format("{} min {} s", s / 60, s % 60) : fmt::format("{} s", s);
}

struct Outputs {
  std::filesystem::path dir;
  std::string results() const { return (dir / "results.json").string(); }
};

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
  const int threads = f.threads > 0 ? f.threads : default_threads();
  const int rank = channel ? channel->rank() : 0;
  const int processes = channel ? channel->size() : 1;
  std::vector<int> depends_on;
  for (const experiments::EvaluationCell& c : evaluation.cells())
    depends_on.push_back(c.depends_on);
  const auto run = [&](std::size_t c, const Json* dependency) {
    return evaluation.run(c, dependency);
  };
  if (rank != 0) {
    experiments::CellRunnerOptions o;
    o.threads = threads;
    experiments::run_cells(depends_on, {}, run, channel, o);
    return kExitSuccess;
  }

  // Rank 0: the results file, read before any work; a file that cannot be read is never replaced.
  // The folder is this run's alone while it writes (a second evaluate on it is refused).
  const Outputs out{f.out};
  std::filesystem::create_directories(out.dir);
  const FolderLock lock(f.out, "--out");
  experiments::ResultsFile results;
  results.protocol = options.protocol_json();
  if (std::filesystem::exists(out.results())) {
    if (!f.resume)
      throw InputError(fmt::format("{} exists: give --resume to go on with it, or another --out",
                                   out.results()));
    experiments::ResultsFile previous = experiments::read_results(out.results());
    const Json protocol =
        experiments::resumed_protocol(previous.protocol, results.protocol, out.results());
    for (std::size_t i = 0; i < previous.rows.size(); ++i)
      evaluation.check_resumed_row(previous.rows[i], fmt::format("{}: rows[{}]", out.results(), i));
    results = std::move(previous);
    results.protocol = protocol;
  }
  std::map<std::string, Json> rows;  // by cell key
  for (Json& r : results.rows) {
    const std::string key = r["cell"].get<std::string>();
    rows[key] = std::move(r);
  }
  std::map<std::size_t, Json> done;
  for (std::size_t c = 0; c < evaluation.cells().size(); ++c) {
    const auto it = rows.find(evaluation.cells()[c].key);
    if (it != rows.end())
      done[c] = it->second;
  }
  std::map<std::string, std::size_t> order;
  for (std::size_t c = 0; c < evaluation.all_cells().size(); ++c)
    order[evaluation.all_cells()[c].key] = c;

  const Stopwatch clock;
  Json this_run = {{"started", now_text()},
                   {"command", command_line()},
                   {"processes", processes},
                   {"threads", threads},
                   {"cells_run", 0},
                   {"cells_resumed", done.size()},
                   {"wall_s", 0.0},
                   {"interrupted", false},
                   {"cell_seconds", Json::object()}};
  const std::size_t earlier_runs = results.runs.size();
  const auto snapshot = [&] {
    std::vector<std::pair<std::size_t, const Json*>> sorted;
    for (const auto& [key, row] : rows) {
      const auto it = order.find(key);
      sorted.emplace_back(it == order.end() ? order.size() : it->second, &row);
    }
    std::stable_sort(sorted.begin(), sorted.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    experiments::ResultsFile file;
    file.protocol = results.protocol;
    for (const auto& [i, row] : sorted)
      file.rows.push_back(*row);
    file.runs.assign(results.runs.begin(),
                     results.runs.begin() + static_cast<std::ptrdiff_t>(earlier_runs));
    this_run["wall_s"] = clock.seconds();
    file.runs.push_back(this_run);
    return file;
  };
  const auto save_results = [&] {
    write_json_file(out.results(), experiments::results_json(snapshot()), 0);
  };
  save_results();  // before any work: the file exists, with this run in it

  const bool terminal = isatty(STDERR_FILENO) != 0;
  const std::size_t resumed = done.size();
  double last_save = 0, last_line = 0;
  experiments::CellRunnerOptions o;
  o.threads = threads;
  o.on_row = [&](std::size_t c, const Json& row) {
    const experiments::EvaluationCell& cell = evaluation.cells()[c];
    rows[cell.key] = row;
    this_run["cells_run"] = this_run["cells_run"].get<int>() + 1;
    Json& seconds = this_run["cell_seconds"][cell.experiment];
    seconds = (seconds.is_number() ? seconds.get<double>() : 0.0) + row["time_s"].get<double>();
    if (clock.seconds() - last_save >= 1.0) {
      save_results();
      last_save = clock.seconds();
    }
  };
  o.stop_requested = [] { return g_signal.load() != 0; };
  o.on_progress = [&](std::size_t finished, std::size_t total) {
    const double elapsed = clock.seconds();
    const double rate = static_cast<double>(finished - resumed) / std::max(elapsed, 1e-9);
    const std::string eta =
        rate > 0 ? duration(static_cast<double>(total - finished) / rate) : std::string("?");
    const std::string line =
        fmt::format("evaluate: {}/{} cells ({:.0f} %), {:.2f} cells/s, ETA {}", finished, total,
                    100.0 * finished / std::max<std::size_t>(total, 1), rate, eta);
    if (terminal) {
      fmt::print(stderr, "\r{:<78}", line);
    } else if (elapsed - last_line >= 60 || finished == total) {
      fmt::print(stderr, "{}\n", line);
      last_line = elapsed;
    }
  };
  const bool completed = experiments::run_cells(depends_on, done, run, channel, o);
  if (terminal)
    fmt::print(stderr, "\n");
  this_run["interrupted"] = !completed;
  const experiments::ResultsFile final_results = snapshot();
  write_json_file(out.results(), experiments::results_json(final_results), 0);
  write_file_atomically((out.dir / "results.csv").string(),
                        experiments::rows_to_csv(final_results.rows));
  const std::vector<experiments::EvaluationFigure> figures =
      experiments::evaluation_figures(final_results.rows);
  for (const experiments::EvaluationFigure& fig : figures)
    write_file_atomically((out.dir / fig.file).string(), fig.svg);
  experiments::ReportContext context;
  context.version = DI_VERSION;
  context.machine = machine_description();
  context.versions =
      fmt::format("GCC {}, {}", __VERSION__, experiments::MpiChannel::library_version());
  context.command = command_line();
  write_file_atomically((out.dir / "report.html").string(),
                        experiments::evaluation_report_html(final_results, figures, context));

  const double wall = clock.seconds();
  if (f.json) {
    Json files = {"results.json", "results.csv", "report.html"};
    for (const auto& fig : figures)
      files.push_back(fig.file);
    fmt::print("{}\n", Json({{"solved", completed},
                             {"interrupted", !completed},
                             {"out", out.dir.string()},
                             {"rows", final_results.rows.size()},
                             {"cells", evaluation.cells().size()},
                             {"cells_run", this_run["cells_run"]},
                             {"cells_resumed", resumed},
                             {"processes", processes},
                             {"threads", threads},
                             {"wall_s", wall},
                             {"files", files}})
                           .dump());
  } else {
    fmt::print("evaluate: {} of {} cells run ({} resumed) in {} on {} process(es) x {} thread(s)\n",
               this_run["cells_run"].get<int>(), evaluation.cells().size(), resumed, duration(wall),
               processes, threads);
    fmt::print("wrote {}/results.json, results.csv, report.html", out.dir.string());
    for (const auto& fig : figures)
      fmt::print(", {}", fig.file);
    fmt::print("\n");
  }
  if (!completed) {
    fmt::print(stderr,
               "error: interrupted (signal {}): {} rows kept in {}; run again with --resume to "
               "finish\n",
               g_signal.load(), final_results.rows.size(), out.results());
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
