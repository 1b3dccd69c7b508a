// domain-infer: infer PDDL planning domains for task and motion planning from demonstrations.
#include <fmt/core.h>
#include <CLI/CLI.hpp>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "cli/command.h"
#include "core/input_limits.h"
#include "core/logging.h"
#include "learning/relevance_model.h"

#ifndef DI_VERSION
#define DI_VERSION "unknown"
#endif

namespace {

// CLI11's wording, in terms of our flags ("--seed: At Most 1 required but received 2").
std::string usage_message(const CLI::ParseError& e) {
  const std::string m = e.what();
  const std::string at_most = ": At Most ", received = " required but received ";
  const std::size_t a = m.find(at_most), r = m.find(received);
  if (a == std::string::npos || r == std::string::npos || r < a)
    return m;
  const std::string name = m.substr(0, a);
  const std::string most = m.substr(a + at_most.size(), r - a - at_most.size());
  const std::string got = m.substr(r + received.size());
  return most == "1" ? fmt::format("{} was given {} times; give it once", name, got)
                     : fmt::format("{} takes at most {} values, got {}", name, most, got);
}

// --json anywhere before "--" asks for JSON errors too, also for errors found while parsing.
bool wants_json(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if (a == "--")
      return false;
    if (a == "--json")
      return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "domain-infer: planning domains for task and motion planning, inferred from demonstrations"};
  app.set_version_flag("--version", std::string("domain-infer ") + DI_VERSION);
  app.require_subcommand(1);
  // -v may follow the subcommand too: `domain-infer infer ... -v`.
  app.fallthrough();
  int verbosity = 0;
  app.add_flag("-v,--verbose", verbosity,
               "Progress of long runs on stderr (infer: one line per domain test; bench tasks: one "
               "line per problem)");
  std::string max_input_mb;
  app.add_option("--max-input-mb", max_input_mb,
                 "Largest input file read, in MB (default 256); a larger one is a limit (exit 3)");
  di::install_memory_reserve();
  di::cli::set_json_errors(wants_json(argc, argv));
  {
    std::string line = "domain-infer";
    for (int i = 1; i < argc; ++i)
      line += std::string(" ") + argv[i];
    di::cli::set_command_line(std::move(line));
  }

  int exit_code = di::cli::kExitSuccess;
  di::cli::add_all_commands(app, exit_code);

  app.parse_complete_callback([&] {
    di::cli::set_verbosity(verbosity);
    di::setup_logging(verbosity);
    if (!max_input_mb.empty())
      di::set_max_input_bytes(di::cli::parse_megabytes("--max-input-mb", max_input_mb) << 20);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    di::cli::report_error(usage_message(e) + " (see --help)", {}, di::cli::kExitBadInput);
    return di::cli::kExitBadInput;
  } catch (...) {
    // Subcommand bodies are guarded; this catches what escapes the set-up around them.
    return di::cli::report_current_exception();
  }
  // Output is buffered: a full disk or a closed file shows only here.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::fprintf(stderr, "error: writing standard output failed: %s\n",
                 err != 0 ? std::strerror(err) : "I/O error");
    return di::cli::kExitBadInput;
  }
  // A limit hit while the estimators' module was still loading in the background: the exit
  // handlers would wait for the dynamic loader, so the process ends here.
  if (di::learning::networks_loading()) {
    std::fflush(stderr);
    std::_Exit(exit_code);
  }
  return exit_code;
}
