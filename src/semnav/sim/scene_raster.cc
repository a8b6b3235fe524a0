// Scene::Render for cameras without distortion: scan-line rasterisation of the boxes' front faces
// and of the floor and ceiling planes, with a z-buffer. For a plane n . p = d (camera frame) and the
// pixel ray q = ((u - cx) / fx, (v - cy) / fy, 1), the depth is z = d / (n . q), so 1 / z is affine
// in (u, v): one multiply-add per pixel instead of a ray/box test. Cameras with distortion use the
// exact per-pixel ray cast (scene_render.cc), which the tests also compare this against.

#include <algorithm>
#include <array>
#include <cmath>

#include "semnav/sim/internal/raster.h"
#include "semnav/sim/scene.h"

namespace semnav::sim::internal {
namespace {

constexpr double kNear = 0.02;  // m: faces are clipped at this depth

// Sutherland-Hodgman clip of a convex polygon against z >= kNear.
int ClipNear(const std::array<Eigen::Vector3d, 4>& in, std::array<Eigen::Vector3d, 8>& out) {
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d& a = in[static_cast<std::size_t>(i)];
    const Eigen::Vector3d& b = in[static_cast<std::size_t>((i + 1) % 4)];
    const bool a_in = a.z() >= kNear;
    const bool b_in = b.z() >= kNear;
    if (a_in) out[static_cast<std::size_t>(n++)] = a;
    if (a_in != b_in) out[static_cast<std::size_t>(n++)] = a + (b - a) * ((kNear - a.z()) / (b.z() - a.z()));
  }
  return n;
}

}  // namespace

void RasterizeFace(const RasterTarget& target, const std::array<Eigen::Vector3d, 4>& face_camera,
                   const Eigen::Vector3d& normal_camera, int id, std::uint8_t face, int* covered) {
  std::array<Eigen::Vector3d, 8> clipped;
  const int n = ClipNear(face_camera, clipped);
  if (n < 3) return;
  const PinholeIntrinsics& k = target.intrinsics;
  std::array<Eigen::Vector2d, 8> px;
  double vmin = 1e300, vmax = -1e300;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = clipped[static_cast<std::size_t>(i)];
    px[static_cast<std::size_t>(i)] = {k.fx * p.x() / p.z() + k.cx, k.fy * p.y() / p.z() + k.cy};
    vmin = std::min(vmin, px[static_cast<std::size_t>(i)].y());
    vmax = std::max(vmax, px[static_cast<std::size_t>(i)].y());
  }
  const double d = normal_camera.dot(clipped[0]);
  if (std::abs(d) < 1e-12) return;
  // 1/z = A u + B v + C.
  const double A = normal_camera.x() / (k.fx * d);
  const double B = normal_camera.y() / (k.fy * d);
  const double C = (normal_camera.z() - normal_camera.x() * k.cx / k.fx - normal_camera.y() * k.cy / k.fy) / d;
  const int v0 = std::max(0, static_cast<int>(std::ceil(vmin)));
  const int v1 = std::min(k.height - 1, static_cast<int>(std::ceil(vmax)) - 1);
  for (int v = v0; v <= v1; ++v) {
    double xl = 1e300, xr = -1e300;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = px[static_cast<std::size_t>(i)];
      const Eigen::Vector2d& b = px[static_cast<std::size_t>((i + 1) % n)];
      if ((a.y() <= v && b.y() > v) || (b.y() <= v && a.y() > v)) {
        const double x = a.x() + (v - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
        xl = std::min(xl, x);
        xr = std::max(xr, x);
      }
    }
    if (!(xr > xl)) continue;
    const int u0 = std::max(0, static_cast<int>(std::ceil(xl)));
    const int u1 = std::min(k.width - 1, static_cast<int>(std::ceil(xr)) - 1);
    float* inv = target.inverse_depth + static_cast<std::size_t>(v) * k.width;
    int* ids = target.ids + static_cast<std::size_t>(v) * k.width;
    std::uint8_t* faces = target.faces + static_cast<std::size_t>(v) * k.width;
    const double row = B * v + C;
    for (int u = u0; u <= u1; ++u) {
      const float iz = static_cast<float>(A * u + row);
      if (iz < target.inverse_far) continue;
      ++*covered;
      if (iz > inv[u]) {
        inv[u] = iz;
        ids[u] = id;
        faces[u] = face;
      }
    }
  }
}

void RasterizeBox(const RasterTarget& target, const SceneBox& box, const Pose3& T_camera_world,
                  const Eigen::Vector3d& camera_world, int id, int* covered) {
  const Eigen::Matrix3d R = T_camera_world.rotationMatrix();
  const Eigen::Vector3d axes[3] = {{box.cos_yaw, box.sin_yaw, 0.0}, {-box.sin_yaw, box.cos_yaw, 0.0}, {0.0, 0.0, 1.0}};
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const int c = (a + 2) % 3;
    for (int s = -1; s <= 1; s += 2) {
      const Eigen::Vector3d normal = s * axes[a];
      const Eigen::Vector3d face_center = box.center + normal * box.half[a];
      if ((camera_world - face_center).dot(normal) <= 0.0) continue;  // back face
      std::array<Eigen::Vector3d, 4> corners;
      constexpr int kLoop[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d p = face_center + axes[b] * (kLoop[i][0] * box.half[b]) + axes[c] * (kLoop[i][1] * box.half[c]);
        corners[static_cast<std::size_t>(i)] = T_camera_world * p;
      }
      RasterizeFace(target, corners, R * normal, id, static_cast<std::uint8_t>(a), covered);
    }
  }
}

}  // namespace semnav::sim::internal
