#include "planners/approx/render.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"

namespace footlab::planners::approx {

std::vector<Box> leaf_boxes(const ApproximationData& data) {
  std::vector<Box> out(data.leaf_count());
  std::vector<Box> node_box(data.nodes.size());
  node_box[0] = data.box;
  for (std::size_t i = 0; i < data.nodes.size(); ++i) {
    const FlatNode& n = data.nodes[i];
    if (n.dim < 0) {
      out[static_cast<std::size_t>(n.child)] = node_box[i];
    } else {
      node_box[n.child] = node_box[i].left_half(static_cast<std::size_t>(n.dim));
      node_box[n.child + 1] = node_box[i].right_half(static_cast<std::size_t>(n.dim));
    }
  }
  return out;
}

namespace {

using Vec3 = std::array<double, 3>;

Vec3 lerp_zero(const Vec3& a, double fa, const Vec3& b, double fb) {
  const double t = fa / (fa - fb);
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}

}  // namespace

Mesh zero_level_mesh(const CompiledApproximation& f, int resolution) {
  if (f.dimension() != 3) throw InputError("render", "a mesh needs a 3-dimensional approximation");
  if (resolution < 2 || resolution > 1024) throw InputError("--resolution", "must lie in 2..1024");
  const Box& box = f.data().box;
  const int R = resolution, V = R + 1;
  auto vid = [V](int i, int j, int k) { return (static_cast<long>(i) * V + j) * V + k; };
  std::vector<Vec3> grid(static_cast<std::size_t>(V) * V * V);
  std::vector<double> value(grid.size());
  for (int i = 0; i < V; ++i)
    for (int j = 0; j < V; ++j)
      for (int k = 0; k < V; ++k) {
        const long id = vid(i, j, k);
        grid[id] = {box.lo[0] + box.width(0) * i / R, box.lo[1] + box.width(1) * j / R, box.lo[2] + box.width(2) * k / R};
        double v = f.evaluate(grid[id].data());
        if (v == 0) v = -1e-300;  // the zero level separates f > 0 from f <= 0
        value[id] = v;
      }
  Mesh mesh;
  std::map<std::pair<long, long>, int> edge_vertex;
  auto vertex_on = [&](long a, long b) {
    const auto key = std::minmax(a, b);
    auto it = edge_vertex.find(key);
    if (it != edge_vertex.end()) return it->second;
    mesh.vertices.push_back(lerp_zero(grid[a], value[a], grid[b], value[b]));
    const int index = static_cast<int>(mesh.vertices.size()) - 1;
    edge_vertex.emplace(key, index);
    return index;
  };
  // The six tetrahedra of a cube around its diagonal 0-7 (corner bits: i, j, k).
  static constexpr int tets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < R; ++j)
      for (int k = 0; k < R; ++k) {
        long corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = vid(i + ((c >> 2) & 1), j + ((c >> 1) & 1), k + (c & 1));
        for (const auto& t : tets) {
          std::vector<long> in, out;
          for (int c : t) (value[corner[c]] > 0 ? in : out).push_back(corner[c]);
          if (in.empty() || out.empty()) continue;
          if (in.size() == 1 || out.size() == 1) {
            const std::vector<long>& lone = in.size() == 1 ? in : out;
            const std::vector<long>& rest = in.size() == 1 ? out : in;
            mesh.triangles.push_back({vertex_on(lone[0], rest[0]), vertex_on(lone[0], rest[1]), vertex_on(lone[0], rest[2])});
          } else {  // two and two: a quadrilateral
            const int a = vertex_on(in[0], out[0]), b = vertex_on(in[0], out[1]);
            const int c = vertex_on(in[1], out[1]), d = vertex_on(in[1], out[0]);
            mesh.triangles.push_back({a, b, c});
            mesh.triangles.push_back({a, c, d});
          }
        }
      }
  return mesh;
}

void write_obj(const Mesh& mesh, const std::filesystem::path& path) {
  std::ostringstream s;
  s << "# zero-level surface of a footlab approximation: " << mesh.vertices.size() << " vertices, "
    << mesh.triangles.size() << " triangles\n";
  for (const auto& v : mesh.vertices)
    s << "v " << support::format_number(v[0]) << " " << support::format_number(v[1]) << " "
      << support::format_number(v[2]) << "\n";
  for (const auto& t : mesh.triangles) s << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  support::write_file_atomic(path, s.str());
}

