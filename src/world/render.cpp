#include "world/render.h"

#include <cairo.h>
#include <fmt/format.h>
#include <fontconfig/fontconfig.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "core/error.h"
#include "core/files.h"

namespace di::world {

namespace {

struct Rgb {
  double r, g, b;
};

enum class View { Top, Side };

// Region of the world drawn in each view.
struct Frame2 {
  double x0, x1, v0, v1;  // world x range and y (top) or z (side) range
};

struct Polygon {
  std::vector<Eigen::Vector2d> points;
  double depth;  // drawn far to near
  Rgb fill;
  double alpha;
  std::string label;
};

std::vector<Eigen::Vector3d> shape_points(const Shape& s, const Pose& pose) {
  std::vector<Eigen::Vector3d> pts;
  if (s.kind == Shape::Kind::Box) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d c((i & 1 ? 0.5 : -0.5) * s.size.x(), (i & 2 ? 0.5 : -0.5) * s.size.y(),
                              (i & 4 ? 0.5 : -0.5) * s.size.z());
      pts.push_back(pose * c);
    }
    return pts;
  }
  constexpr int kSteps = 16;
  for (int k = 0; k < kSteps; ++k) {
    const double a = 2 * std::numbers::pi * k / kSteps;
    const double r = s.size.x();
    if (s.kind == Shape::Kind::Cylinder) {
      for (double z : {-s.size.z() / 2, s.size.z() / 2}) {
        pts.push_back(pose * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z));
      }
    } else {
      for (int e = -2; e <= 2; ++e) {
        const double el = e * std::numbers::pi / 6;
        pts.push_back(pose * Eigen::Vector3d(r * std::cos(a) * std::cos(el),
                                             r * std::sin(a) * std::cos(el), r * std::sin(el)));
      }
    }
  }
  return pts;
}

std::vector<Eigen::Vector2d> convex_hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const auto& a, const auto& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) {
    return p;
  }
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) {
      --k;
    }
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) {
      --k;
    }
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

Polygon project(const Shape& s, const Pose& pose, View view, Rgb fill, double alpha,
                std::string label = {}) {
  Polygon poly;
  const auto pts = shape_points(s, pose);
  std::vector<Eigen::Vector2d> flat;
  double depth = 0;
  for (const auto& p : pts) {
    flat.emplace_back(p.x(), view == View::Top ? p.y() : p.z());
    depth += view == View::Top ? p.z() : -p.y();
  }
  poly.points = convex_hull(flat);
  poly.depth = depth / static_cast<double>(pts.size());
  poly.fill = fill;
  poly.alpha = alpha;
  poly.label = std::move(label);
  return poly;
}

Rgb body_color(const Body& b) {
  const std::size_t h = std::hash<std::string>{}(b.name);
  const double hue = static_cast<double>(h % 360) / 360.0;
  auto channel = [&](double shift) {
    return 0.35 + 0.5 * (0.5 + 0.5 * std::cos(2 * std::numbers::pi * (hue + shift)));
  };
  Rgb c{channel(0.0), channel(1.0 / 3), channel(2.0 / 3)};
  // Visible traces of what skills did: heat reddens, dirt darkens, paint saturates blue.
  if (auto it = b.properties.find("temperature"); it != b.properties.end() && it->second > 40) {
    c = {0.9, 0.25, 0.15};
  }
  if (auto it = b.properties.find("dirt"); it != b.properties.end() && it->second > 0) {
    const double d = std::clamp(it->second, 0.0, 1.0);
    c = {c.r * (1 - 0.5 * d) + 0.35 * d * 0.5, c.g * (1 - 0.5 * d) + 0.2 * d * 0.5,
         c.b * (1 - 0.6 * d)};
  }
  return c;
}

