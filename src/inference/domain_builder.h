// Domain construction from demonstrations (paper Section IV-C): the PDDL domain D of a domain set
// ω.
//
// Lifting. An action instance a(o_1 … o_k) binds parameter i to object o_i. A lifted atom
// p(?x_j1 … ?x_jm) is "true in an image X of the instance" iff its grounding under that binding,
// p(o_j1 … o_jm), is in X. The lifted image of X is the set of all such lifted atoms, so:
//   - an atom whose arguments are all among the instance's arguments lifts to parameter terms;
//   - a domain constant of the signature (Signature::types.constants) lifts to itself, and also to
//     every parameter it fills;
//   - an atom mentioning any other object is dropped (it says nothing about the parameters);
//   - a nullary atom (handempty) is kept as it is;
//   - when the same object fills several parameters (a(b, b)), an atom mentioning it lifts once for
//     every choice of those parameters: clear(b) becomes both (clear ?x1) and (clear ?x2). The
//     intersection with instances that bind distinct objects then keeps only the readings that hold
//     there too. No equality literals are added unless BuildOptions::equality asks for them.
// Precondition = ∩ over the action's instances of the lifted pre-images, restricted to ω's
// predicates. With Post = ∩ of the lifted post-images: add effects = Post \ Precondition, delete
// effects = Precondition \ Post. With BuildOptions::observed_deletes (traces), delete effects are
// also every atom an instance saw change from true to false that no instance has true afterwards
// (an atom deleted where it happened to hold: switch_on deletes calibrated, which not every
// switch_on found true). A change with several readings (repeated arguments) needs none of them
// when a delete above or the one reading of another change explains it; otherwise all of its
// readings are kept. Restriction to ω commutes with lifting and intersection, so the builder
// computes the images once over all of P and filters per ω: a build costs O(|atoms|).
//
// Negative preconditions (BuildOptions::negative_preconditions, for traces of a domain with
// :negative-preconditions): every lifted atom over the action's parameters and the constants whose
// types fit the predicate's (no parameter twice in one atom) that is false in every pre-image.
//
// An action of ω with no instance in the demonstrations cannot be built: it is reported in
// BuiltDomain::unbuilt_actions and left out of the domain. The domain's types and constants are the
// signature's; its predicates are ω's, in signature order, typed as in the signature; actions are
// in signature order with parameters ?x1 … ?xk typed from the action's signature; atoms are in a
// fixed (sorted) order. The same inputs therefore always give the same domain and the same PDDL
// text.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "demo/logical.h"
#include "inference/domain_set.h"
#include "inference/lifted_atom.h"
#include "pddl/model.h"
#include "tamp/signature.h"

namespace di::inference {

struct BuildOptions {
  std::string domain_name = "inferred";
  // Also the deletes seen outside the precondition (see above). Off for the robot's
  // demonstrations, whose domains stay those of the paper's rule (with it, the classifiers' images
  // of hanoi's demonstrations give Contraction another path: 4430 motion queries instead of 4378).
  bool observed_deletes = false;
  // Also (not atom) preconditions: the lifted atoms false in every pre-image (see above).
  bool negative_preconditions = false;
  // Also equality preconditions between two parameters of compatible types: (= ?xi ?xj) when every
  // instance bound both to the same object, (not (= ?xi ?xj)) when none did.
  bool equality = false;
};

// A parameter of a built action that no precondition atom mentions: the domain lets the planner
// choose any object of its type there (unstack ?x1 ?x2 without (on ?x1 ?x2)). Sometimes that is
// right (the goal decides it: stack's ?x2); sometimes the demonstrations bound it with an atom ω
// left out, and the domain then solves a problem only when the planner's choice happens to be the
// right object. inference/tamp_tester.h says how the tests tell the two apart.
struct FreeParameter {
  std::string action;
  int parameter = 0;  // 0-based: ?x<parameter + 1>
  // The atoms of the demonstrations' precondition over all of P (every demonstrated instance had
  // them) that mention the parameter, as "(on ?x1 ?x2)"; empty when the demonstrations never bound
  // it either.
  std::vector<std::string> bound_in_demonstrations;
  bool operator==(const FreeParameter&) const = default;
};

struct BuiltDomain {
  pddl::Domain domain;
  std::vector<std::string> unbuilt_actions;  // actions of ω without an instance, signature order
  // The free parameters of the built actions, in action order, then parameter order.
  std::vector<FreeParameter> free_parameters;
};

// "unstack ?x2 (bound in the demonstrations by (on ?x1 ?x2))", or "put-in ?x2 (never bound in the
// demonstrations)".
std::string to_string(const FreeParameter& free);

// A demonstrated step a precondition atom came from: the instance of the action and the atom's
// grounding there (which held in its pre-image).
struct DemonstratedStep {
  int trajectory = 0;  // 0-based, in the builder's order
  int step = 0;        // 0-based, within the trajectory
  std::string action;  // "(unstack b1 b0)"
  std::string atom;    // "(on-table b0)"
  bool operator==(const DemonstratedStep&) const = default;
};

class DomainBuilder {
 public:
  // Checks every trajectory against the signature (known action, predicate, object and type names,
  // arities, argument types) and throws InputError naming `source`, the trajectory and the step.
  DomainBuilder(tamp::Signature signature, std::vector<demo::LogicalTrajectory> trajectories,
                BuildOptions options = {}, const std::string& source = "demonstration");

