// domain-infer vocabulary [--json]: the full predicate set P and action set A with their types.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "tamp/vocabulary.h"

namespace di::cli {

namespace {

Json elements(const std::vector<tamp::ElementSignature>& v) {
  Json out = Json::array();
  for (const tamp::ElementSignature& e : v) {
    out.push_back({{"name", e.name}, {"types", e.parameter_types}});
  }
  return out;
}

std::string text(const tamp::ElementSignature& e) {
  std::string s = "(" + e.name;
  for (const std::string& t : e.parameter_types)
    s += " ?" + t;
  return s + ")";
}

}  // namespace

void add_vocabulary_command(CLI::App& app, int& exit_code) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd =
      app.add_subcommand("vocabulary", "List the full predicate set P and action set A");
  cmd->add_flag("--json", *json, "Print {\"types\", \"predicates\", \"actions\"}");
  cmd->callback([json, &exit_code] {
    exit_code = guarded([&] {
      const tamp::Signature& sig = tamp::Vocabulary::standard().signature();
      if (*json) {
        Json types = Json::array();
        for (const pddl::Type& t : sig.types.types) {
          types.push_back(
              {{"name", t.name},
               {"parent", t.parent < 0
                              ? Json(nullptr)
                              : Json(sig.types.types[static_cast<std::size_t>(t.parent)].name)}});
        }
        fmt::print("{}\n", Json{{"types", types},
                                {"predicates", elements(sig.predicates)},
                                {"actions", elements(sig.actions)}}
                               .dump());
        return kExitSuccess;
      }
      fmt::print("types:\n");
      for (const pddl::Type& t : sig.types.types) {
        if (t.parent >= 0) {
          fmt::print("  {} - {}\n", t.name,
                     sig.types.types[static_cast<std::size_t>(t.parent)].name);
        }
      }
      fmt::print("predicates ({}):\n", sig.predicates.size());
      for (const auto& p : sig.predicates)
        fmt::print("  {}\n", text(p));
      fmt::print("actions ({}):\n", sig.actions.size());
      for (const auto& a : sig.actions)
        fmt::print("  {}\n", text(a));
      return kExitSuccess;
    });
  });
}

}  // namespace di::cli
