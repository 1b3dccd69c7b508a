// Automatic segmentation of a demonstration without action labels: the events of the track
// become segments, and each segment is labelled with the vocabulary action whose pre- and
// post-image it matches.
//
// Events, in frame order:
//   grasp    the hand starts holding an object (Frame::held changes to it)
//   release  the hand lets it go
//   effect   an object's properties change (changes less than 0.5 s apart, with no grasp or
//            release between, count once: a wash that cleans and wets, a sensor that ramps)
// Boundaries: frame 0, then one between each two events: after a grasp, the last frame before
// the held object moves 2 cm sideways from where it was grasped (the end of the lift); after a
// release or an effect, the middle frame before the next event (nothing moves in between); the
// last frame after the last event. Segment i runs from boundary i to boundary i+1.
//
// Labels: each action has a template over the logical states (pre-image at the segment's first
// frame, post-image at its last), with x the event's object:
//   grasp:    pick(x)        pre on-table x            post holding x
//             unstack(x, y)  pre on x y                post holding x
//             take-out(x, p) pre in x p                post holding x
//   release:  put-down(x)    pre holding x             post on-table x
//             stack(x, y)    pre holding x             post on x y
//             put-in(x, p)   pre holding x             post in x p
//   transfer (a grasp and its release with no event between, as one segment):
//             move(x, f, t)  pre on x f, hand-empty    post on x t, hand-empty
//   effect:   wash(x, s)     pre in x s, hand-empty    gains clean x
//             cook(x, s)     pre in x s, hand-empty    gains cooked x
//             paint(x)       pre hand-empty            gains painted x
//             label(x, p)    pre holding p             gains labeled x
//             dry(x)         pre holding x             loses wet x
//             cool(x)        pre holding x             loses hot x
// and every argument must have its parameter's type. A grasp and its release become one
// transfer when a transfer template matches (a disc's move), else two segments. When several
// actions match, the one with more arguments wins (put-in(x, zone) over put-down(x) when the
// zone lies on the table, take-out(x, sink) over pick(x)); equally long matches are ambiguous. An
// ambiguous or unmatched segment is reported with its frames and gets no label.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"
#include "demo/demonstration.h"
#include "demo/logical.h"
#include "tamp/signature.h"

namespace di::demo {

enum class EventKind { kGrasp, kRelease, kTransfer, kEffect };
std::string to_string(EventKind kind);

struct Segment {
  EventKind kind = EventKind::kGrasp;
  std::string object;  // the event's object
  int first = 0;       // frames (indices into Demonstration::frames)
  int last = 0;
  int event = 0;                          // the frame of the event (a transfer: its grasp)
  std::vector<ActionSegment> candidates;  // the best-matching labels (one when explained)
  bool explained() const { return candidates.size() == 1; }
};

struct Segmentation {
  std::vector<Segment> segments;
  std::vector<std::string> problems;  // one line per unexplained or ambiguous segment
  bool ok() const { return problems.empty(); }
  // The labels of the explained segments, in order.
  std::vector<ActionSegment> actions() const;
};

// The predicates the templates read.
const std::vector<std::string>& segmentation_predicates();

// `states`: the logical state of every frame over at least segmentation_predicates() (see
// logical_states). Every frame must say what the hand holds (Frame::held). Labels are actions of
// `signature`, typed by its hierarchy.
Segmentation segment_demonstration(const tamp::Signature& signature, const Demonstration& d,
                                   const StateSequence& states);

Json to_json(const Segmentation& s);

}  // namespace di::demo
