// One check of the arguments of an atom of P or an instance of an action of A against the
// element's parameter types, used wherever atoms and actions enter: tamp-problem@1 goals, the
// actions of demonstration@1 files, the domain builder's trajectories and Vocabulary::holds. An
// argument must be a known object whose declared type is a subtype of the parameter's type, and,
// in a scene, of the kind the parameter's type names: items are bodies, places are fixtures (the
// classifiers and skills read them so).
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tamp/signature.h"

namespace di::tamp {

// What a type asks of a scene object: a kind of item is a body, a kind of place a fixture, and
// a type above both (`object`) is either.
enum class SceneKind { Body, Fixture, Either };

// An argument as its caller knows it.
struct ArgumentInfo {
  std::string_view name;
  // Its declared type; none when the caller has no declarations (Vocabulary::holds on a scene).
  std::optional<std::string_view> type;
  // Whether it is a fixture of the scene; none without a scene.
  std::optional<bool> fixture;
  // False when the name is neither declared nor in the scene.
  bool known = true;
};

struct ArgumentError {
  std::optional<std::size_t> argument;  // from 0; none when the count is wrong
  std::string message;                  // "argument 2 of 'near' must be ..., and 'sink' is ..."
};

// What a type asks of a scene object (see SceneKind).
inline SceneKind scene_kind(const Signature& signature, std::string_view type) {
  if (signature.is_a(type, "item"))
    return SceneKind::Body;
  if (signature.is_a(type, "place"))
    return SceneKind::Fixture;
  return SceneKind::Either;
}

// Why `args` cannot be the arguments of `element` (a predicate or action of `signature`), or
// nothing when they can. The message names the element and the argument by its position from 1.
// (Inline, so that the loaders' fuzz build, which compiles a few files of this layer, needs no
// other file.)
inline std::optional<ArgumentError> argument_error(const Signature& signature,
                                                   const ElementSignature& element,
                                                   std::span<const ArgumentInfo> args) {
  const std::vector<std::string>& types = element.parameter_types;
  if (args.size() != types.size()) {
    return ArgumentError{std::nullopt, fmt::format("'{}' takes {} argument(s), got {}",
                                                   element.name, types.size(), args.size())};
  }
  for (std::size_t k = 0; k < args.size(); ++k) {
    const ArgumentInfo& a = args[k];
    if (!a.known)
      return ArgumentError{k, fmt::format("unknown object '{}'", a.name)};
    if (a.type && !signature.is_a(*a.type, types[k])) {
      return ArgumentError{
          k, fmt::format("argument {} of '{}' must be of type {}, and '{}' is a {}", k + 1,
                         element.name, types[k], a.name, *a.type)};
    }
    if (a.fixture) {
      const SceneKind want = scene_kind(signature, types[k]);
      if (want == SceneKind::Body && *a.fixture) {
        return ArgumentError{
            k, fmt::format("argument {} of '{}' must be a body of the scene (type {}), and '{}' "
                           "is a fixture",
                           k + 1, element.name, types[k], a.name)};
      }
      if (want == SceneKind::Fixture && !*a.fixture) {
        return ArgumentError{
            k, fmt::format("argument {} of '{}' must be a fixture of the scene (type {}), and "
                           "'{}' is a body",
                           k + 1, element.name, types[k], a.name)};
      }
    }
  }
  return std::nullopt;
}

}  // namespace di::tamp
