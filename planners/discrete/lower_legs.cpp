#include "planners/discrete/lower_legs.hpp"

#include <cmath>
#include <numbers>

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <fcl/geometry/bvh/BVH_model.h>

#include "support/parallel.hpp"

namespace footlab::planners::discrete {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

struct ObstaclePoints::Index {
  using Point = bg::model::point<double, 3, bg::cs::cartesian>;
  using Value = std::pair<Point, std::size_t>;
  bgi::rtree<Value, bgi::quadratic<16>> tree;
};

ObstaclePoints::ObstaclePoints(std::vector<Eigen::Vector3d> points)
    : points_(std::move(points)), index_(std::make_unique<Index>()) {
  std::vector<Index::Value> values;
  for (std::size_t i = 0; i < points_.size(); ++i)
    values.emplace_back(Index::Point(points_[i].x(), points_[i].y(), points_[i].z()), i);
  index_->tree = decltype(index_->tree)(values.begin(), values.end());  // bulk loading (packing)
}

ObstaclePoints::~ObstaclePoints() = default;

void ObstaclePoints::query(const scene::Footprint& support, const Box3& box, std::vector<Eigen::Vector3d>& out) const {
  const double yaw = support.theta_deg * std::numbers::pi / 180, c = std::cos(yaw), s = std::sin(yaw);
  // The world box that holds the yawed local box.
  const double hx = (box.hi.x() - box.lo.x()) / 2, hy = (box.hi.y() - box.lo.y()) / 2;
  const double mx = (box.hi.x() + box.lo.x()) / 2, my = (box.hi.y() + box.lo.y()) / 2;
  const double cx = support.x + c * mx - s * my, cy = support.y + s * mx + c * my;
  const double ex = std::abs(c) * hx + std::abs(s) * hy, ey = std::abs(s) * hx + std::abs(c) * hy;
  const bg::model::box<Index::Point> world(Index::Point(cx - ex, cy - ey, box.lo.z()),
                                           Index::Point(cx + ex, cy + ey, box.hi.z()));
  for (auto it = index_->tree.qbegin(bgi::intersects(world)); it != index_->tree.qend(); ++it) {
    const Eigen::Vector3d& p = points_[it->second];
    const double dx = p.x() - support.x, dy = p.y() - support.y;
    const Eigen::Vector3d local{c * dx + s * dy, -s * dx + c * dy, p.z()};
    if (box.contains(local)) out.push_back(local);
  }
}

DirectSign::DirectSign(const robot::Robot& robot, const TransitionModel& model, double margin, double dt, int jobs) {
  std::vector<std::unique_ptr<SweptDistance>> built(model.size());
  support::parallel_for(model.size(), jobs, [&](std::size_t i) {
    built[i] = std::make_unique<SweptDistance>(robot, model.left[i], margin, dt, "transition " + std::to_string(i),
                                               model.swings[i]);
  });
  for (auto& d : built) {
    const auto b = d->sweep().bounds();
    bounds_.push_back({b[0] - Eigen::Vector3d::Constant(margin), b[1] + Eigen::Vector3d::Constant(margin)});
    distances_.push_back(std::move(*d));
  }
}

bool PointLowerLegs::free(const scene::Footprint& support, std::size_t transition) const {
  thread_local std::vector<Eigen::Vector3d> near;  // reused by the thread's later calls
  near.clear();
  const Box3 left = sign_->bounds(transition);
  points_->query(support, support.foot == Side::left ? left : left.mirrored(), near);
  std::uint64_t tests = 0;
  bool free = true;
  for (const Eigen::Vector3d& p : near) {
    ++tests;
    if (sign_->inside(transition, to_left_frame(p, support.foot))) {
      free = false;
      break;
    }
  }
  point_tests_.fetch_add(tests, std::memory_order_relaxed);
  return free;
}

struct MeshLowerLegs::Meshes {
  // Per transition, the left- and the right-support mesh.
  std::vector<std::array<std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>>, 2>> bvh;
};

namespace {
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh_of(const approx::Mesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices;
  std::vector<fcl::Triangle> triangles;
  for (const auto& v : mesh.vertices) vertices.emplace_back(v[0], v[1], v[2]);
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}
}  // namespace

MeshLowerLegs::MeshLowerLegs(const SweptVolumes& volumes, const scene::Scene& scene)
    : meshes_(std::make_unique<Meshes>()), boxes_(scene) {
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    const approx::Mesh left = volumes.mesh(i, Side::left);  // meshed once, mirrored for the right foot
    meshes_->bvh.push_back({bvh_of(mirrored(left)), bvh_of(left)});
  }
}

MeshLowerLegs::~MeshLowerLegs() = default;

bool MeshLowerLegs::free(const scene::Footprint& support, std::size_t transition) const {
  const auto& bvh = meshes_->bvh[transition][support.foot == Side::left ? 1 : 0];
  if (bvh->num_tris == 0) return true;
  const robot::Pose pose = robot::yaw_pose(support.x, support.y, 0, support.theta_deg * std::numbers::pi / 180);
  return !boxes_.collides(*bvh, scene::to_fcl(pose));
}

}  // namespace footlab::planners::discrete