void render_2d(const CompiledApproximation& f, const std::filesystem::path& figure, int resolution) {
  const ApproximationData& d = f.data();
  if (f.dimension() != 2) throw InputError("render", "a 2D picture needs a 2-dimensional approximation");
  support::Scene scene;
  support::Style box_style;
  box_style.stroke = support::Color{0.55, 0.55, 0.55, 1};
  box_style.line_width = 0.5;
  for (const Box& b : leaf_boxes(d)) scene.box({b.lo[0], b.lo[1]}, {b.hi[0], b.hi[1]}, box_style);
  const std::size_t n = d.sample_count(), cap = 5000, stride = (n + cap - 1) / cap;
  for (std::size_t s = 0; s < n; s += std::max<std::size_t>(stride, 1)) {
    support::Style st;
    st.stroke.reset();
    st.fill = d.sample_values[s] > 0 ? support::Color{0.1, 0.6, 0.2, 0.8} : support::Color{0.8, 0.15, 0.1, 0.8};
    st.point_radius = 1.2;
    scene.point({d.sample_points[2 * s], d.sample_points[2 * s + 1]}, st);
  }
  // The zero level by marching squares on the grid (positive: f > 0).
  const int R = resolution;
  const Box& B = d.box;
  auto at = [&](int i, int j) {
    // Room for 4 coordinates: the evaluator is inlined for every dimension up to 4.
    const double x[4] = {B.lo[0] + B.width(0) * i / R, B.lo[1] + B.width(1) * j / R, 0, 0};
    return std::array<double, 3>{x[0], x[1], f.evaluate(x)};
  };
  std::vector<std::array<double, 3>> row0(R + 1), row1(R + 1);
  for (int i = 0; i <= R; ++i) row0[i] = at(i, 0);
  support::Style level;
  level.stroke = support::Color{0.05, 0.2, 0.8, 1};
  level.line_width = 1.6;
  for (int j = 0; j < R; ++j) {
    for (int i = 0; i <= R; ++i) row1[i] = at(i, j + 1);
    for (int i = 0; i < R; ++i) {
      const std::array<double, 3> c[4] = {row0[i], row0[i + 1], row1[i + 1], row1[i]};
      std::vector<support::Point2> cut;
      for (int e = 0; e < 4; ++e) {
        const auto& a = c[e];
        const auto& b = c[(e + 1) % 4];
        if ((a[2] > 0) != (b[2] > 0)) {
          const double fa = a[2] > 0 ? a[2] : std::min(a[2], -1e-300), fb = b[2] > 0 ? b[2] : std::min(b[2], -1e-300);
          const double t = fa / (fa - fb);
          cut.push_back({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])});
        }
      }
      for (std::size_t k = 0; k + 1 < cut.size(); k += 2) scene.polyline({cut[k], cut[k + 1]}, level);
    }
    std::swap(row0, row1);
  }
  scene.set_view({B.lo[0], B.lo[1]}, {B.hi[0], B.hi[1]});
  scene.set_title(std::to_string(d.leaf_count()) + " leaf-boxes, " + std::to_string(n) + " samples" +
                  (stride > 1 ? " (every " + std::to_string(stride) + "th drawn)" : "") + ", zero level in blue");
  scene.save(figure);
}

void render_3d_picture(const Mesh& mesh, const Box& box, const std::filesystem::path& figure) {
  // Orthographic view: turn 35 degrees about z, then tilt 25 degrees; painter's algorithm.
  const double yaw = 35 * std::numbers::pi / 180, pitch = 25 * std::numbers::pi / 180;
  auto view = [&](const Vec3& p) {
    const double x = std::cos(yaw) * p[0] - std::sin(yaw) * p[1];
    const double y = std::sin(yaw) * p[0] + std::cos(yaw) * p[1];
    const double up = std::cos(pitch) * p[2] - std::sin(pitch) * y;
    const double depth = std::sin(pitch) * p[2] + std::cos(pitch) * y;
    return Vec3{x, up, depth};
  };
  std::vector<std::pair<double, std::size_t>> order;
  std::vector<std::array<Vec3, 3>> projected(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int c = 0; c < 3; ++c) projected[t][c] = view(mesh.vertices[mesh.triangles[t][c]]);
    order.push_back({-(projected[t][0][2] + projected[t][1][2] + projected[t][2][2]), t});
  }
  std::sort(order.begin(), order.end());  // farthest (largest depth) first
  support::Scene scene;
  support::Style edge;
  edge.stroke = support::Color{0.6, 0.6, 0.6, 1};
  edge.line_width = 0.6;
  auto box_edges = [&]() {
    for (int a = 0; a < 8; ++a)
      for (int bit = 0; bit < 3; ++bit) {
        if (a & (1 << bit)) continue;
        const int b = a | (1 << bit);
        auto corner = [&](int c) {
          return Vec3{c & 1 ? box.hi[0] : box.lo[0], c & 2 ? box.hi[1] : box.lo[1], c & 4 ? box.hi[2] : box.lo[2]};
        };
        const Vec3 p = view(corner(a)), q = view(corner(b));
        scene.polyline({{p[0], p[1]}, {q[0], q[1]}}, edge);
      }
  };
  box_edges();
  const Vec3 light{0.3, 0.5, -0.81};
  for (const auto& [key, t] : order) {
    const auto& P = projected[t];
    const Vec3 u{P[1][0] - P[0][0], P[1][1] - P[0][1], P[1][2] - P[0][2]};
    const Vec3 v{P[2][0] - P[0][0], P[2][1] - P[0][1], P[2][2] - P[0][2]};
    Vec3 nrm{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    if (len == 0) continue;
    const double shade = 0.25 + 0.75 * std::abs(nrm[0] * light[0] + nrm[1] * light[1] + nrm[2] * light[2]) / len;
    support::Style st;
    const support::Color c{0.25 * shade, 0.5 * shade, 0.9 * shade, 1};
    st.fill = c;
    st.stroke.reset();  // no outline: halves the size of an SVG picture
    scene.polygon({{P[0][0], P[0][1]}, {P[1][0], P[1][1]}, {P[2][0], P[2][1]}}, st);
  }
  scene.set_title("zero-level surface: " + std::to_string(mesh.triangles.size()) + " triangles");
  scene.save(figure);
}

}  // namespace footlab::planners::approx
