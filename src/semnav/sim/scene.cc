#include "semnav/sim/scene.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "semnav/core/angle.h"

namespace semnav::sim {
namespace {

// Long walls are cut into pieces so that a piece straddling the camera plane (whose screen rectangle
// must be the whole image) stays rare and short.
constexpr double kWallPieceLength = 1.5;

SceneBox MakeBox(SurfaceKind kind, int ref, const Eigen::Vector3d& center, const Eigen::Vector3d& size, double yaw) {
  SceneBox box;
  box.kind = kind;
  box.ref = ref;
  box.center = center;
  box.half = 0.5 * size;
  box.cos_yaw = std::cos(yaw);
  box.sin_yaw = std::sin(yaw);
  box.radius_2d = std::hypot(box.half.x(), box.half.y());
  return box;
}

// 2D slab test in the box frame; negative when missed.
inline double RayBoxEntry2D(const SceneBox& box, double ox, double oy, double dx, double dy) {
  const double lx = box.cos_yaw * (ox - box.center.x()) + box.sin_yaw * (oy - box.center.y());
  const double ly = -box.sin_yaw * (ox - box.center.x()) + box.cos_yaw * (oy - box.center.y());
  const double ldx = box.cos_yaw * dx + box.sin_yaw * dy;
  const double ldy = -box.sin_yaw * dx + box.cos_yaw * dy;
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  const double o[2] = {lx, ly};
  const double d[2] = {ldx, ldy};
  const double h[2] = {box.half.x(), box.half.y()};
  for (int a = 0; a < 2; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (std::abs(o[a]) > h[a]) return -1.0;
      continue;
    }
    const double inv = 1.0 / d[a];
    double ta = (-h[a] - o[a]) * inv;
    double tb = (h[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return (t0 <= t1 && t0 > 0.0) ? t0 : -1.0;
}

bool ReachesHeight(const SceneBox& box, double z) {
  return z >= box.center.z() - box.half.z() && z <= box.center.z() + box.half.z();
}

}  // namespace

double RayBoxEntry(const SceneBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, int* axis) {
  const Eigen::Vector3d rel = origin - box.center;
  const double o[3] = {box.cos_yaw * rel.x() + box.sin_yaw * rel.y(), -box.sin_yaw * rel.x() + box.cos_yaw * rel.y(),
                       rel.z()};
  const double d[3] = {box.cos_yaw * direction.x() + box.sin_yaw * direction.y(),
                       -box.sin_yaw * direction.x() + box.cos_yaw * direction.y(), direction.z()};
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  int entry_axis = 0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (std::abs(o[a]) > box.half[a]) return -1.0;
      continue;
    }
    const double inv = 1.0 / d[a];
    double ta = (-box.half[a] - o[a]) * inv;
    double tb = (box.half[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      entry_axis = a;
    }
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1 && t0 > 0.0)) return -1.0;
  if (axis) *axis = entry_axis;
  return t0;
}

Scene::Scene(const World& world) : world_(&world) {
  for (std::size_t i = 0; i < world.walls.size(); ++i) {
    const WallSegment& wall = world.walls[i];
    const Eigen::Vector2d d = wall.b - wall.a;
    const double length = d.norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / kWallPieceLength)));
    const double yaw = std::atan2(d.y(), d.x());
    const Eigen::Vector2d u = d / length;
    for (int k = 0; k < pieces; ++k) {
      // Piece k covers [s0, s1] along the wall; the end pieces reach half a thickness past the end
      // points so that corners close without gaps.
      double s0 = length * k / pieces;
      double s1 = length * (k + 1) / pieces;
      if (k == 0) s0 -= 0.5 * wall.thickness;
      if (k == pieces - 1) s1 += 0.5 * wall.thickness;
      const Eigen::Vector2d c = wall.a + u * (0.5 * (s0 + s1));
      boxes_.push_back(MakeBox(SurfaceKind::kWall, static_cast<int>(i), Eigen::Vector3d(c.x(), c.y(), 0.5 * world.wall_height),
                               Eigen::Vector3d(s1 - s0, wall.thickness, world.wall_height), yaw));
    }
  }
  for (std::size_t i = 0; i < world.objects.size(); ++i) {
    const WorldObject& object = world.objects[i];
    boxes_.push_back(MakeBox(SurfaceKind::kObject, static_cast<int>(i), object.Center(), object.size, object.yaw));
  }
  for (std::size_t i = 0; i < world.doors.size(); ++i) {
    const Door& door = world.doors[i];
    boxes_.push_back(MakeBox(SurfaceKind::kDoorPlate, static_cast<int>(i), door.plate_center, door.plate_size,
                             door.plate_facing_yaw));
  }
}

double Scene::CastRay2D(const Eigen::Vector2d& origin, double angle, double z, double max_range) const {
  double best = std::numeric_limits<double>::infinity();
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  for (const SceneBox& box : boxes_) {
    if (!ReachesHeight(box, z)) continue;
    const double t = RayBoxEntry2D(box, origin.x(), origin.y(), dx, dy);
    if (t > 0.0 && t < best && t <= max_range) best = t;
  }
  return best;
}

void Scene::CastScan(const Pose2& T_world_laser, double z, double angle_min, double increment, int beams,
                     double max_range, std::vector<double>& ranges) const {
  ranges.assign(static_cast<std::size_t>(beams), std::numeric_limits<double>::infinity());
  const double ox = T_world_laser.x();
  const double oy = T_world_laser.y();
  const double heading = T_world_laser.theta();
  for (const SceneBox& box : boxes_) {
    if (!ReachesHeight(box, z)) continue;
    const Eigen::Vector2d rel(box.center.x() - ox, box.center.y() - oy);
    const double distance = rel.norm();
    if (distance - box.radius_2d > max_range) continue;
    // Angular interval the box covers, seen from the laser: only those beams are tested.
    double first = angle_min;
    double span = increment * (beams - 1);
    if (distance > box.radius_2d + 1e-6) {
      const double half_angle = std::asin(std::min(1.0, box.radius_2d / distance));
      const double centre_angle = std::atan2(rel.y(), rel.x()) - heading;
      first = centre_angle - half_angle;
      span = 2.0 * half_angle;
    }
    for (int wrap = -1; wrap <= 1; ++wrap) {
      const double start = first + 2.0 * kPi * wrap - angle_min;
      const int k0 = std::max(0, static_cast<int>(std::ceil(start / increment)));
      const int k1 = std::min(beams - 1, static_cast<int>(std::floor((start + span) / increment)));
      for (int k = k0; k <= k1; ++k) {
        const double a = heading + angle_min + k * increment;
        const double t = RayBoxEntry2D(box, ox, oy, std::cos(a), std::sin(a));
        if (t > 0.0 && t <= max_range && t < ranges[static_cast<std::size_t>(k)]) ranges[static_cast<std::size_t>(k)] = t;
      }
    }
  }
}

}  // namespace semnav::sim
