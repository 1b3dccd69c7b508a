// TAMP problems from perceived scenes (`domain-infer import-problem`): on a real robot the
// validation problems are set up by hand and photographed, and processed as the demonstration is.
// The initial configuration becomes the problem's scene, and its goal the atoms that hold in the
// goal configuration and not in the initial one, under P's classifiers (optionally only those of
// some predicates).
//
// From a pose track (the BOP files of import-track, track_import.h): two frames of it. Every
// movable object must be detected in both; identical instances (one obj_id) are named at the
// initial frame as import-track names them, and at the goal frame each is the detection nearest
// where it was (the assignment of least total motion), so an object that did not move keeps its
// name. A tracked pose is noisy: every body is set down upright on the surface under it (the
// table, a fixture's floor, the body below) when it is within `settle` of it, so that the scene
// is one a robot could be in. The robot stands at its base of the setting, at its home
// configuration, with the gripper open.
//
// From two scene@1 files: the bodies and fixtures must be the same in both (by name); the
// initial scene is the problem's, as it is. Objects are typed by their kind (a box is a block,
// a cylinder food, a disc a disc; a fixture the type of its kind's name), unless `types` says
// otherwise.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "demo/track_import.h"
#include "tamp/problem.h"
#include "tamp/vocabulary.h"

namespace di::demo {

struct ProblemImportOptions {
  std::string name = "imported";  // the problem's name
  std::string task;               // its task label; empty: objects.json's (a track) or none
  std::vector<std::string> goal_predicates;  // empty: all of P
  double settle = 0.02;  // metres: a body this near its support is set down on it (tracks)
};

// Throws InputError naming the file, the frame and the object: a frame that is not in the track,
// an object not detected in it, more detections of a model than it has instances, a goal that
// adds no atom.
tamp::TampProblem import_problem(const tamp::Vocabulary& vocabulary, const TrackInputs& track,
                                 int initial_frame, int goal_frame,
                                 const ProblemImportOptions& options = {});

// `types`: object name -> vocabulary type, over the defaults. Throws InputError naming the file
// and the object: a body or fixture missing from the other scene, a type that is not one (or of
// the wrong kind), a held body, a goal that adds no atom.
tamp::TampProblem import_problem(const tamp::Vocabulary& vocabulary, const world::Scene& initial,
                                 const std::string& initial_source, const world::Scene& goal,
                                 const std::string& goal_source,
                                 const std::map<std::string, std::string>& types,
                                 const ProblemImportOptions& options = {});

}  // namespace di::demo