Rgb fixture_color(Fixture::Kind k) {
  switch (k) {
    case Fixture::Kind::Sink:
      return {0.55, 0.75, 0.9};
    case Fixture::Kind::Stove:
      return {0.3, 0.3, 0.3};
    case Fixture::Kind::Bin:
      return {0.45, 0.55, 0.4};
    case Fixture::Kind::Plate:
      return {0.95, 0.95, 0.92};
    case Fixture::Kind::Tray:
      return {0.7, 0.6, 0.45};
    case Fixture::Kind::PenHolder:
      return {0.5, 0.4, 0.6};
    case Fixture::Kind::Peg:
      return {0.6, 0.45, 0.3};
    case Fixture::Kind::Zone:
      return {0.85, 0.85, 0.6};
  }
  return {0.5, 0.5, 0.5};
}

std::vector<Polygon> scene_polygons(const Scene& s, const Robot& robot, View view) {
  std::vector<Polygon> polys;
  {
    Pose t = s.table.pose;
    t.translation() -= t.linear().col(2) * (s.table.extents.z() / 2);
    polys.push_back(
        project(Shape::box(s.table.extents.x(), s.table.extents.y(), s.table.extents.z()), t, view,
                {0.82, 0.72, 0.56}, 1.0));
    polys.back().depth = -1e9;
  }
  for (const Fixture& f : s.fixtures) {
    auto geometry = fixture_geometry(f);
    if (geometry.empty()) {
      // A zone: its footprint, a hair above the table.
      geometry.push_back({Shape::box(f.extents.x(), f.extents.y(), 0.002), make_pose(0, 0, 0.001)});
    }
    bool first = true;
    for (const PlacedShape& ps : geometry) {
      polys.push_back(project(ps.shape, f.pose * ps.origin, view, fixture_color(f.kind), 0.85,
                              first ? f.name : std::string()));
      first = false;
    }
  }
  for (const Body& b : s.bodies) {
    polys.push_back(project(b.shape(), b.pose, view, body_color(b), 1.0, b.name));
  }
  std::vector<Pose> frames;
  robot.link_frames(s.robot.joints, s.robot.gripper, frames);
  for (const RobotLink& l : robot.links()) {
    for (const PlacedShape& ps : l.geometry) {
      polys.push_back(project(ps.shape,
                              s.robot.base * frames[static_cast<std::size_t>(l.frame)] * ps.origin,
                              view, {0.55, 0.57, 0.62}, 0.8));
    }
  }
  std::stable_sort(polys.begin(), polys.end(),
                   [](const Polygon& a, const Polygon& b) { return a.depth < b.depth; });
  return polys;
}

struct Layout {
  Frame2 top, side;
  int width, top_height, side_height, title_height;
};

Layout layout(const Scene& s, const RenderOptions& o) {
  Layout l;
  const Eigen::Vector3d c = s.table.pose.translation();
  const Eigen::Vector3d e = s.table.extents;
  const double x0 = std::min(c.x() - e.x() / 2, s.robot.base.translation().x() - 0.3) - 0.05;
  const double x1 = std::max(c.x() + e.x() / 2, s.robot.base.translation().x() + 0.9) + 0.05;
  l.top = {x0, x1, c.y() - e.y() / 2 - 0.05, c.y() + e.y() / 2 + 0.05};
  l.side = {x0, x1, c.z() - e.z() - 0.05, c.z() + 1.25};
  l.width = o.panel_width;
  const double scale = o.panel_width / (x1 - x0);
  l.top_height = static_cast<int>(std::ceil((l.top.v1 - l.top.v0) * scale));
  l.side_height = static_cast<int>(std::ceil((l.side.v1 - l.side.v0) * scale));
  l.title_height = o.title.empty() ? 0 : 22;
  return l;
}

