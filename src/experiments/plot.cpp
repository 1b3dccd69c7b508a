#include "experiments/plot.h"

#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>

#include "world/render.h"

namespace di::experiments {

namespace {

struct Rgb {
  double r, g, b;
};
// Colour-blind-safe (Okabe–Ito).
constexpr Rgb kPalette[] = {{0.00, 0.45, 0.70}, {0.90, 0.62, 0.00}, {0.00, 0.62, 0.45},
                            {0.80, 0.47, 0.65}, {0.84, 0.37, 0.00}, {0.34, 0.71, 0.91},
                            {0.60, 0.60, 0.60}, {0.94, 0.89, 0.26}, {0.10, 0.10, 0.10}};

void set_color(cairo_t* cr, int index) {
  const Rgb c = kPalette[static_cast<std::size_t>(index) % std::size(kPalette)];
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

cairo_status_t append(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void text(cairo_t* cr, double x, double y, const std::string& s, double size, double align = 0,
          bool vertical = false) {
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_save(cr);
  cairo_move_to(cr, x, y);
  if (vertical)
    cairo_rotate(cr, -M_PI / 2);
  cairo_rel_move_to(cr, -align * e.x_advance, 0);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

std::string tick_label(double v) {
  if (std::abs(v) >= 1000)
    return fmt::format("{:.0f}", v);
  if (std::abs(v - std::round(v)) < 1e-9)
    return fmt::format("{:.0f}", v);
  return fmt::format("{:.1f}", v);
}

struct Frame {
  double left, top, width, height;
  const PlotPanel* panel;
  double ymap(double y) const {
    const PlotPanel& p = *panel;
    double t;
    if (p.log_y) {
      const double lo = std::log10(std::max(p.y_min, 1e-9));
      t = (std::log10(std::max(y, p.y_min)) - lo) / (std::log10(p.y_max) - lo);
    } else {
      t = (y - p.y_min) / (p.y_max - p.y_min);
    }
    // 3 % of headroom at either end, so that points at the limits stay clear of the frame.
    return top + height * (0.03 + 0.94 * (1 - std::clamp(t, 0.0, 1.0)));
  }
  double xmap(double x) const {
    const PlotPanel& p = *panel;
    return left + width * (x - p.x_min) / (p.x_max - p.x_min);
  }
};

void draw_axes(cairo_t* cr, const Frame& f) {
  const PlotPanel& p = *f.panel;
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, f.left + f.width / 2, f.top - 8, p.title, 12, 0.5);
  // y ticks: decades on a log axis, five steps on a linear one
  std::vector<double> yticks;
  if (p.log_y) {
    for (double v = std::pow(10, std::floor(std::log10(std::max(p.y_min, 1e-9)))); v <= p.y_max;
         v *= 10)
      if (v >= p.y_min)
        yticks.push_back(v);
  } else {
    // A round step (1, 2, 2.5 or 5 times a power of ten) giving about four intervals.
    const double raw = (p.y_max - p.y_min) / 4;
    const double decade = std::pow(10, std::floor(std::log10(raw)));
    double step = decade;
    for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
      if (m * decade <= raw * 1.25)
        step = m * decade;
    for (double v = std::ceil(p.y_min / step) * step; v <= p.y_max + 1e-9; v += step)
      yticks.push_back(v);
  }
  cairo_set_line_width(cr, 0.5);
  for (const double v : yticks) {
    const double y = f.ymap(v);
    cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
    cairo_move_to(cr, f.left, y);
    cairo_line_to(cr, f.left + f.width, y);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    text(cr, f.left - 4, y + 3, tick_label(v), 9, 1);
  }
  if (p.categories.empty()) {
    for (const double v : p.x_ticks) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      text(cr, f.xmap(v), f.top + f.height + 12, tick_label(v), 9, 0.5);
    }
  } else {
    const double w = f.width / static_cast<double>(p.categories.size());
    for (std::size_t i = 0; i < p.categories.size(); ++i) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_save(cr);
      cairo_move_to(cr, f.left + w * (static_cast<double>(i) + 0.6), f.top + f.height + 6);
      cairo_rotate(cr, M_PI / 5);
      cairo_set_font_size(cr, 9);
      cairo_show_text(cr, p.categories[i].c_str());
      cairo_restore(cr);
    }
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, f.left, f.top, f.width, f.height);
  cairo_stroke(cr);
  if (!p.x_label.empty())
    text(cr, f.left + f.width / 2, f.top + f.height + (p.categories.empty() ? 26 : 62), p.x_label,
         10, 0.5);
  if (!p.y_label.empty())
    text(cr, f.left - 34, f.top + f.height / 2, p.y_label, 10, 0.5, true);
  if (p.reference >= 0) {
    const double y = f.ymap(p.reference);
    const double dash[] = {4, 3};
    cairo_set_dash(cr, dash, 2, 0);
    cairo_set_source_rgb(cr, 0.45, 0.45, 0.45);
    cairo_move_to(cr, f.left, y);
    cairo_line_to(cr, f.left + f.width, y);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
  }
}

void error_bar(cairo_t* cr, double x, double y0, double y1) {
  cairo_set_line_width(cr, 1);
  cairo_move_to(cr, x, y0);
  cairo_line_to(cr, x, y1);
  cairo_move_to(cr, x - 3, y0);
  cairo_line_to(cr, x + 3, y0);
  cairo_move_to(cr, x - 3, y1);
  cairo_line_to(cr, x + 3, y1);
  cairo_stroke(cr);
}

void draw_lines(cairo_t* cr, const Frame& f) {
  // Series side by side around each x (a tenth of a unit apart), so equal values stay visible.
  const double count = static_cast<double>(f.panel->series.size());
  for (std::size_t k = 0; k < f.panel->series.size(); ++k) {
    const PlotSeries& s = f.panel->series[k];
    const double dodge = (static_cast<double>(k) - (count - 1) / 2) * 0.1;
    set_color(cr, s.color);
    cairo_set_line_width(cr, 1.8);
    if (s.dashed) {
      const double dash[] = {5, 3};
      cairo_set_dash(cr, dash, 2, 0);
    }
    bool started = false;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isnan(s.y[i])) {
        started = false;
        continue;
      }
      if (started)
        cairo_line_to(cr, f.xmap(s.x[i] + dodge), f.ymap(s.y[i]));
      else
        cairo_move_to(cr, f.xmap(s.x[i] + dodge), f.ymap(s.y[i]));
      started = true;
    }
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (std::isnan(s.y[i]))
        continue;
      const double x = f.xmap(s.x[i] + dodge);
      if (!s.lo.empty())
        error_bar(cr, x, f.ymap(s.lo[i]), f.ymap(s.hi[i]));
      cairo_arc(cr, x, f.ymap(s.y[i]), s.dashed ? 2 : 3, 0, 2 * M_PI);
      cairo_fill(cr);
    }
  }
}

