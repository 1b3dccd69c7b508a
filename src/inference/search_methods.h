// The search methods by name: the table of search_methods.cpp (name, whether it starts from the
// scores), which everything else reads (to_string, parse_method, method_names, the CLI's --method
// choices, the Python module, the results file's method column). What runs each method is its
// row in search.cpp's table of runners. Adding a method: its constant here, its row in each
// table (a method without a runner is refused by the search, and by a test). Apart from
// search.cpp, so that the loaders' fuzz build reads the names without the search.
#pragma once

#include <string>
#include <vector>

namespace di::inference {

enum class Method { kOurs, kRib, kContraction, kHillClimbing };

struct MethodInfo {
  Method method;
  const char* name;  // "ours", "rib", "contraction", "hill-climbing"
  bool uses_scores;  // kOurs; the blind baselines ignore the scores
};
// Every method, in the enum's order.
const std::vector<MethodInfo>& methods();
const MethodInfo& method_info(Method method);
std::vector<std::string> method_names();

std::string to_string(Method method);
// Parses the names above; throws InputError otherwise.
Method parse_method(const std::string& name);

}  // namespace di::inference