void draw_view(cairo_t* cr, const std::vector<Polygon>& polys, const Frame2& f, double ox,
               double oy, int width, int height, bool labels, const char* caption) {
  const double scale = width / (f.x1 - f.x0);
  auto to_px = [&](const Eigen::Vector2d& p) {
    return Eigen::Vector2d(ox + (p.x() - f.x0) * scale, oy + height - (p.y() - f.v0) * scale);
  };
  cairo_save(cr);
  cairo_rectangle(cr, ox, oy, width, height);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, 0.97, 0.97, 0.98);
  cairo_paint(cr);
  for (const Polygon& p : polys) {
    if (p.points.empty()) {
      continue;
    }
    const Eigen::Vector2d a = to_px(p.points[0]);
    cairo_move_to(cr, a.x(), a.y());
    for (std::size_t i = 1; i < p.points.size(); ++i) {
      const Eigen::Vector2d b = to_px(p.points[i]);
      cairo_line_to(cr, b.x(), b.y());
    }
    cairo_close_path(cr);
    cairo_set_source_rgba(cr, p.fill.r, p.fill.g, p.fill.b, p.alpha);
    cairo_fill_preserve(cr);
    cairo_set_source_rgba(cr, 0.15, 0.15, 0.15, 0.6);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
  }
  if (labels) {
    cairo_set_font_size(cr, 10);
    for (const Polygon& p : polys) {
      if (p.label.empty() || p.points.empty()) {
        continue;
      }
      Eigen::Vector2d c = Eigen::Vector2d::Zero();
      double top = -1e9;
      for (const auto& q : p.points) {
        c += q;
        top = std::max(top, q.y());
      }
      c /= static_cast<double>(p.points.size());
      const Eigen::Vector2d px = to_px(Eigen::Vector2d(c.x(), top));
      cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
      cairo_move_to(cr, px.x() - 3.0 * static_cast<double>(p.label.size()), px.y() - 3);
      cairo_show_text(cr, p.label.c_str());
    }
  }
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_font_size(cr, 11);
  cairo_move_to(cr, ox + 4, oy + 13);
  cairo_show_text(cr, caption);
  cairo_restore(cr);
}

cairo_status_t append_png(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void render(std::span<const Scene> frames, const Robot& robot, const std::string& path,
            const RenderOptions& o) {
  if (frames.empty()) {
    throw InputError(SourceLocation{path, 0, 0}, "nothing to draw (no frames)");
  }
  const Layout l = layout(frames[0], o);
  const int gap = 6;
  const int width = static_cast<int>(frames.size()) * (l.width + gap) + gap;
  const int height = l.title_height + l.top_height + l.side_height + 3 * gap;
  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  if (!o.title.empty()) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 14);
    cairo_move_to(cr, gap, 16);
    cairo_show_text(cr, o.title.c_str());
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const double ox = gap + static_cast<double>(i) * (l.width + gap);
    const std::string top = frames.size() > 1 ? fmt::format("top, frame {}", i) : "top view";
    const std::string side = frames.size() > 1 ? fmt::format("side, frame {}", i) : "side view";
    draw_view(cr, scene_polygons(frames[i], robot, View::Top), l.top, ox, l.title_height + gap,
              l.width, l.top_height, o.labels, top.c_str());
    draw_view(cr, scene_polygons(frames[i], robot, View::Side), l.side, ox,
              l.title_height + 2 * gap + l.top_height, l.width, l.side_height, o.labels,
              side.c_str());
  }
  cairo_destroy(cr);
  std::string png;
  const cairo_status_t status = cairo_surface_write_to_png_stream(surface, &append_png, &png);
  cairo_surface_destroy(surface);
  release_text_caches();
  if (status != CAIRO_STATUS_SUCCESS) {
    throw InputError(
        fmt::format("{}: cannot encode PNG: {}", path, cairo_status_to_string(status)));
  }
  write_file_atomically(path, png);
}

}  // namespace

void render_scene_png(const Scene& scene, const Robot& robot, const std::string& path,
                      const RenderOptions& options) {
  render(std::span<const Scene>(&scene, 1), robot, path, options);
}

void render_strip_png(std::span<const Scene> frames, const Robot& robot, const std::string& path,
                      const RenderOptions& options) {
  render(frames, robot, path, options);
}

void release_text_caches() {
  cairo_debug_reset_static_data();
  FcFini();
}

}  // namespace di::world
