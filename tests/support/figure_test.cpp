#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "support/error.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"

namespace fs = std::filesystem;
using namespace footlab::support;

namespace {
fs::path temp(const std::string& name) { return fs::temp_directory_path() / ("footlab-fig-" + std::to_string(::getpid()) + name); }
}  // namespace

TEST(Figure, LinePlotWritesSvgAndPngFromTheSameCode) {
  LinePlot plot;
  plot.title = "margin vs points";
  plot.x_log = plot.y_log = true;
  plot.add("ours", {1e3, 1e4, 1e5}, {0.5, 0.3, 0.16});
  plot.add("with a non-positive value skipped", {1e3, 1e4}, {0.0, 0.2}).dashed = true;
  for (const char* ext : {".svg", ".png"}) {
    const fs::path p = temp(std::string("plot") + ext);
    plot.save(p);
    const std::string bytes = read_file(p);
    if (std::string(ext) == ".svg") {
      EXPECT_NE(bytes.find("<svg"), std::string::npos);
    } else {
      EXPECT_EQ(bytes.substr(1, 3), "PNG");
    }
    fs::remove(p);
  }
  EXPECT_THROW(plot.save(temp("plot.pdf")), footlab::InputError);
}

TEST(Figure, SceneWithInsetAndBarChart) {
  Scene scene;
  scene.polygon({{0, 0}, {4, 0}, {4, 1}, {0, 1}}, Style{Color{0, 0, 0}, Color{0.8, 0.8, 0.8}});
  scene.circle({2, 3}, 0.5, Style{});
  scene.arc({2, 3}, 1.0, 0, M_PI / 2, Style{});
  scene.polyline({{0, 2}, {1, 3}, {2, 2}}, Style{Color{1, 0, 0}, std::nullopt});
  scene.point({3, 3}, Style{});
  scene.label({3, 3}, "G", Style{});
  scene.add_inset({1.5, 2.5}, {2.5, 3.5}, "zoom");
  scene.set_title("scene");
  const fs::path p = temp("scene.png");
  scene.save(p, 400);
  EXPECT_GT(fs::file_size(p), 100u);
  fs::remove(p);

  BarChart bars;
  bars.categories = {"a", "b"};
  bars.groups = {{"g1", {1, 2}}, {"g2", {3, 4}}};
  bars.save(temp("bars.svg"));
  EXPECT_TRUE(fs::exists(temp("bars.svg")));
  fs::remove(temp("bars.svg"));
  bars.groups.push_back({"wrong", {1}});
  EXPECT_THROW(bars.save(temp("bars2.svg")), footlab::InternalError);
  EXPECT_FALSE(fs::exists(temp("bars2.svg")));
}
