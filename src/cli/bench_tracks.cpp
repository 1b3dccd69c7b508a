#include "cli/bench_tracks.h"

#include <fmt/format.h>

#include "cli/command.h"
#include "experiments/track_benchmark.h"
#include "inference/scores.h"
#include "tamp/vocabulary.h"

namespace di::cli {

namespace {

struct TracksBenchFlags {
  bool json = false;
  std::string scores;  // one scores@1 file for every task (with --task T)
  experiments::TrackBenchOptions options;
  bool no_infer = false, no_sweep = false, no_timing = false, no_gripper = false;
};

int run_tracks_bench(TracksBenchFlags& f) {
  experiments::TrackBenchOptions& o = f.options;
  o.infer = !f.no_infer;
  o.gripper = !f.no_gripper;
  o.sweep = !f.no_sweep;
  o.timing = !f.no_timing;
  if (!f.scores.empty()) {
    const inference::Scores s =
        inference::load_scores(f.scores, tamp::Vocabulary::standard().signature());
    o.scores = [s](const std::string&, std::uint64_t) { return s; };
  }
  const experiments::TrackBenchResult r = experiments::run_track_benchmark(o);
  const Json out = experiments::to_json(r);
  if (f.json) {
    fmt::print("{}\n", out.dump());
  } else {
    fmt::print("{:<16} {:>4} {:>6} {:>7} {:>12} {:>10} {:>11} {:>9}  {}\n", "task", "seed",
               "frames", "actions", "segmentation", "trajectory", "same domain", "import",
               "first problem");
    for (const auto& c : r.cases) {
      fmt::print(
          "{:<16} {:>4} {:>6} {:>7} {:>12} {:>10} {:>11} {:>6.1f} ms  {}\n", c.task, c.seed,
          c.frames, c.actions, c.segmentation_exact ? "exact" : "WRONG",
          c.trajectory_equal ? "equal" : (c.oracle_trajectory_equal ? "oracle-eq" : "differs"),
          !c.inferred ? "-" : (c.same_domain ? "yes" : "NO"), c.import_ms, c.segmentation_problem);
    }
    fmt::print("exact segmentation {}/{}, same domain {}/{}, both {}/{} ({:.1f} %)\n",
               r.segmentation_exact, r.cases.size(), r.same_domain, r.cases.size(), r.both,
               r.cases.size(), 100.0 * out["rate"].get<double>());
    for (const auto& s : r.sweeps) {
      std::string row;
      for (const auto& p : s.points)
        row += fmt::format(" {:g}:{}/{}", p.noise_mm, p.passed, p.tried);
      fmt::print("sweep {:<16} breaks at {:>7} |{}\n", s.task,
                 s.breaks_at_mm ? fmt::format("{:g} mm", *s.breaks_at_mm) : "never", row);
    }
    if (r.timing) {
      fmt::print(
          "import of {} frames x {} objects ({} detections, {:.1f} MB): parse {:.0f} ms + "
          "import {:.0f} ms = {:.0f} ms ({:.0f} ms of processor time); {} actions, segmentation "
          "{}\n",
          r.timing->frames, r.timing->objects, r.timing->detections,
          static_cast<double>(r.timing->bytes) / 1e6, r.timing->parse_ms, r.timing->import_ms,
          r.timing->parse_ms + r.timing->import_ms, r.timing->cpu_ms, r.timing->actions,
          r.timing->segmentation_ok ? "ok" : "with problems");
    }
  }
  return kExitSuccess;
}

}  // namespace

void add_tracks_bench(CLI::App& bench, int& exit_code) {
  auto f = std::make_shared<TracksBenchFlags>();
  experiments::TrackBenchOptions& o = f->options;
  CLI::App* cmd = bench.add_subcommand(
      "tracks", "Pose tracks with noise and drops: segmentation, inferred domains, import time");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->json(f->json);
  flags->inputs("--task", o.tasks, "Tasks: names or task files (default: the basic ones)");
  flags->count("--seeds", o.seeds, 1, 1000, "Demonstrations per task");
  flags->count("--objects", o.objects, 1, 1000, "Objects per demonstration");
  flags->number("--noise-mm", o.noise_mm, 0, 1000, "Position noise sigma (mm)");
  flags->number("--noise-deg", o.noise_deg, 0, 180, "Rotation noise sigma (degrees)");
  flags->number("--drop", o.drop, 0, 0.999, "Probability that a detection is left out");
  flags->number("--pad", o.pad_s, 0, 60, "Seconds of still video before and after");
  flags->number("--fps", o.fps, 0, 1000, "Frame rate of the tracks (0: the recordings' 10)");
  flags->input("--scores", f->scores, "scores@1 for the searches (default: around the oracle)");
  flags->number("--sweep-max", o.sweep_max_mm, 0, 1000, "Largest noise of the sweep (mm)");
  flags->number("--sweep-step", o.sweep_step_mm, 0.001, 1000, "Step of the sweep (mm)");
  flags->count("--timing-frames", o.timing_frames, 2, 1000000, "Frames of the timed track");
  flags->count("--timing-objects", o.timing_objects, 4, 10, "Objects of the timed track");
  cmd->add_flag("--no-infer", f->no_infer, "Skip the domain comparison");
  cmd->add_flag("--no-gripper", f->no_gripper,
                "Tracks without a gripper log (a human demonstration): holding from the objects' "
                "motion alone");
  cmd->add_flag("--no-sweep", f->no_sweep, "Skip the noise sweep");
  cmd->add_flag("--no-timing", f->no_timing, "Skip the long-track timing");
  cmd->callback([f, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_tracks_bench(*f); });
  });
}

}  // namespace di::cli
