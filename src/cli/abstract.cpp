// domain-infer abstract demo.json [--json]: the logical trajectory of a demonstration, the
// pre-image and post-image of every action under the classifiers of P.
#include <fmt/core.h>

#include "cli/command.h"
#include "core/json.h"
#include "demo/demonstration.h"
#include "tamp/problem_io.h"
#include "tamp/vocabulary.h"

namespace di::cli {

namespace {

std::vector<std::string> atoms(const demo::LogicalState& s) {
  std::vector<std::string> out;
  for (const demo::NamedAtom& a : s)
    out.push_back(tamp::atom_to_text(a));
  return out;
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v)
    s += (s.empty() ? "" : " ") + x;
  return s;
}

int run_abstract(const std::string& path, bool json) {
  const demo::Demonstration d = demo::load_demonstration(path);
  const demo::LogicalTrajectory t = demo::logical_trajectory(tamp::Vocabulary::standard(), d);
  if (json) {
    Json steps = Json::array();
    for (const demo::LogicalStep& s : t.steps) {
      steps.push_back({{"action", s.action},
                       {"args", s.args},
                       {"pre_image", atoms(s.pre_image)},
                       {"post_image", atoms(s.post_image)}});
    }
    Json objects = Json::array();
    for (const demo::ObjectDecl& o : t.objects)
      objects.push_back({{"name", o.name}, {"type", o.type}});
    fmt::print("{}\n", Json{{"task", d.task},
                            {"objects", objects},
                            {"initial", atoms(t.initial)},
                            {"steps", steps},
                            {"final", atoms(t.final)}}
                           .dump());
    return kExitSuccess;
  }
  fmt::print("initial: {}\n", join(atoms(t.initial)));
  for (std::size_t i = 0; i < t.steps.size(); ++i) {
    const demo::LogicalStep& s = t.steps[i];
    fmt::print("{:>3}. ({}{}{})\n", i + 1, s.action, s.args.empty() ? "" : " ", join(s.args));
    fmt::print("     pre:  {}\n     post: {}\n", join(atoms(s.pre_image)),
               join(atoms(s.post_image)));
  }
  fmt::print("final: {}\n", join(atoms(t.final)));
  return kExitSuccess;
}

}  // namespace

void add_abstract_command(CLI::App& app, int& exit_code) {
  auto path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand(
      "abstract", "Print a demonstration's logical trajectory (pre-/post-image of every action)");
  auto flags = std::make_shared<FlagSet>(*cmd);
  flags->input("demonstration", *path, "demonstration@1 JSON file")->required();
  flags->json(*json);
  cmd->callback([path, json, flags, &exit_code] {
    exit_code = guarded(*flags, [&] { return run_abstract(*path, *json); });
  });
}

}  // namespace di::cli
