// The results@1 file of `domain-infer evaluate` (docs/formats.md): one row per cell (a domain
// search, or a test problem solved by one method), and the same rows as CSV. Only core/json.h is
// needed, so the fuzz build compiles this loader alone.
#pragma once

#include <string>
#include <vector>

#include "core/json.h"

namespace di::experiments {

// The methods of results@1 rows.
const std::vector<std::string>& method_names();  // ours, bc-logical, …, rib, contraction, …

// The columns of results@1 rows, in order (results.csv's header). "dropped_preconditions" is
// optional (files written before the precondition refinement lack it; empty in the CSV then).
const std::vector<std::string>& result_columns();
// The row with the fields that vary from run to run (time_s) left out: rows of two runs of the same
// cells are the same when these are.
Json comparable_row(const Json& row);
// RFC 4180 CSV of the rows, with result_columns() as the header.
std::string rows_to_csv(const std::vector<Json>& rows);

// A results@1 file: {"format", "protocol", "rows", "runs"}; "runs" has one entry per invocation
// (wall time, threads, processes, per-experiment cell time).
struct ResultsFile {
  Json protocol;
  std::vector<Json> rows;
  std::vector<Json> runs;
};
// Reads and checks a results@1 file: every row has the columns with their kinds and a unique
// "cell". Throws InputError naming the file and the field.
ResultsFile read_results(const std::string& path);
ResultsFile results_from_json(const Json& json, const std::string& source);
Json results_json(const ResultsFile& file);

}  // namespace di::experiments
