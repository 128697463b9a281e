#include "support/figure.hpp"

#include <cairo-svg.h>
#include <cairo.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "support/csv.hpp"
#include "support/error.hpp"

namespace footlab::support {

Color palette(std::size_t i) {
  static const Color colors[] = {{0.12, 0.47, 0.71}, {0.84, 0.15, 0.16}, {0.17, 0.63, 0.17},
                                 {1.00, 0.50, 0.05}, {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29},
                                 {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}, {0.74, 0.74, 0.13},
                                 {0.09, 0.75, 0.81}};
  return colors[i % (sizeof colors / sizeof colors[0])];
}

namespace {

enum class Format { svg, png };

Format format_of(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".svg") return Format::svg;
  if (ext == ".png") return Format::png;
  throw InputError(path.string(), "figure files end in .svg or .png");
}

// Draws with `paint` on a surface of the format of `path`, written under a temporary name and
// renamed into place.
void render_to_file(const std::filesystem::path& path, int width, int height,
                    const std::function<void(cairo_t*)>& paint) {
  const Format format = format_of(path);
  const std::filesystem::path tmp = path.string() + ".tmp-" + std::to_string(::getpid()) + path.extension().string();
  cairo_surface_t* surface = format == Format::svg
                                 ? cairo_svg_surface_create(tmp.c_str(), width, height)
                                 : cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(surface);
    throw InputError(path.string(), "cannot create figure");
  }
  cairo_t* cr = cairo_create(surface);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_status_t status = CAIRO_STATUS_SUCCESS;
  if (format == Format::png) status = cairo_surface_write_to_png(surface, tmp.c_str());
  cairo_surface_finish(surface);
  if (status == CAIRO_STATUS_SUCCESS) status = cairo_surface_status(surface);
  cairo_surface_destroy(surface);
  std::error_code ec;
  if (status != CAIRO_STATUS_SUCCESS) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path.string(), std::string("cannot write figure: ") + cairo_status_to_string(status));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(path.string(), "cannot rename figure into place: " + ec.message());
}

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_font(cairo_t* cr, double px, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, px);
}

enum class Anchor { left, centre, right };

void draw_text(cairo_t* cr, double x, double y, const std::string& text, Anchor anchor, double px,
               bool bold = false, double angle = 0) {
  set_font(cr, px, bold);
  cairo_text_extents_t ext;
  cairo_text_extents(cr, text.c_str(), &ext);
  double dx = 0;
  if (anchor == Anchor::centre) dx = -ext.x_advance / 2;
  if (anchor == Anchor::right) dx = -ext.x_advance;
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, angle);
  cairo_move_to(cr, dx, 0);
  cairo_show_text(cr, text.c_str());
  cairo_restore(cr);
}

// ---- axes -----------------------------------------------------------------------------

struct Axis {
  double lo = 0, hi = 1;
  bool log = false;
  double pixel_lo = 0, pixel_hi = 1;  // screen coordinates of lo and hi

  double value(double v) const { return log ? std::log10(v) : v; }
  double to_pixel(double v) const {
    const double a = value(lo), b = value(hi);
    return pixel_lo + (value(v) - a) / (b - a) * (pixel_hi - pixel_lo);
  }
};

// Widens [lo, hi] so that it is non-empty and, on a log axis, positive.
void normalise_range(double& lo, double& hi, bool log) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = log ? 1 : 0, hi = log ? 10 : 1;
  if (log) {
    lo = std::max(lo, std::numeric_limits<double>::min());
    hi = std::max(hi, lo);
    if (hi / lo < 1.0001) lo /= 2, hi *= 2;
    return;
  }
  if (hi - lo <= 1e-300 * std::max(1.0, std::abs(lo))) {
    const double pad = lo == 0 ? 1 : std::abs(lo) * 0.1;
    lo -= pad, hi += pad;
  }
}

