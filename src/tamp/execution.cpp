#include "tamp/execution.h"

#include <utility>

#include <fmt/format.h>

#include "core/timer.h"
#include "tamp/physical_check.h"

namespace di::tamp {

std::string step_text(const std::string& action, const std::vector<std::string>& args) {
  std::string s = "(" + action;
  for (const auto& a : args)
    s += " " + a;
  return s + ")";
}

namespace {

// One step's skill, from the memo when it has the answer.
motion::SkillResult run_step(const motion::SkillLibrary& skills, const std::string& action,
                             const world::Scene& scene, const std::vector<std::string>& args,
                             motion::SkillContext& context, Rng& rng, SkillMemo* memo,
                             SolveResult& result) {
  if (!memo) {
    motion::SkillResult r = skills.run(action, scene, args, context);
    result.motion_s += r.milliseconds / 1e3;
    return r;
  }
  const std::string key = SkillMemo::key(scene, action, args);
  if (const SkillMemo::Answer* answer = memo->find(key, rng)) {
    result.memoized_motion_queries += answer->result.queries;
    rng = answer->rng_after;
    return answer->result;
  }
  const Rng before = rng;
  motion::SkillResult r = skills.run(action, scene, args, context);
  result.motion_s += r.milliseconds / 1e3;
  memo->add(key, before, r, rng);
  return r;
}

}  // namespace

Execution::Execution(const Vocabulary& vocabulary, const world::Robot& robot,
                     const TampProblem& problem, const SolveOptions& options)
    : vocabulary_(vocabulary),
      problem_(problem),
      options_(options),
      limit_(Deadline::after_seconds(options.time_limit)),
      deadline_(Deadline::earliest(limit_, options.deadline)),
      rng_(options.seed),
      motion_planner_([&] {
        motion::PlannerOptions m = options.motion;
        m.deadline = Deadline::earliest(m.deadline, deadline_);
        return m;
      }()),
      context_(robot, motion_planner_, rng_, options.skills),
      scene_(problem.scene) {
  if (options.physics) {
    Stopwatch clock;
    physics_ = std::make_unique<physics::PhysicsWorld>(robot, problem.scene, *options.physics);
    physics_->settle();
    scene_ = physics_->scene();
    result_.physics_s += clock.seconds();
    result_.simulated_s = physics_->simulated_seconds();
    result_.slept_s = physics_->slept_seconds();
    discount_simulation();
  }
}

void Execution::discount_simulation() {
  deadline_ = Deadline::earliest(limit_.later_by(result_.physics_s), options_.deadline);
  motion_planner_.set_deadline(Deadline::earliest(options_.motion.deadline, deadline_));
}

Execution::~Execution() = default;

Execution::StepResult Execution::step(const std::string& action,
                                      const std::vector<std::string>& args) {
  result_.refused.reset();  // a refused step is the last one tried, or none
  if (deadline_.expired()) {
    result_.limit_hit = true;
    return {Outcome::kTimeLimit,
            fmt::format("time limit hit after {} step(s)", result_.plan.size())};
  }
  const motion::SkillResult r =
      run_step(vocabulary_.skills(), action, scene_, args, context_, rng_,
               options_.keep_trajectory || physics_ ? nullptr : options_.memo, result_);
  if (!r.ok()) {
    // A query the deadline cut short says nothing about the step: the limit ended the solve.
    if (deadline_.expired()) {
      result_.limit_hit = true;
      return {Outcome::kTimeLimit,
              fmt::format("time limit hit after {} step(s)", result_.plan.size())};
    }
    result_.refused = RefusedStep{action, args, scene_};
    return {Outcome::kSkillFailed, fmt::format("step {} {} failed: {}", result_.plan.size() + 1,
                                               step_text(action, args), r.reason)};
  }
  if (physics_)
    return physical_step(action, args, r);
  if (options_.keep_trajectory)
    result_.steps.push_back({action, args, scene_, r.trajectory, r.scene, {}});
  result_.plan.push_back(step_text(action, args));
  world::Scene before = std::move(scene_);
  scene_ = r.scene;
  return rules_kept(action, args, std::move(before));
}

Execution::StepResult Execution::physical_step(const std::string& action,
                                               const std::vector<std::string>& args,
                                               const motion::SkillResult& skill) {
  Stopwatch clock;
  std::vector<world::Scene> frames;
  std::vector<world::Scene>* sampled = options_.keep_trajectory ? &frames : nullptr;
  const physics::ExecutionReport report =
      physics_->execute(skill.trajectory, sampled, options_.physics_frame_period);
  physics_->settle(sampled, options_.physics_frame_period);
  world::Scene settled = physics_->scene();
  result_.physics_s += clock.seconds();
  result_.simulated_s = physics_->simulated_seconds();
  result_.slept_s = physics_->slept_seconds();
  discount_simulation();
  const PhysicalVerdict verdict =
      check_physical_step(vocabulary_, problem_, {scene_, skill.scene, settled, report});
  if (options_.keep_trajectory)
    result_.steps.push_back({action, args, scene_, skill.trajectory, settled, std::move(frames)});
  result_.plan.push_back(step_text(action, args));
  world::Scene before = std::exchange(scene_, std::move(settled));
  if (!verdict.ok()) {
    result_.physical_failure = std::string(to_string(verdict.failure));
    result_.refused = RefusedStep{action, args, std::move(before)};
    return {Outcome::kPhysicsFailed,
            fmt::format("step {} {} failed in the physical world: {}", result_.plan.size(),
                        result_.plan.back(), verdict.reason)};
  }
  return rules_kept(action, args, std::move(before));
}

Execution::StepResult Execution::rules_kept(const std::string& action,
                                            const std::vector<std::string>& args,
                                            world::Scene before) {
  for (const TaskRule& rule : problem_.rules) {
    if (auto broken = rule.violated(scene_)) {
      result_.refused = RefusedStep{action, args, std::move(before)};
      return {Outcome::kRuleBroken, fmt::format("step {} {} breaks the rule: {}",
                                                result_.plan.size(), result_.plan.back(), *broken)};
    }
  }
  return {};
}

Execution::StepResult Execution::step(const pddl::Domain& domain,
                                      const std::vector<pddl::Object>& objects,
                                      const pddl::PlanStep& step) {
  std::vector<std::string> args;
  for (const pddl::ObjectId o : step.args)
    args.push_back(objects[static_cast<std::size_t>(o)].name);
  const std::size_t executed_before = result_.plan.size();
  StepResult r = this->step(domain.actions[static_cast<std::size_t>(step.action)].name, args);
  if (result_.plan.size() > executed_before)
    result_.executed.push_back(step);
  return r;
}

SolveResult Execution::finish(bool success, std::string reason) {
  result_.success = success;
  result_.reason = std::move(reason);
  result_.motion_queries = motion_planner_.stats().queries;
  result_.time_s = clock_.seconds();
  result_.final_scene = scene_;
  return result_;
}

bool Execution::goal_holds(std::string* unmet) const {
  return tamp::goal_holds(vocabulary_, problem_, scene_, unmet);
}

SolveResult Execution::finish_at_goal() {
  std::string unmet;
  if (!goal_holds(&unmet)) {
    return finish(false,
                  fmt::format("the plan ran to its end but the goal atom {} is false", unmet));
  }
  return finish(true, "");
}

std::optional<std::string> Execution::initial_rule_broken() const {
  for (const TaskRule& rule : problem_.rules) {
    if (auto why = rule.violated(scene_))
      return "the initial scene breaks " + *why;
  }
  return std::nullopt;
}

}  // namespace di::tamp
