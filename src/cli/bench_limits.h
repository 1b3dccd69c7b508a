// `domain-infer bench limits [--json]`: how closely the commands keep --time-limit
// (experiments/limits_benchmark.h), printed for people or as one JSON object.
#pragma once

#include <CLI/CLI.hpp>

namespace di::cli {

// Adds the `limits` scenario to `bench`.
void add_limits_bench(CLI::App& bench, int& exit_code);

}  // namespace di::cli