std::string tick_label(double v) {
  char buf[32];
  const double a = std::abs(v);
  if (a != 0 && (a >= 1e5 || a < 1e-3))
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// Tick positions: "nice" steps on a linear axis, powers of ten on a log axis.
std::vector<double> ticks(const Axis& axis) {
  std::vector<double> out;
  if (axis.log) {
    const int first = static_cast<int>(std::floor(std::log10(axis.lo)));
    const int last = static_cast<int>(std::ceil(std::log10(axis.hi)));
    const bool few_decades = last - first <= 2;  // then label 2 and 5 times the powers of ten too
    const int stride = std::max(1, (last - first) / 8 + 1);
    for (int e = first; e <= last; e += stride)
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !few_decades) continue;
        const double t = m * std::pow(10.0, e);
        if (t >= axis.lo * (1 - 1e-9) && t <= axis.hi * (1 + 1e-9)) out.push_back(t);
      }
    if (out.size() < 2) out = {axis.lo, axis.hi};
    return out;
  }
  const double span = axis.hi - axis.lo;
  const double raw = span / 6;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) {
      step = m * magnitude;
      break;
    }
  for (double t = std::ceil(axis.lo / step) * step; t <= axis.hi + step * 1e-9; t += step)
    out.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  return out;
}

struct Frame {
  double left = 80, right = 20, top = 40, bottom = 60;
};

void draw_axes(cairo_t* cr, const Axis& x, const Axis& y, const std::string& x_label, const std::string& y_label,
               const std::string& title, int width, int height, const Frame& f, bool x_ticks = true) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, f.left, f.top, width - f.left - f.right, height - f.top - f.bottom);
  cairo_stroke(cr);
  if (x_ticks)
    for (double t : ticks(x)) {
      const double px = x.to_pixel(t);
      cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
      cairo_move_to(cr, px, f.top);
      cairo_line_to(cr, px, height - f.bottom);
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      draw_text(cr, px, height - f.bottom + 16, tick_label(t), Anchor::centre, 11);
    }
  for (double t : ticks(y)) {
    const double py = y.to_pixel(t);
    cairo_set_source_rgba(cr, 0, 0, 0, 0.12);
    cairo_move_to(cr, f.left, py);
    cairo_line_to(cr, width - f.right, py);
    cairo_stroke(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, f.left - 6, py + 4, tick_label(t), Anchor::right, 11);
  }
  draw_text(cr, (f.left + width - f.right) / 2, height - 18, x_label, Anchor::centre, 13);
  draw_text(cr, 20, (f.top + height - f.bottom) / 2, y_label, Anchor::centre, 13, false, -M_PI / 2);
  draw_text(cr, width / 2.0, 24, title, Anchor::centre, 15, true);
}

struct LegendEntry {
  std::string name;
  Color color;
  bool line = true, marker = false, dashed = false;
};

void draw_legend(cairo_t* cr, const std::vector<LegendEntry>& entries, double x_right, double y_top) {
  double widest = 0;
  set_font(cr, 11);
  for (const auto& entry : entries) {
    cairo_text_extents_t ext;
    cairo_text_extents(cr, entry.name.c_str(), &ext);
    widest = std::max(widest, ext.x_advance);
  }
  if (entries.empty()) return;
  const double w = widest + 36, h = 16.0 * entries.size() + 8;
  const double x0 = x_right - w - 8, y0 = y_top + 8;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, x0, y0, w, h);
  cairo_fill_preserve(cr);
  cairo_set_source_rgba(cr, 0, 0, 0, 0.4);
  cairo_stroke(cr);
  for (size_t i = 0; i < entries.size(); ++i) {
    const double yy = y0 + 14 + 16.0 * i;
    const LegendEntry& e = entries[i];
    set_color(cr, e.color);
    if (e.line) {
      cairo_set_line_width(cr, 2);
      const double dash[] = {5, 3};
      cairo_set_dash(cr, dash, e.dashed ? 2 : 0, 0);
      cairo_move_to(cr, x0 + 6, yy - 4);
      cairo_line_to(cr, x0 + 24, yy - 4);
      cairo_stroke(cr);
      cairo_set_dash(cr, dash, 0, 0);
    }
    if (e.marker) {
      cairo_arc(cr, x0 + 15, yy - 4, 3, 0, 2 * M_PI);
      cairo_fill(cr);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    draw_text(cr, x0 + 30, yy, e.name, Anchor::left, 11);
  }
}

}  // namespace

