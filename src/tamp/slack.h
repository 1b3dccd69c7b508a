// The classifiers' slack (a value type apart from the vocabulary, so that the demonstration@1
// loader, which reads a demonstration's hysteresis, needs none of the vocabulary's code).
#pragma once

namespace di::tamp {

// How far a classifier's thresholds move, for hysteresis over the frames of a noisy pose track
// (demo layer): a positive slack makes every predicate easier to hold (lenient), a negative one
// harder (strict), zero is the predicate's definition. Each classifier applies it to its own
// thresholds, so that it stays the one definition of its predicate. A predicate defined by a
// negation (clear: nothing rests on it) moves its inner test the other way. The sizes behind
// `smaller` and the attachment behind `holding` and `hand-empty` take no slack.
struct Slack {
  double distance =
      0.0;             // metres: rest tolerances, footprint overlaps, region borders, near, left-of
  double angle = 0.0;  // radians: upright
  double fraction = 0.0;  // of each property threshold (clean, cooked, hot, wet, painted, ...)

  Slack operator-() const { return {-distance, -angle, -fraction}; }
  bool operator==(const Slack&) const = default;
};

}  // namespace di::tamp