  // The domain of ω. `dropped` lists precondition atoms to leave out of their actions'
  // preconditions (the precondition refinement, search.h); an action's effects stay those of its
  // whole intersected precondition, so dropping an atom the action keeps true adds no effect.
  BuiltDomain build(const DomainSet& set, std::span<const PreconditionAtom> dropped = {}) const;

  const tamp::Signature& signature() const { return signature_; }
  const std::vector<demo::LogicalTrajectory>& trajectories() const { return trajectories_; }
  // How many instances of signature action `action` the demonstrations hold.
  int instance_count(int action) const;
  // The lifted precondition and post-image intersection over all of P (before restriction to ω).
  const std::vector<LiftedAtom>& precondition(int action) const;
  const std::vector<LiftedAtom>& post_image(int action) const;
  // The delete effects over all of P: the precondition's atoms the post-images lack, and the
  // changes seen outside the precondition (see above).
  const std::vector<LiftedAtom>& delete_effects(int action) const;
  // With BuildOptions::negative_preconditions: the atoms false in every pre-image, over all of P.
  const std::vector<LiftedAtom>& negative_precondition(int action) const;
  // Whether signature action `action` adds predicate `predicate` in every domain built with both:
  // an atom of its post-image over P that its precondition lacks (restriction to ω keeps or drops
  // it with the predicate). False for an action without demonstrations.
  bool adds(int action, int predicate) const;
  // Whether the atom is in the action's precondition and not in its post-image: the action makes
  // it false in every demonstrated instance (a delete effect, not a coincidence).
  bool deletes(const PreconditionAtom& atom) const;
  // The demonstrated instances of the atom's action, each with the atom's grounding there, in
  // trajectory and step order. For an atom of the precondition, it held in every one of them.
  std::vector<DemonstratedStep> provenance(const PreconditionAtom& atom) const;

 private:
  struct ActionModel {
    int instances = 0;
    std::vector<LiftedAtom> pre;              // sorted
    std::vector<LiftedAtom> post;             // sorted
    std::vector<LiftedAtom> deletes;          // sorted
    std::vector<LiftedAtom> negative;         // sorted; with negative_preconditions
    std::vector<LiftedAtom> equal, distinct;  // (= ?xi ?xj) pairs; with equality
  };
  // Fills deletes and, as asked, negative, equal and distinct.
  void learn_beyond_intersections();
  tamp::Signature signature_;
  std::vector<demo::LogicalTrajectory> trajectories_;
  BuildOptions options_;
  std::vector<ActionModel> models_;  // per signature action
};

// Convenience: one build.
BuiltDomain build_domain(const tamp::Signature& signature, const DomainSet& set,
                         std::span<const demo::LogicalTrajectory> trajectories,
                         const BuildOptions& options = {});

// The lifted image of a logical state for one instance (exposed for tests and diagnostics).
std::vector<LiftedAtom> lift(const tamp::Signature& signature, const tamp::LogicalState& image,
                             std::span<const std::string> args);

// A PDDL problem over `domain` (typically a built candidate) for a logical initial state and goal.
// Atoms over predicates the domain lacks are left out of the initial state (closed world: the
// domain cannot see them); goal atoms the domain cannot express are returned in
// `unexpressed_goal` rather than dropped silently, since a goal the task planner cannot state
// cannot be planned for. `objects` are the problem's own: the domain's constants are known by name
// too. Unknown objects or types, and wrong arities, are InputErrors.
struct BuiltProblem {
  pddl::Problem problem;
  std::vector<tamp::NamedAtom> unexpressed_goal;
};
BuiltProblem build_problem(const pddl::Domain& domain, std::span<const tamp::ObjectDecl> objects,
                           const tamp::LogicalState& initial, std::span<const tamp::NamedAtom> goal,
                           const std::string& name = "problem");

std::string to_string(const tamp::NamedAtom& atom);  // "(on a b)"

}  // namespace di::inference