// ---- LinePlot -------------------------------------------------------------------------

Series& LinePlot::add(std::string name, std::vector<double> x, std::vector<double> y, Series::Style style) {
  ensure(x.size() == y.size(), "LinePlot::add: x and y differ in length");
  Series s;
  s.name = std::move(name);
  s.x = std::move(x);
  s.y = std::move(y);
  s.style = style;
  series.push_back(std::move(s));
  return series.back();
}

void LinePlot::save(const std::filesystem::path& path) const {
  const Frame f;
  Axis ax{.log = x_log}, ay{.log = y_log};
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (const auto& s : series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      const double xv = s.x[i], yv = s.y[i];
      if (!std::isfinite(xv) || !std::isfinite(yv) || (x_log && xv <= 0) || (y_log && yv <= 0)) continue;
      xlo = std::min(xlo, xv), xhi = std::max(xhi, xv), ylo = std::min(ylo, yv), yhi = std::max(yhi, yv);
    }
  if (x_range) xlo = (*x_range)[0], xhi = (*x_range)[1];
  if (y_range) ylo = (*y_range)[0], yhi = (*y_range)[1];
  normalise_range(xlo, xhi, x_log);
  normalise_range(ylo, yhi, y_log);
  // A little room around the data, so that markers on the extremes are not cut by the frame.
  auto pad = [](double& lo, double& hi, bool log, double fraction) {
    if (log) {
      const double f = std::pow(hi / lo, fraction);
      lo /= f, hi *= f;
    } else {
      const double d = (hi - lo) * fraction;
      lo -= d, hi += d;
    }
  };
  if (!x_range) pad(xlo, xhi, x_log, 0.02);
  if (!y_range) pad(ylo, yhi, y_log, 0.05);
  ax.lo = xlo, ax.hi = xhi, ax.pixel_lo = f.left, ax.pixel_hi = width - f.right;
  ay.lo = ylo, ay.hi = yhi, ay.pixel_lo = height - f.bottom, ay.pixel_hi = f.top;

  render_to_file(path, width, height, [&](cairo_t* cr) {
    draw_axes(cr, ax, ay, x_label, y_label, title, width, height, f);
    cairo_save(cr);
    cairo_rectangle(cr, f.left, f.top, width - f.left - f.right, height - f.top - f.bottom);
    cairo_clip(cr);
    std::vector<LegendEntry> legend;
    for (size_t k = 0; k < series.size(); ++k) {
      const Series& s = series[k];
      const Color c = s.color.value_or(palette(k));
      set_color(cr, c);
      cairo_set_line_width(cr, 1.8);
      const double dash[] = {6, 4};
      cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
      auto usable = [&](size_t i) {
        return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && !(x_log && s.x[i] <= 0) && !(y_log && s.y[i] <= 0);
      };
      if (s.style != Series::Style::points) {
        bool pen_down = false;
        for (size_t i = 0; i < s.x.size(); ++i) {
          if (!usable(i)) {
            pen_down = false;
            continue;
          }
          const double px = ax.to_pixel(s.x[i]), py = ay.to_pixel(s.y[i]);
          if (pen_down)
            cairo_line_to(cr, px, py);
          else
            cairo_move_to(cr, px, py);
          pen_down = true;
        }
        cairo_stroke(cr);
      }
      cairo_set_dash(cr, dash, 0, 0);
      if (s.style != Series::Style::line)
        for (size_t i = 0; i < s.x.size(); ++i) {
          if (!usable(i)) continue;
          cairo_arc(cr, ax.to_pixel(s.x[i]), ay.to_pixel(s.y[i]), 2.8, 0, 2 * M_PI);
          cairo_fill(cr);
        }
      if (!s.name.empty())
        legend.push_back({s.name, c, s.style != Series::Style::points, s.style != Series::Style::line, s.dashed});
    }
    cairo_restore(cr);
    draw_legend(cr, legend, width - f.right, f.top);
  });
}

