#pragma once
// Figures drawn with Cairo; the same code writes SVG or PNG, chosen by the file extension.
// Line plots (axes, ticks, log scales, legends), bar charts, and a 2D scene drawer for
// instances and plans (polygons, circles, arcs, boxes, polylines, points, labels, a view
// window and zoomed insets). Files are written atomically.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace footlab::support {

struct Color {
  double r = 0, g = 0, b = 0, a = 1;
};
Color palette(std::size_t i);  // distinguishable colours for series 0, 1, 2, ...

// ---- line plots -------------------------------------------------------------------------

struct Series {
  enum class Style { line, points, line_points };
  std::string name;  // shown in the legend (empty: not shown)
  std::vector<double> x, y;
  Style style = Style::line_points;
  std::optional<Color> color;  // default: palette(index)
  bool dashed = false;
};

struct LinePlot {
  std::string title, x_label, y_label;
  bool x_log = false, y_log = false;
  std::vector<Series> series;
  std::optional<std::array<double, 2>> x_range, y_range;  // default: the data's
  int width = 720, height = 450;

  Series& add(std::string name, std::vector<double> x, std::vector<double> y,
              Series::Style style = Series::Style::line_points);
  void save(const std::filesystem::path& path) const;  // .svg or .png
};

// ---- bar charts -------------------------------------------------------------------------

struct BarChart {
  std::string title, y_label;
  std::vector<std::string> categories;
  struct Group {
    std::string name;
    std::vector<double> values;  // one per category
  };
  std::vector<Group> groups;
  bool y_log = false;
  int width = 720, height = 450;

  void save(const std::filesystem::path& path) const;
};

// ---- 2D scenes --------------------------------------------------------------------------

struct Point2 {
  double x = 0, y = 0;
};

struct Style {
  std::optional<Color> stroke = Color{0, 0, 0, 1};
  std::optional<Color> fill;
  double line_width = 1.0;  // in pixels
  double point_radius = 3.0;  // in pixels, for points
  bool dashed = false;
};

class Scene {
 public:
  void polygon(std::vector<Point2> vertices, Style style);
  void polyline(std::vector<Point2> vertices, Style style);
  void circle(Point2 centre, double radius, Style style);
  // Arc of the circle (centre, radius) from angle a0 to a1 (radians, counter-clockwise).
  void arc(Point2 centre, double radius, double a0, double a1, Style style);
  void box(Point2 lo, Point2 hi, Style style);
  void point(Point2 p, Style style);
  void label(Point2 p, std::string text, Style style, double font_px = 12);

  // The region of the plane shown (default: the bounding box of everything, with a margin).
  void set_view(Point2 lo, Point2 hi);
  // A magnified copy of the window [lo, hi] drawn in a corner, its source framed in the scene.
  void add_inset(Point2 lo, Point2 hi, std::string caption = "");
  void set_title(std::string title);

  // Writes the scene, `width` pixels wide (height follows the view's aspect ratio).
  void save(const std::filesystem::path& path, int width = 800) const;

  struct Item;  // defined in figure.cpp

 private:
  std::vector<std::shared_ptr<Item>> items_;
  std::optional<std::array<Point2, 2>> view_;
  struct Inset {
    Point2 lo, hi;
    std::string caption;
  };
  std::vector<Inset> insets_;
  std::string title_;
};

}  // namespace footlab::support
