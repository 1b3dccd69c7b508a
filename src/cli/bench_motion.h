// `domain-infer bench motion [--json]`: the motion benchmark (see motion/benchmark.h), printed for
// people or as one JSON object.
#pragma once

namespace di::cli {

// Runs the benchmark and prints it; returns the exit status (0).
int run_motion_bench(bool json);

}  // namespace di::cli