// ---- BarChart -------------------------------------------------------------------------

void BarChart::save(const std::filesystem::path& path) const {
  Frame f;
  f.bottom = 80;
  for (const auto& g : groups)
    ensure(g.values.size() == categories.size(), [&] { return "BarChart: group '" + g.name + "' has a wrong number of values"; });
  double lo = y_log ? INFINITY : 0, hi = -INFINITY;
  for (const auto& g : groups)
    for (double v : g.values) {
      if (!std::isfinite(v) || (y_log && v <= 0)) continue;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  normalise_range(lo, hi, y_log);
  // Headroom above the tallest bar; on a log axis bars rise from the axis' bottom, so it sits
  // below the smallest value too, or a bar of the smallest value would have no height.
  if (y_log) lo /= 3, hi *= 1.5;
  else hi += (hi - lo) * 0.05;
  Axis ay{.lo = lo, .hi = hi, .log = y_log, .pixel_lo = height - f.bottom, .pixel_hi = f.top};
  Axis ax{.lo = 0, .hi = 1, .pixel_lo = f.left, .pixel_hi = width - f.right};
  render_to_file(path, width, height, [&](cairo_t* cr) {
    draw_axes(cr, ax, ay, "", y_label, title, width, height, f, /*x_ticks=*/false);
    const double slot = (width - f.left - f.right) / std::max<size_t>(1, categories.size());
    const double bar = slot * 0.8 / std::max<size_t>(1, groups.size());
    const double base = y_log ? ay.pixel_lo : ay.to_pixel(0);
    std::vector<LegendEntry> legend;
    for (size_t g = 0; g < groups.size(); ++g) {
      set_color(cr, palette(g));
      for (size_t c = 0; c < categories.size(); ++c) {
        const double v = groups[g].values[c];
        if (!std::isfinite(v) || (y_log && v <= 0)) continue;
        const double x0 = f.left + slot * c + slot * 0.1 + bar * g;
        const double top = ay.to_pixel(v);
        cairo_rectangle(cr, x0, std::min(top, base), bar, std::abs(base - top));
        cairo_fill(cr);
      }
      if (!groups[g].name.empty()) legend.push_back({groups[g].name, palette(g), false, true});
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    for (size_t c = 0; c < categories.size(); ++c)
      draw_text(cr, f.left + slot * (c + 0.5), height - f.bottom + 16, categories[c], Anchor::centre, 11);
    draw_legend(cr, legend, width - f.right, f.top);
  });
}

// ---- Scene ----------------------------------------------------------------------------

struct Scene::Item {
  enum class Kind { polygon, polyline, circle, arc, point, label } kind;
  std::vector<Point2> points;
  double radius = 0, a0 = 0, a1 = 0, font_px = 12;
  std::string text;
  Style style;
};

namespace {
std::shared_ptr<Scene::Item> make_item(Scene::Item::Kind kind, std::vector<Point2> points, Style style) {
  auto item = std::make_shared<Scene::Item>();
  item->kind = kind;
  item->points = std::move(points);
  item->style = style;
  return item;
}
}  // namespace

void Scene::polygon(std::vector<Point2> v, Style s) { items_.push_back(make_item(Item::Kind::polygon, std::move(v), s)); }
void Scene::polyline(std::vector<Point2> v, Style s) { items_.push_back(make_item(Item::Kind::polyline, std::move(v), s)); }
void Scene::circle(Point2 c, double r, Style s) {
  auto item = make_item(Item::Kind::circle, {c}, s);
  item->radius = r;
  items_.push_back(item);
}
void Scene::arc(Point2 c, double r, double a0, double a1, Style s) {
  auto item = make_item(Item::Kind::arc, {c}, s);
  item->radius = r, item->a0 = a0, item->a1 = a1;
  items_.push_back(item);
}
void Scene::box(Point2 lo, Point2 hi, Style s) { polygon({lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, s); }
void Scene::point(Point2 p, Style s) { items_.push_back(make_item(Item::Kind::point, {p}, s)); }
void Scene::label(Point2 p, std::string text, Style s, double font_px) {
  auto item = make_item(Item::Kind::label, {p}, s);
  item->text = std::move(text);
  item->font_px = font_px;
  items_.push_back(item);
}
void Scene::set_view(Point2 lo, Point2 hi) { view_ = std::array<Point2, 2>{lo, hi}; }
void Scene::add_inset(Point2 lo, Point2 hi, std::string caption) { insets_.push_back({lo, hi, std::move(caption)}); }
void Scene::set_title(std::string title) { title_ = std::move(title); }

namespace {

// World -> pixel map of a rectangular window onto a rectangle of the surface (y up).
struct ViewMap {
  Point2 lo, hi;
  double px0, py0, pw, ph;
  double scale() const { return pw / (hi.x - lo.x); }
  double x(double wx) const { return px0 + (wx - lo.x) * scale(); }
  double y(double wy) const { return py0 + ph - (wy - lo.y) * scale(); }
};

void stroke_and_fill(cairo_t* cr, const Style& s) {
  if (s.fill) {
    set_color(cr, *s.fill);
    if (s.stroke)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (s.stroke) {
    set_color(cr, *s.stroke);
    cairo_set_line_width(cr, s.line_width);
    const double dash[] = {5, 3};
    cairo_set_dash(cr, dash, s.dashed ? 2 : 0, 0);
    cairo_stroke(cr);
    cairo_set_dash(cr, dash, 0, 0);
  }
  cairo_new_path(cr);
}

void draw_items(cairo_t* cr, const std::vector<std::shared_ptr<Scene::Item>>& items, const ViewMap& m) {
  using Kind = Scene::Item::Kind;
  cairo_save(cr);
  cairo_rectangle(cr, m.px0, m.py0, m.pw, m.ph);
  cairo_clip(cr);
  for (const auto& item : items) {
    const auto& p = item->points;
    switch (item->kind) {
      case Kind::polygon:
      case Kind::polyline:
        if (p.empty()) break;
        cairo_move_to(cr, m.x(p[0].x), m.y(p[0].y));
        for (size_t i = 1; i < p.size(); ++i) cairo_line_to(cr, m.x(p[i].x), m.y(p[i].y));
        if (item->kind == Kind::polygon) cairo_close_path(cr);
        stroke_and_fill(cr, item->style);
        break;
      case Kind::circle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, m.x(p[0].x), m.y(p[0].y), item->radius * m.scale(), 0, 2 * M_PI);
        stroke_and_fill(cr, item->style);
        break;
      case Kind::arc:
        // y is flipped on screen, so a counter-clockwise world arc is a negative screen arc.
        cairo_new_sub_path(cr);
        cairo_arc_negative(cr, m.x(p[0].x), m.y(p[0].y), item->radius * m.scale(), -item->a0, -item->a1);
        stroke_and_fill(cr, Style{item->style.stroke, std::nullopt, item->style.line_width, 0, item->style.dashed});
        break;
      case Kind::point: {
        cairo_new_sub_path(cr);
        cairo_arc(cr, m.x(p[0].x), m.y(p[0].y), item->style.point_radius, 0, 2 * M_PI);
        Style s = item->style;
        if (!s.fill) s.fill = s.stroke;
        stroke_and_fill(cr, s);
        break;
      }
      case Kind::label:
        set_color(cr, item->style.stroke.value_or(Color{}));
        draw_text(cr, m.x(p[0].x) + 4, m.y(p[0].y) - 4, item->text, Anchor::left, item->font_px);
        break;
    }
  }
  cairo_restore(cr);
}

std::array<Point2, 2> bounding_box(const std::vector<std::shared_ptr<Scene::Item>>& items) {
  double xlo = INFINITY, ylo = INFINITY, xhi = -INFINITY, yhi = -INFINITY;
  auto grow = [&](double x, double y) {
    xlo = std::min(xlo, x), xhi = std::max(xhi, x), ylo = std::min(ylo, y), yhi = std::max(yhi, y);
  };
  for (const auto& item : items)
    for (const auto& p : item->points) {
      const double r = item->radius;
      grow(p.x - r, p.y - r);
      grow(p.x + r, p.y + r);
    }
  if (!std::isfinite(xlo)) return {Point2{0, 0}, Point2{1, 1}};
  const double pad = 0.04 * std::max({xhi - xlo, yhi - ylo, 1e-9});
  return {Point2{xlo - pad, ylo - pad}, Point2{xhi + pad, yhi + pad}};
}

}  // namespace

void Scene::save(const std::filesystem::path& path, int width) const {
  auto [lo, hi] = view_.value_or(bounding_box(items_));
  ensure(hi.x > lo.x && hi.y > lo.y, "Scene::save: empty view");
  const double title_px = title_.empty() ? 0 : 30;
  const double aspect = (hi.y - lo.y) / (hi.x - lo.x);
  const int height = static_cast<int>(std::clamp(width * aspect, 60.0, 8.0 * width) + title_px);
  const ViewMap main{lo, hi, 0, title_px, static_cast<double>(width), height - title_px};
  // Insets stand in a column to the right of the scene, so they hide nothing.
  const double column = insets_.empty() ? 0 : width * 0.35;
  double column_height = title_px + 8;
  for (const Inset& in : insets_)
    if (in.hi.x > in.lo.x && in.hi.y > in.lo.y) column_height += (column - 16) * (in.hi.y - in.lo.y) / (in.hi.x - in.lo.x) + 24;
  const int canvas_width = width + static_cast<int>(column);
  const int canvas_height = std::max(height, static_cast<int>(column_height));
  render_to_file(path, canvas_width, canvas_height, [&](cairo_t* cr) {
    draw_items(cr, items_, main);
    // Each inset magnifies a window, whose frame in the scene has the inset's colour.
    double next_top = title_px + 8;
    for (size_t k = 0; k < insets_.size(); ++k) {
      const Inset& in = insets_[k];
      if (!(in.hi.x > in.lo.x && in.hi.y > in.lo.y)) continue;
      const double w = column - 16;
      const double h = w * (in.hi.y - in.lo.y) / (in.hi.x - in.lo.x);
      const ViewMap inset{in.lo, in.hi, width + 8.0, next_top, w, h};
      const Color frame = palette(k + 1);
      set_color(cr, frame);
      cairo_set_line_width(cr, 1.5);
      cairo_rectangle(cr, main.x(in.lo.x), main.y(in.hi.y), (in.hi.x - in.lo.x) * main.scale(),
                      (in.hi.y - in.lo.y) * main.scale());
      cairo_stroke(cr);
      cairo_set_source_rgb(cr, 1, 1, 1);
      cairo_rectangle(cr, inset.px0, inset.py0, w, h);
      cairo_fill(cr);
      draw_items(cr, items_, inset);
      set_color(cr, frame);
      cairo_set_line_width(cr, 2);
      cairo_rectangle(cr, inset.px0, inset.py0, w, h);
      cairo_stroke(cr);
      if (!in.caption.empty()) {
        cairo_set_source_rgb(cr, 0, 0, 0);
        draw_text(cr, inset.px0 + 4, inset.py0 + h + 13, in.caption, Anchor::left, 11);
      }
      next_top += h + 24;
    }
    if (!title_.empty()) {
      cairo_set_source_rgb(cr, 0, 0, 0);
      draw_text(cr, canvas_width / 2.0, 20, title_, Anchor::centre, 15, true);
    }
  });
}

}  // namespace footlab::support
