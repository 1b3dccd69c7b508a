// Figures drawn with cairo as SVG text: a grid of panels, each either lines over a numeric x axis
// (points with error bars) or grouped bars over categories (bars with error bars and a marker
// each), with one legend for the figure.
#pragma once

#include <string>
#include <vector>

namespace di::experiments {

struct PlotSeries {
  std::string label;  // legend entry (one per distinct label in the figure)
  int color = 0;      // index into the palette
  bool dashed = false;
  std::vector<double> x;   // lines: the x values; bars: ignored
  std::vector<double> y;   // lines: one per x; bars: one per category (NaN: none)
  std::vector<double> lo;  // error bar ends, one per y (empty: none)
  std::vector<double> hi;
  std::vector<double> marker;  // bars only: a black tick at this value, one per y (NaN: none)
  std::vector<bool> flagged;   // bars only: a black × over the bar, one per y (empty: none)
};

struct PlotPanel {
  std::string title;
  std::string x_label, y_label;
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  bool log_y = false;
  std::vector<double> x_ticks;          // lines
  std::vector<std::string> categories;  // bars: one group per category
  std::vector<PlotSeries> series;
  double reference = -1;  // a dashed grey horizontal line at this y (< 0: none)
};

struct PlotLegendExtra {
  std::string label;   // drawn after the series' entries
  bool cross = false;  // with a black × (bars' flag), else a black tick (bars' marker)
};

// An SVG document of `panels` in `columns` columns, each panel_width × panel_height points, with
// a title and a legend on top.
std::string draw_svg_figure(const std::string& title, const std::vector<PlotPanel>& panels,
                            int columns, double panel_width, double panel_height,
                            const std::vector<PlotLegendExtra>& extras = {});

// The 95 % Wilson score interval of `successes` of `n` (as fractions).
std::pair<double, double> wilson_interval(int successes, int n);

}  // namespace di::experiments
