// Perceived demonstrations and problems: tracks without a gripper log (a human demonstration seen
// by a camera), tracks that end right after the last release, and problems made from two
// perceived configurations (import-problem).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "core/error.h"
#include "demo/demonstration.h"
#include "demo/problem_import.h"
#include "demo/support.h"
#include "demo/track_export.h"
#include "demo/track_import.h"
#include "tamp/solver.h"
#include "tamp/vocabulary.h"
#include "tasks/tasks.h"

namespace di::demo {
namespace {

const tamp::Vocabulary& vocabulary() {
  return tamp::Vocabulary::standard();
}

Demonstration record(const std::string& task, int n, std::uint64_t seed) {
  const tamp::TampProblem problem = tasks::generate(task, n, seed);
  tamp::SolveOptions o;
  o.seed = seed;
  o.keep_trajectory = true;
  const tamp::SolveResult r = tamp::solve(tasks::oracle_domain(task), problem, o);
  EXPECT_TRUE(r.success) << problem.name << ": " << r.reason;
  return record_demonstration(problem, r, world::Robot::panda());
}

std::string sequence(const std::vector<ActionSegment>& actions) {
  std::string out;
  for (const ActionSegment& a : actions)
    out += fmt::format("({} {}) ", a.action, fmt::join(a.args, " "));
  return out;
}

// The noise of `bench tracks`: 5 mm and 2 degrees, 5 % of the detections dropped.
TrackExportOptions tracker(std::uint64_t seed) {
  TrackExportOptions e;
  e.noise_mm = 5;
  e.noise_deg = 2;
  e.drop = 0.05;
  e.seed = seed;
  return e;
}

// The tasks whose demonstrations move objects by hand (Hanoi's discs too); under the sanitizers
// one seed each.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kSeeds = 1;
#else
constexpr int kSeeds = 3;
#endif

std::vector<std::string> every_task() {
  std::vector<std::string> out;
  for (const tasks::TaskInfo& t : tasks::task_list())
    out.push_back(t.name);
  for (const tasks::TaskInfo& t : tasks::shipped_tasks())
    out.push_back(t.name);
  return out;
}

// The actions that take an object into the hand (a move is one that also puts it down).
bool is_grasp(const std::string& action) {
  return action == "pick" || action == "unstack" || action == "take-out" || action == "move";
}

// Without gripper.csv, holding comes from the objects' motion alone: at bench tracks' noise, 30
// frames per second and a second of still video before and after, the automatic segmentation
// recovers the demonstrated sequence on every task.
TEST(NoGripper, NoisyTracksSegmentLikeTheRecording) {
  for (const std::string& task : every_task()) {
    for (int seed = 0; seed < kSeeds; ++seed) {
      const Demonstration d = record(task, 3, static_cast<std::uint64_t>(seed));
      TrackExportOptions e = tracker(100 + static_cast<std::uint64_t>(seed));
      e.gripper = false;
      e.fps = 30;
      e.pad_s = 1;
      const TrackInputs track = export_track(d, e);
      ASSERT_FALSE(track.gripper);
      const TrackImportResult r = import_track(vocabulary(), track);
      const std::string id = fmt::format("{} seed {}", task, seed);
      EXPECT_TRUE(r.report.segmentation.ok())
          << id << fmt::format(": {}", fmt::join(r.report.segmentation.problems, "\n"));
      EXPECT_EQ(sequence(r.demonstration.actions), sequence(d.actions)) << id;
      EXPECT_EQ(r.report.grasps, static_cast<int>(std::count_if(
                                     d.actions.begin(), d.actions.end(),
                                     [](const ActionSegment& a) { return is_grasp(a.action); })))
          << id;
    }
  }
}

// Whether the tracker lost the object of the demonstration's last release in every frame after
// it (an instance of its model missing from each).
bool lost_after_last_release(const Demonstration& d, const TrackInputs& track) {
  // The last release: where the gripper last opens; the object: the last action's.
  int release = -1;
  for (std::size_t k = 1; k < d.frames.size(); ++k)
    if (d.frames[k].gripper > d.frames[k - 1].gripper + 1e-3)
      release = static_cast<int>(k);
  if (release < 0 || d.actions.empty())
    return false;
  const std::string& name = d.actions.back().args.front();
  int obj_id = -1, instances = 0;
  for (const TrackObject& o : track.objects.objects)
    if (o.object.name == name)
      obj_id = o.obj_id;
  for (const TrackObject& o : track.objects.objects)
    instances += o.obj_id == obj_id ? 1 : 0;
  return std::all_of(track.poses.begin() + release, track.poses.end(), [&](const bop::GtFrame& f) {
    return std::count_if(f.detections.begin(), f.detections.end(),
                         [&](const bop::Detection& x) { return x.obj_id == obj_id; }) < instances;
  });
}

// A track that ends right after the last release (no still video after it, at the recording's 10
// frames per second: one or two frames of rest) imports: the sorting recording of seed 97601 with
// the noise of seed 97602 once gave "the release of b0 at frame 41 matches no action of the
// vocabulary". Many tasks and noise seeds, with and without the gripper log. Without the gripper
// log, an object that the tracker loses in every frame after its release was last seen in the
// hand, and nothing says that the hand let it go: the track ends with it held, and the
// demonstration lacks the last put-down (with the log, it is set down under where it was let go).
// A wider sweep (10 recordings of each of 17 tasks, 20 noise seeds: 6,840 imports) left one
// failure class, not at the track's end: without the log, Hanoi's back-to-back moves at 10 frames
// per second, where a set-down seen late by noise meets the next grasp (noise seed 97613).
TEST(TrackEnd, ATrackThatEndsRightAfterTheLastReleaseImports) {
  std::vector<std::pair<std::string, std::uint64_t>> demos = {{"sorting", 97601}};
  for (const std::string& task : every_task())
    for (std::uint64_t seed = 0; seed < static_cast<std::uint64_t>(kSeeds); ++seed)
      demos.emplace_back(task, seed);
  int imports = 0, lost = 0;
  for (const auto& [task, seed] : demos) {
    const Demonstration d = record(task, 3, seed);
    for (std::uint64_t noise = 97602; noise < 97602 + 2 * kSeeds; ++noise) {
      for (const bool gripper : {true, false}) {
        TrackExportOptions e = tracker(noise);
        e.gripper = gripper;
        const TrackInputs track = export_track(d, e);
        const TrackImportResult r = import_track(vocabulary(), track);
        const std::string id = fmt::format("{} seed {} noise seed {}{}", task, seed, noise,
                                           gripper ? "" : " without gripper log");
        EXPECT_TRUE(r.report.segmentation.ok())
            << id << fmt::format(": {}", fmt::join(r.report.segmentation.problems, "\n"));
        ++imports;
        if (gripper || !lost_after_last_release(d, track)) {
          EXPECT_EQ(sequence(r.demonstration.actions), sequence(d.actions)) << id;
          continue;
        }
        // Lost after the release (or an identical instance was): the release seen, or the
        // demonstration up to the last action, then at most the grasp of that action's object.
        ++lost;
        const std::vector<ActionSegment> before(d.actions.begin(), d.actions.end() - 1);
        std::vector<ActionSegment> got = r.demonstration.actions;
        if (got.size() == d.actions.size() && is_grasp(got.back().action) &&
            got.back().args.front() == d.actions.back().args.front())
          got.pop_back();
        const std::string seen = sequence(got);
        EXPECT_TRUE(seen == sequence(d.actions) || seen == sequence(before))
            << id << ": " << sequence(r.demonstration.actions);
      }
    }
  }
  EXPECT_GE(imports, 40);
  EXPECT_LT(lost, imports / 10);
}

// A body at rest near the surface under it is set down on it, upright; one in the air is left.
TEST(Support, SettleSetsRestingBodiesDownOnWhatIsUnderThem) {
  world::Scene s = world::make_empty_scene(world::Robot::panda().home());
  world::Body lower, upper, flying;
  lower.name = "lower";
  lower.extents = {0.04, 0.04, 0.04};
  lower.pose = world::make_pose(0.4, 0.0, 0.024);  // 4 mm above the table
  upper = lower;
  upper.name = "upper";
  upper.pose = world::make_pose(0.405, 0.0, 0.058);  // 2 mm into the lower one (once it is set)
  upper.pose.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                        Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitX()).toRotationMatrix();
  flying = lower;
  flying.name = "flying";
  flying.pose = world::make_pose(0.6, 0.2, 0.2);
  s.bodies = {upper, flying, lower};
  EXPECT_NEAR(support_gap(s, 2), 0.004, 1e-9);
  settle(s, 0.02);
  EXPECT_NEAR(world::bottom_z(s.bodies[2]), 0.0, 1e-9);
  EXPECT_NEAR(world::bottom_z(s.bodies[0]), 0.04, 1e-9);
  EXPECT_NEAR(world::yaw_of(s.bodies[0].pose), 0.5, 1e-9);
  EXPECT_NEAR(s.bodies[0].pose.linear()(2, 2), 1.0, 1e-12);  // upright
  EXPECT_NEAR(s.bodies[1].pose.translation().z(), 0.2, 1e-12);
}

// --- import-problem -------------------------------------------------------------------------

// The first and the last frame of a noisy track of a recorded demonstration (as two photos: no
// detection left out): the problem's goal, over the task's goal predicates, is the recorded
// problem's goal (a pile on a plate is `in` it all the way up, but an item stacked on one in the
// plate is on that one, not put in), and its scene is the first frame's, settled (every body on
// the surface under it).
TEST(ImportProblem, FromTwoFramesOfANoisyTrackTheGoalIsTheTasks) {
  for (const char* task :
       {"stacking", "sorting", "washing", "cooking", "cook-and-plate", "paint-and-sort"}) {
    const tamp::TampProblem original = tasks::generate(task, 3, 5);
    const Demonstration d = record(task, 3, 5);
    TrackExportOptions e = tracker(7);
    e.drop = 0;
    const TrackInputs track = export_track(d, e);
    std::vector<std::string> predicates;
    for (const tamp::NamedAtom& a : original.goal)
      if (std::find(predicates.begin(), predicates.end(), a.predicate) == predicates.end())
        predicates.push_back(a.predicate);
    ProblemImportOptions o;
    o.goal_predicates = predicates;
    o.name = "q";
    const tamp::TampProblem p = import_problem(vocabulary(), track, 0, track.poses.back().id, o);
    EXPECT_EQ(p.task, task);
    EXPECT_EQ(p.name, "q");
    for (const tamp::NamedAtom& a : original.goal)
      EXPECT_EQ(std::count(p.goal.begin(), p.goal.end(), a), 1) << task << ": " << a.predicate;
    // Beyond the task's goal only what P's classifiers add to it: an item on a place's floor is
    // `on` the place too (cook-and-plate's bottom item on the plate), which the reference domain
    // does not model (a domain inferred from a demonstration does: its put-in gains it).
    std::vector<tamp::NamedAtom> reference_goal;
    for (const tamp::NamedAtom& a : p.goal) {
      if (std::count(original.goal.begin(), original.goal.end(), a) == 1) {
        reference_goal.push_back(a);
        continue;
      }
      EXPECT_TRUE(a.predicate == "on" && p.scene.find_fixture(a.args[1]) >= 0 &&
                  std::count(p.goal.begin(), p.goal.end(), tamp::NamedAtom{"in", a.args}) == 1)
          << task << ": (" << a.predicate << " " << fmt::format("{}", fmt::join(a.args, " "))
          << ")";
    }
    EXPECT_EQ(reference_goal.size(), original.goal.size()) << task;
    for (std::size_t i = 0; i < p.scene.bodies.size(); ++i)
      EXPECT_NEAR(support_gap(p.scene, static_cast<int>(i)), 0.0, 1e-9) << task;
    // And the problem is one the task's reference domain solves.
    tamp::TampProblem with_rules = p;
    with_rules.goal = reference_goal;
    with_rules.rules = tasks::task_rules(task);
    const tamp::SolveResult r = tamp::solve(tasks::oracle_domain(task), with_rules);
    EXPECT_TRUE(r.success) << task << ": " << r.reason;
  }
}

TEST(ImportProblem, FromTwoScenesTheGoalIsWhatChanged) {
  const tamp::TampProblem original = tasks::generate("table-cleaning", 3, 2);
  const tamp::SolveResult r = tamp::solve(tasks::oracle_domain("table-cleaning"), original);
  ASSERT_TRUE(r.success) << r.reason;
  ProblemImportOptions o;
  o.goal_predicates = {"in"};
  const tamp::TampProblem p =
      import_problem(vocabulary(), original.scene, "a.json", r.final_scene, "b.json", {}, o);
  std::vector<tamp::NamedAtom> want = original.goal, got = p.goal;
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  for (const tamp::ObjectDecl& d : p.objects) {
    const tamp::ObjectDecl* was = nullptr;
    for (const tamp::ObjectDecl& e : original.objects)
      if (e.name == d.name)
        was = &e;
    ASSERT_NE(was, nullptr) << d.name;
    EXPECT_EQ(d.type, was->type) << d.name;  // boxes blocks, cylinders food, the bin a bin
  }
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ImportProblem, BadInputNamesTheFileTheFrameAndTheObject) {
  const Demonstration d = record("stacking", 3, 0);
  TrackInputs track = export_track(d, {});
  const int last = track.poses.back().id;
  EXPECT_NE(error_of([&] { (void)import_problem(vocabulary(), track, 0, last + 5); })
                .find("scene_gt.json: the goal frame " + std::to_string(last + 5) +
                      " is not in the track (frames 0 to " + std::to_string(last) + ")"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), track, 3, 3);
            }).find("the initial and the goal frame are both 3"),
            std::string::npos);
  // Nothing changes between two frames of the same rest.
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), track, 0, 1);
            }).find("the goal configuration holds no atom that the initial one does not"),
            std::string::npos);
  ProblemImportOptions bad;
  bad.goal_predicates = {"tasty"};
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), track, 0, last, bad);
            }).find("--goal-predicates: 'tasty' is not a predicate"),
            std::string::npos);
  // An object missing from the goal frame.
  TrackInputs missing = track;
  missing.poses.back().detections.pop_back();
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), missing, 0, last);
            }).find(fmt::format("scene_gt.json: frame {}: 1 of ", last)),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), missing, 0, last);
            }).find("not detected; import-problem needs every object in both frames"),
            std::string::npos);
  // Scenes that do not hold the same bodies; a kind without a type.
  const tamp::TampProblem p = tasks::generate("stacking", 2, 0);
  world::Scene other = p.scene;
  other.bodies.pop_back();
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), p.scene, "a.json", other, "b.json", {}, {});
            }).find("a.json: bodies: 'b1' is not in b.json"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), p.scene, "a.json", p.scene, "a.json",
                                   {{"b0", "gizmo"}}, {});
            }).find("--type b0=gizmo: 'gizmo' is not a type of the vocabulary"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              (void)import_problem(vocabulary(), p.scene, "a.json", p.scene, "a.json",
                                   {{"b0", "sink"}}, {});
            }).find("'b0' is a body of the scene, so its type must be a kind of item"),
            std::string::npos);
}

}  // namespace
}  // namespace di::demo
