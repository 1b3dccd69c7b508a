// `domain-infer bench tracks [--json]`: pose tracks with tracker-like noise, segmented and
// inferred from (experiments/track_benchmark.h), printed for people or as one JSON object.
#pragma once

#include <CLI/CLI.hpp>

namespace di::cli {

// Adds the `tracks` scenario to `bench`.
void add_tracks_bench(CLI::App& bench, int& exit_code);

}  // namespace di::cli
