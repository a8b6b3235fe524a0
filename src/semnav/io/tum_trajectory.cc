#include "semnav/io/tum_trajectory.h"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "semnav/core/atomic_file.h"
#include "semnav/io/numeric_table.h"

namespace semnav::io {

std::string FormatTumTrajectory(const std::vector<StampedPose3>& poses) {
  std::string out = "# timestamp tx ty tz qx qy qz qw\n";
  out.reserve(out.size() + poses.size() * 96);
  for (const StampedPose3& p : poses) {
    const Eigen::Vector3d& t = p.pose.translation();
    const Eigen::Quaterniond& q = p.pose.rotation();
    // Integer nanoseconds -> seconds with 6 decimals, without going through a double (1e9 s epochs
    // leave a double only ~1e-7 s of resolution).
    const std::int64_t us = static_cast<std::int64_t>(std::llround(static_cast<double>(p.stamp.nanoseconds()) / 1e3));
    const std::int64_t sec = us >= 0 ? us / 1000000 : -((-us + 999999) / 1000000);
    const std::int64_t frac = us - sec * 1000000;
    out += fmt::format("{}.{:06d} {:.6f} {:.6f} {:.6f} {:.9f} {:.9f} {:.9f} {:.9f}\n", sec, frac, t.x(), t.y(), t.z(),
                       q.x(), q.y(), q.z(), q.w());
  }
  return out;
}

Status WriteTumTrajectory(const std::filesystem::path& path, const std::vector<StampedPose3>& poses) {
  return WriteFileAtomically(path, FormatTumTrajectory(poses));
}

Result<std::vector<StampedPose3>> ReadTumTrajectory(const std::filesystem::path& path) {
  auto rows = ReadNumericTable(path, 8, "timestamp tx ty tz qx qy qz qw");
  if (!rows.ok()) return rows.error();
  std::vector<StampedPose3> poses;
  poses.reserve(rows->size());
  for (const NumericRow& row : *rows) {
    const std::vector<double>& v = row.values;
    const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      return MakeError(ErrorCode::kParseError, "quaternion is not of unit length")
          .WithFile(path.string())
          .WithLine(row.line);
    }
    poses.push_back({Time::FromSeconds(v[0]), Pose3(q, Eigen::Vector3d(v[1], v[2], v[3]))});
  }
  return poses;
}

}  // namespace semnav::io