void draw_bars(cairo_t* cr, const Frame& f) {
  const PlotPanel& p = *f.panel;
  const double group = f.width / static_cast<double>(p.categories.size());
  const double bar = group * 0.8 / static_cast<double>(std::max<std::size_t>(1, p.series.size()));
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const PlotSeries& s = p.series[k];
    for (std::size_t i = 0; i < s.y.size() && i < p.categories.size(); ++i) {
      if (std::isnan(s.y[i]))
        continue;
      const double x =
          f.left + group * (static_cast<double>(i) + 0.1) + bar * static_cast<double>(k);
      const double y = f.ymap(s.y[i]);
      set_color(cr, s.color);
      cairo_rectangle(cr, x, y, bar * 0.92, f.top + f.height - y);
      cairo_fill(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      if (!s.lo.empty() && !std::isnan(s.lo[i]))
        error_bar(cr, x + bar * 0.46, f.ymap(s.lo[i]), f.ymap(s.hi[i]));
      if (i < s.flagged.size() && s.flagged[i]) {
        const double cx = x + bar * 0.46, cy = std::min(y, f.top + f.height) - 6;
        cairo_set_line_width(cr, 1.5);
        cairo_move_to(cr, cx - 3.5, cy - 3.5);
        cairo_line_to(cr, cx + 3.5, cy + 3.5);
        cairo_move_to(cr, cx - 3.5, cy + 3.5);
        cairo_line_to(cr, cx + 3.5, cy - 3.5);
        cairo_stroke(cr);
      }
      if (!s.marker.empty() && !std::isnan(s.marker[i])) {
        cairo_set_line_width(cr, 2);
        const double m = f.ymap(s.marker[i]);
        cairo_move_to(cr, x, m);
        cairo_line_to(cr, x + bar * 0.92, m);
        cairo_stroke(cr);
      }
    }
  }
}

}  // namespace

