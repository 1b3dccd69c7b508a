// `domain-infer bench amlgym --dir DIR [--domain D ...]`: the action-model-learning benchmark
// AMLGym with the trace path (experiments/amlgym_benchmark.h), one row per domain and learning
// split, printed as a table or as one JSON object.
#pragma once

#include <CLI/CLI.hpp>

namespace di::cli {

// Adds the `amlgym` scenario to `bench`.
void add_amlgym_bench(CLI::App& bench, int& exit_code);

}  // namespace di::cli
