// Helpers shared by the inference tests: a demonstrated step from its images, an action by name.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "demo/logical.h"
#include "pddl/model.h"

namespace di::inference::testing {

inline demo::LogicalStep step(std::string action, std::vector<std::string> args,
                              tamp::LogicalState pre, tamp::LogicalState post) {
  return demo::LogicalStep{std::move(action), std::move(args), std::move(pre), std::move(post)};
}

inline const pddl::Action& action(const pddl::Domain& d, const std::string& name) {
  const auto id = d.find_action(name);
  if (!id)
    throw std::out_of_range("no action " + name + " in the domain");
  return d.actions.at(static_cast<std::size_t>(*id));
}

}  // namespace di::inference::testing
