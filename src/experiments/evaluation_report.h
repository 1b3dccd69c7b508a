// What `domain-infer evaluate` makes of its rows: one SVG figure per experiment that has rows, and
// a self-contained HTML report (figures inline, tables of the numbers, the paper's published
// numbers beside ours where the paper gives them, and how far ours are from them).
#pragma once

#include <string>
#include <vector>

#include "core/json.h"
#include "experiments/evaluation.h"

namespace di::experiments {

struct EvaluationFigure {
  std::string experiment;  // fig4, fig5, fig6, table1, scale
  std::string file;        // "fig4.svg"
  std::string title;
  std::string svg;
};

// The figures of the experiments that have rows, in experiment_names() order.
std::vector<EvaluationFigure> evaluation_figures(const std::vector<Json>& rows);

// The paper's published numbers: Table I (composed tasks, 3–9 objects) and the claim of Fig. 4.
struct PaperTable1Row {
  std::string task;
  std::vector<int> success;  // percent, at 3, 4, …, 9 objects
};
const std::vector<PaperTable1Row>& paper_table1();
inline constexpr double kPaperFig4Claim = 90;  // "above 90 % even with up to nine objects"

struct ReportContext {
  std::string version;   // domain-infer's
  std::string machine;   // CPU, cores, memory, OS
  std::string versions;  // compiler and libraries
  std::string command;   // the command line
};

std::string evaluation_report_html(const ResultsFile& results,
                                   const std::vector<EvaluationFigure>& figures,
                                   const ReportContext& context);

}  // namespace di::experiments
