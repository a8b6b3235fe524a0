#include "semnav/nav/rooms.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace semnav::nav {

const RoomEntry* RoomTable::Find(const std::string& number) const {
  for (const RoomEntry& r : rooms_) {
    if (r.number == number) return &r;
  }
  return nullptr;
}

const RoomEntry* RoomTable::RoomAt(const Eigen::Vector2d& p) const {
  for (const RoomEntry& r : rooms_) {
    if (PolygonContains(r.polygon, p)) return &r;
  }
  return nullptr;
}

std::vector<std::string> RoomTable::Numbers() const {
  std::vector<std::string> numbers;
  for (const RoomEntry& r : rooms_) numbers.push_back(r.number);
  return numbers;
}

Status DoorPlateFusionOptions::Validate() const {
  auto invalid = [](const char* field, const char* why) {
    return MakeError(ErrorCode::kInvalidArgument, why).WithField(field);
  };
  if (!(cluster_radius > 0.0)) return invalid("cluster_radius", "must be > 0");
  if (!std::isfinite(max_distance_to_room)) return invalid("max_distance_to_room", "must be finite");
  if (min_votes < 1) return invalid("min_votes", "must be >= 1");
  if (!(min_vote_share >= 0.0 && min_vote_share < 1.0)) return invalid("min_vote_share", "must be in [0, 1)");
  return Status::Ok();
}

namespace {

struct Cluster {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::vector<const DoorPlateReading*> members;
  Eigen::Vector3d Mean() const { return sum / static_cast<double>(members.size()); }
};

// Seed 003's table check for one reading; empty when accepted, else why not.
std::string CheckReading(const DoorPlateReading& r, const RoomTable& table, const DoorPlateFusionOptions& options) {
  const RoomEntry* room = table.Find(r.text);
  if (room == nullptr) return fmt::format("'{}' is not in the room-number table", r.text);
  if (options.max_distance_to_room > 0.0 && !room->polygon.empty()) {
    const double d = DistanceToPolygon(room->polygon, r.position.head<2>());
    if (d > options.max_distance_to_room) {
      return fmt::format("a plate reading '{}' hangs {:.2f} m from room {} (more than {:.2f} m)", r.text, d, r.text,
                         options.max_distance_to_room);
    }
  }
  return {};
}

std::vector<Cluster> ClusterReadings(const std::vector<DoorPlateReading>& readings, double radius) {
  std::vector<Cluster> clusters;
  for (const DoorPlateReading& r : readings) {
    Cluster* best = nullptr;
    double best_distance = radius;
    for (Cluster& c : clusters) {
      const double d = (c.Mean() - r.position).norm();
      if (d < best_distance) best_distance = d, best = &c;
    }
    if (best == nullptr) best = &clusters.emplace_back();
    best->sum += r.position;
    best->members.push_back(&r);
  }
  return clusters;
}

}  // namespace

Result<DoorPlateFusion> FuseDoorPlates(const std::vector<DoorPlateReading>& readings, const RoomTable& table,
                                       const DoorPlateFusionOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s.error();
  DoorPlateFusion fusion;
  for (const Cluster& cluster : ClusterReadings(readings, options.cluster_radius)) {
    std::map<std::string, std::vector<const DoorPlateReading*>> votes;
    int accepted = 0;
    for (const DoorPlateReading* r : cluster.members) {
      if (std::string why = CheckReading(*r, table, options); !why.empty()) {
        fusion.rejected.push_back({r->text, r->position, why});
        continue;
      }
      votes[r->text].push_back(r);
      ++accepted;
    }
    auto winner = std::max_element(votes.begin(), votes.end(),
                                   [](const auto& a, const auto& b) { return a.second.size() < b.second.size(); });
    if (winner == votes.end()) continue;
    const int n = static_cast<int>(winner->second.size());
    if (n < options.min_votes || n <= options.min_vote_share * accepted) {
      fusion.rejected.push_back({winner->first, cluster.Mean(),
                                 fmt::format("only {} of {} accepted reads say '{}'", n, accepted, winner->first)});
      continue;
    }
    DoorPlate plate;
    plate.number = winner->first;
    plate.votes = n;
    plate.reads = static_cast<int>(cluster.members.size());
    Eigen::Vector2d facing = Eigen::Vector2d::Zero();
    for (const DoorPlateReading* r : winner->second) {
      plate.position += r->position / n;
      const Eigen::Vector2d to_view = r->viewpoint - r->position.head<2>();
      if (to_view.norm() > 1e-9) facing += to_view.normalized();
    }
    plate.facing_yaw = std::atan2(facing.y(), facing.x());
    fusion.plates.push_back(plate);
  }
  // One plate per number: keep the best supported.
  std::stable_sort(fusion.plates.begin(), fusion.plates.end(),
                   [](const DoorPlate& a, const DoorPlate& b) { return a.votes > b.votes; });
  std::vector<DoorPlate> unique;
  for (const DoorPlate& p : fusion.plates) {
    const bool seen =
        std::any_of(unique.begin(), unique.end(), [&](const DoorPlate& u) { return u.number == p.number; });
    if (seen) fusion.rejected.push_back({p.number, p.position, "another plate with more votes reads " + p.number});
    else unique.push_back(p);
  }
  fusion.plates = std::move(unique);
  return fusion;
}

}  // namespace semnav::nav
