#include "semnav/sim/internal/ground_truth_files.h"

#include <fmt/format.h>

#include <cmath>

#include "semnav/core/atomic_file.h"
#include "semnav/io/map_server.h"
#include "semnav/messages/occupancy_grid.h"
#include "semnav/sim/scene.h"

namespace semnav::sim::internal {

using nlohmann::json;

json ObjectsJson(const World& world) {
  json objects = json::array();
  for (const WorldObject& o : world.objects) {
    const Eigen::Vector3d c = o.Center();
    const Room* room = world.RoomAt(c.head<2>());
    objects.push_back({{"id", o.id},
                       {"class", o.class_name},
                       {"position", {c.x(), c.y(), c.z()}},
                       {"size", {o.size.x(), o.size.y(), o.size.z()}},
                       {"yaw", o.yaw},
                       {"room", room ? json(room->number) : json(nullptr)}});
  }
  return {{"schema_version", 1}, {"frame", "map"}, {"objects", std::move(objects)}};
}

json RoomsJson(const World& world) {
  json rooms = json::array();
  for (const Room& r : world.rooms) {
    json polygon = json::array();
    for (const Eigen::Vector2d& p : r.polygon) polygon.push_back({p.x(), p.y()});
    rooms.push_back({{"number", r.number}, {"name", r.name}, {"polygon", std::move(polygon)}});
  }
  json doors = json::array();
  for (const Door& d : world.doors) {
    doors.push_back({{"room", d.room_number},
                     {"center", {d.center.x(), d.center.y()}},
                     {"width", d.width},
                     {"plate", {{"text", d.room_number},
                                {"position", {d.plate_center.x(), d.plate_center.y(), d.plate_center.z()}},
                                {"facing_yaw", d.plate_facing_yaw}}}});
  }
  return {{"schema_version", 1}, {"frame", "map"}, {"rooms", std::move(rooms)}, {"doors", std::move(doors)}};
}

std::string CameraInfoYaml(const std::string& name, const PinholeIntrinsics& k) {
  const auto& d = k.distortion;
  return fmt::format(
      "image_width: {}\nimage_height: {}\ncamera_name: {}\n"
      "camera_matrix: {{rows: 3, cols: 3, data: [{}, 0, {}, 0, {}, {}, 0, 0, 1]}}\n"
      "distortion_model: plumb_bob\n"
      "distortion_coefficients: {{rows: 1, cols: 5, data: [{}, {}, {}, {}, {}]}}\n"
      "rectification_matrix: {{rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}}\n"
      "projection_matrix: {{rows: 3, cols: 4, data: [{}, 0, {}, 0, 0, {}, {}, 0, 0, 0, 1, 0]}}\n",
      k.width, k.height, name, k.fx, k.cx, k.fy, k.cy, d[0], d[1], d[2], d[3], d[4], k.fx, k.cx, k.fy, k.cy);
}

std::string ExtrinsicsYaml(const Pose3& T) {
  const Eigen::Vector3d& t = T.translation();
  const Eigen::Quaterniond& q = T.rotation();
  const Eigen::Matrix4d m = T.ToMatrix();
  std::string matrix;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) matrix += fmt::format("{}{:.9f}", r + c == 0 ? "" : ", ", m(r, c));
  }
  return fmt::format(
      "# T_base_link_camera_optical: maps camera optical-frame points (z forward, x right, y down) to base_link.\n"
      "parent_frame: base_link\nchild_frame: camera_optical\n"
      "translation: [{:.6f}, {:.6f}, {:.6f}]\nrotation_xyzw: [{:.9f}, {:.9f}, {:.9f}, {:.9f}]\nmatrix: [{}]\n",
      t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w(), matrix);
}

Status WriteOccupancyMap(const World& world, double resolution, const std::filesystem::path& yaml_path) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (const WallSegment& w : world.walls) {
    lo = lo.cwiseMin(w.a.cwiseMin(w.b));
    hi = hi.cwiseMax(w.a.cwiseMax(w.b));
  }
  lo -= Eigen::Vector2d::Constant(0.5);
  hi += Eigen::Vector2d::Constant(0.5);
  const int width = static_cast<int>(std::ceil((hi.x() - lo.x()) / resolution));
  const int height = static_cast<int>(std::ceil((hi.y() - lo.y()) / resolution));
  msg::OccupancyGrid grid;
  grid.header.frame_id = "map";
  grid.info.resolution = static_cast<float>(resolution);
  grid.info.width = static_cast<std::uint32_t>(width);
  grid.info.height = static_cast<std::uint32_t>(height);
  grid.info.origin = Pose3::FromPose2(Pose2(lo.x(), lo.y(), 0.0));
  grid.data.assign(static_cast<std::size_t>(width) * height, msg::OccupancyGrid::kFree);
  const Scene scene(world);
  for (const SceneBox& box : scene.boxes()) {
    // Walls and everything that stands on the floor; door plates and objects on tables are not obstacles.
    if (box.kind == SurfaceKind::kDoorPlate || box.center.z() - box.half.z() > 0.05) continue;
    const int x0 = std::max(0, static_cast<int>((box.center.x() - box.radius_2d - lo.x()) / resolution));
    const int x1 = std::min(width - 1, static_cast<int>((box.center.x() + box.radius_2d - lo.x()) / resolution));
    const int y0 = std::max(0, static_cast<int>((box.center.y() - box.radius_2d - lo.y()) / resolution));
    const int y1 = std::min(height - 1, static_cast<int>((box.center.y() + box.radius_2d - lo.y()) / resolution));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double dx = lo.x() + (x + 0.5) * resolution - box.center.x();
        const double dy = lo.y() + (y + 0.5) * resolution - box.center.y();
        const double lx = box.cos_yaw * dx + box.sin_yaw * dy;
        const double ly = -box.sin_yaw * dx + box.cos_yaw * dy;
        if (std::abs(lx) <= box.half.x() && std::abs(ly) <= box.half.y()) {
          grid.at(static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y)) = msg::OccupancyGrid::kOccupied;
        }
      }
    }
  }
  return io::WriteMapServerMap(yaml_path, grid);
}

}  // namespace semnav::sim::internal