std::pair<double, double> wilson_interval(int successes, int n) {
  if (n <= 0)
    return {0, 1};
  const double z = 1.96, p = static_cast<double>(successes) / n, nn = n;
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string draw_svg_figure(const std::string& title, const std::vector<PlotPanel>& panels,
                            int columns, double panel_width, double panel_height,
                            const std::vector<PlotLegendExtra>& extras) {
  columns = std::max(
      1, std::min<int>(columns, static_cast<int>(std::max<std::size_t>(1, panels.size()))));
  const int rows = static_cast<int>((panels.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  const double margin_left = 56, margin_top = 62, gap_x = 60;
  const bool bars = !panels.empty() && !panels.front().categories.empty();
  const double gap_y = bars ? 96 : 60;
  const double width = std::max(640.0, margin_left + columns * (panel_width + gap_x));
  const double height = margin_top + std::max(1, rows) * (panel_height + gap_y);
  std::string svg;
  cairo_surface_t* surface = cairo_svg_surface_create_for_stream(append, &svg, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_source_rgb(cr, 0, 0, 0);
  text(cr, 12, 20, title, 14);
  // The legend: one entry per distinct label, in order of appearance.
  double lx = 12;
  std::set<std::string> seen;
  for (const PlotPanel& p : panels) {
    for (const PlotSeries& s : p.series) {
      if (!seen.insert(s.label).second)
        continue;
      set_color(cr, s.color);
      if (bars) {
        cairo_rectangle(cr, lx, 32, 14, 10);
        cairo_fill(cr);
      } else {
        cairo_set_line_width(cr, 2);
        if (s.dashed) {
          const double dash[] = {5, 3};
          cairo_set_dash(cr, dash, 2, 0);
        }
        cairo_move_to(cr, lx, 37);
        cairo_line_to(cr, lx + 18, 37);
        cairo_stroke(cr);
        cairo_set_dash(cr, nullptr, 0, 0);
      }
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_font_size(cr, 10);
      cairo_text_extents_t e;
      cairo_text_extents(cr, s.label.c_str(), &e);
      text(cr, lx + 22, 41, s.label, 10);
      lx += 22 + e.x_advance + 16;
    }
  }
  for (const PlotLegendExtra& extra : extras) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    if (extra.cross) {
      cairo_set_line_width(cr, 1.5);
      cairo_move_to(cr, lx + 3.5, 33.5);
      cairo_line_to(cr, lx + 10.5, 40.5);
      cairo_move_to(cr, lx + 3.5, 40.5);
      cairo_line_to(cr, lx + 10.5, 33.5);
    } else {
      cairo_set_line_width(cr, 2);
      cairo_move_to(cr, lx, 37);
      cairo_line_to(cr, lx + 14, 37);
    }
    cairo_stroke(cr);
    text(cr, lx + 18, 41, extra.label, 10);
    cairo_text_extents_t e;
    cairo_text_extents(cr, extra.label.c_str(), &e);
    lx += 18 + e.x_advance + 16;
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const int col = static_cast<int>(i) % columns, row = static_cast<int>(i) / columns;
    const Frame f{margin_left + col * (panel_width + gap_x),
                  margin_top + 14 + row * (panel_height + gap_y), panel_width, panel_height,
                  &panels[i]};
    draw_axes(cr, f);
    if (panels[i].categories.empty())
      draw_lines(cr, f);
    else
      draw_bars(cr, f);
  }
  cairo_destroy(cr);
  cairo_surface_finish(surface);
  cairo_surface_destroy(surface);
  world::release_text_caches();
  return svg;
}

}  // namespace di::experiments
