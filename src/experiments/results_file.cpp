#include "experiments/results_file.h"

#include <algorithm>
#include <limits>
#include <set>

#include "core/error.h"
#include "inference/search_methods.h"

namespace di::experiments {

namespace {

constexpr const char* kDroppedPreconditions = "dropped_preconditions";

}  // namespace

const std::vector<std::string>& method_names() {
  // The search methods (inference's table, search.h), with the behaviour-cloning baselines after
  // ours: the figures' colour order; last, ours executed in the physical world (issue 26).
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out = inference::method_names();
    out.insert(out.begin() + 1, {"bc-logical", "bc-continuous", "bc-hybrid"});
    out.push_back("ours-physics");
    return out;
  }();
  return names;
}

const std::vector<std::string>& result_columns() {
  static const std::vector<std::string> columns = {"cell",
                                                   "experiment",
                                                   "kind",
                                                   "task",
                                                   "method",
                                                   "objects",
                                                   "seed",
                                                   "validation",
                                                   "demonstrations",
                                                   "success",
                                                   "reason",
                                                   "motion_queries",
                                                   "posed_motion_queries",
                                                   "planner_calls",
                                                   "tests",
                                                   "domain_set",
                                                   "domain",
                                                   "dropped_preconditions",
                                                   "time_s"};
  return columns;
}

Json comparable_row(const Json& row) {
  Json out = row;
  out.erase("time_s");
  return out;
}

namespace {

std::string csv_field(const Json& v) {
  std::string text;
  if (v.is_string())
    text = v.get<std::string>();
  else if (v.is_boolean())
    text = v.get<bool>() ? "true" : "false";
  else
    text = v.dump();
  if (text.find_first_of(",\"\n\r") == std::string::npos)
    return text;
  std::string quoted = "\"";
  for (const char ch : text) {
    if (ch == '"')
      quoted += '"';
    quoted += ch;
  }
  return quoted + "\"";
}

}  // namespace

std::string rows_to_csv(const std::vector<Json>& rows) {
  std::string out;
  for (const std::string& c : result_columns())
    out += (out.empty() ? "" : ",") + c;
  out += "\r\n";
  for (const Json& row : rows) {
    std::string line;
    for (std::size_t i = 0; i < result_columns().size(); ++i) {
      const std::string& column = result_columns()[i];
      // An optional column a row lacks (a file written before it existed) is empty.
      const bool absent = column == kDroppedPreconditions && !row.contains(column);
      line += (i ? "," : "") + (absent ? std::string() : csv_field(row.at(column)));
    }
    out += line + "\r\n";
  }
  return out;
}

ResultsFile read_results(const std::string& path) {
  return results_from_json(read_json_file(path), path);
}

ResultsFile results_from_json(const Json& json, const std::string& source) {
  const JsonField root(json, source);
  root.check_format("results", 1);
  ResultsFile out;
  out.protocol = root["protocol"].json();
  if (!out.protocol.is_object())
    root["protocol"].fail("expected an object");
  std::set<std::string> seen;
  for (const JsonField& row : root["rows"].elements()) {
    Json checked;
    for (const char* text :
         {"cell", "experiment", "kind", "task", "method", "reason", "domain_set", "domain"})
      checked[text] = row[text].text();
    for (const char* count : {"objects", "validation", "demonstrations"})
      checked[count] = row[count].integer(0, 1000000);
    for (const char* count : {"motion_queries", "posed_motion_queries", "planner_calls", "tests"})
      checked[count] = row[count].integer(0, std::numeric_limits<std::int64_t>::max());
    checked["seed"] = row["seed"].unsigned_integer();
    checked["success"] = row["success"].boolean();
    checked["time_s"] = row["time_s"].number_in(0, 1e9);
    // Optional (files made before the precondition refinement lack it).
    if (const auto dropped = row.optional("dropped_preconditions")) {
      checked["dropped_preconditions"] = Json::array();
      for (const JsonField& atom : dropped->elements())
        checked["dropped_preconditions"].push_back(atom.name());
    }
    if (checked["kind"] != "search" && checked["kind"] != "solve")
      row["kind"].fail("expected \"search\" or \"solve\"");
    const std::string method = checked["method"].get<std::string>();
    if (std::find(method_names().begin(), method_names().end(), method) == method_names().end())
      row["method"].fail("unknown method '" + checked["method"].get<std::string>() + "'");
    if (!seen.insert(checked["cell"].get<std::string>()).second)
      row["cell"].fail("cell '" + checked["cell"].get<std::string>() + "' appears twice");
    out.rows.push_back(std::move(checked));
  }
  if (const auto runs = root.optional("runs"))
    for (const JsonField& run : runs->elements()) {
      if (!run.json().is_object())
        run.fail("expected an object");
      out.runs.push_back(run.json());
    }
  return out;
}

Json results_json(const ResultsFile& file) {
  return {{"format", format_tag("results", 1)},
          {"protocol", file.protocol},
          {"rows", file.rows},
          {"runs", file.runs}};
}

}  // namespace di::experiments
