// Scene::Render (rasterisation, scene_raster.cc) and Scene::RenderRayCast: one ray per pixel, box by
// box over each box's screen rectangle (the bounding rectangle of its projected corners), keeping the
// nearest hit per pixel in a z-buffer; exact with lens distortion.

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "semnav/sim/internal/raster.h"
#include "semnav/sim/scene.h"

namespace semnav::sim {
namespace {

struct Rect {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
};

// Screen rectangle of a box; empty when it is entirely behind the camera or beyond `far`.
Rect ScreenRect(const SceneBox& box, const PinholeCamera& camera, const Pose3& T_camera_world, double far) {
  const Eigen::Vector3d center_camera = T_camera_world * box.center;
  const double radius = box.half.norm();
  Rect rect;
  if (center_camera.norm() - radius > far || center_camera.z() < -radius) return rect;
  const int w = camera.width();
  const int h = camera.height();
  double u0 = std::numeric_limits<double>::infinity(), v0 = u0, u1 = -u0, v1 = -u0;
  int behind = 0;
  for (int corner = 0; corner < 8; ++corner) {
    const double lx = (corner & 1 ? 1 : -1) * box.half.x();
    const double ly = (corner & 2 ? 1 : -1) * box.half.y();
    const double lz = (corner & 4 ? 1 : -1) * box.half.z();
    const Eigen::Vector3d p_world(box.center.x() + box.cos_yaw * lx - box.sin_yaw * ly,
                                  box.center.y() + box.sin_yaw * lx + box.cos_yaw * ly, box.center.z() + lz);
    const Eigen::Vector3d p = T_camera_world * p_world;
    if (p.z() < 0.05) {
      ++behind;
      continue;
    }
    const std::optional<Eigen::Vector2d> px = camera.Project(p);
    u0 = std::min(u0, px->x());
    u1 = std::max(u1, px->x());
    v0 = std::min(v0, px->y());
    v1 = std::max(v1, px->y());
  }
  if (behind == 8) return rect;
  if (behind > 0) return {0, 0, w - 1, h - 1};  // straddles the camera plane: test every pixel
  rect.x0 = std::max(0, static_cast<int>(std::floor(u0)) - 1);
  rect.y0 = std::max(0, static_cast<int>(std::floor(v0)) - 1);
  rect.x1 = std::min(w - 1, static_cast<int>(std::ceil(u1)) + 1);
  rect.y1 = std::min(h - 1, static_cast<int>(std::ceil(v1)) + 1);
  return rect;
}

// The floor's 1 m checker pattern. floor(x) as a truncation of x + 2^14: x86-64's baseline has no
// rounding instruction, and this runs for every floor pixel of every colour frame. Exact for
// |x| < 16 km; the clamp keeps the conversion defined for anything beyond.
cv::Vec3b FloorColour(float wx, float wy) {
  constexpr float kOffset = 16384.0f;
  const auto cell = [](float x) { return static_cast<int>(std::clamp(x + kOffset, 0.0f, 2.0f * kOffset)); };
  return ((cell(wx) + cell(wy)) & 1) != 0 ? cv::Vec3b(120, 130, 135) : cv::Vec3b(150, 160, 165);
}

cv::Vec3b BaseColour(const Scene& scene, int id, double wx, double wy) {
  if (id == kIdFloor) return FloorColour(static_cast<float>(wx), static_cast<float>(wy));
  if (id == kIdCeiling) return {235, 235, 235};
  if (id == kIdNothing) return {0, 0, 0};
  const SceneBox& box = scene.boxes()[static_cast<std::size_t>(id)];
  if (box.kind == SurfaceKind::kWall) return {205, 215, 225};
  if (box.kind == SurfaceKind::kDoorPlate) return {40, 40, 40};
  const int c = scene.world().objects[static_cast<std::size_t>(box.ref)].class_id;
  return cv::Vec3b(static_cast<uchar>(40 + (c * 97) % 200), static_cast<uchar>(40 + (c * 57) % 200),
                   static_cast<uchar>(40 + (c * 151) % 200));
}

// Flat-shaded colours per box and face (box sides facing different ways get different brightness).
std::vector<std::array<cv::Vec3b, 3>> BoxFaceColours(const Scene& scene) {
  std::vector<std::array<cv::Vec3b, 3>> colours;
  colours.reserve(scene.boxes().size());
  for (std::size_t b = 0; b < scene.boxes().size(); ++b) {
    const SceneBox& box = scene.boxes()[b];
    const cv::Vec3b c = BaseColour(scene, static_cast<int>(b), 0.0, 0.0);
    const double shades[3] = {0.75 + 0.2 * std::abs(box.cos_yaw), 0.75 + 0.2 * std::abs(box.sin_yaw), 1.0};
    std::array<cv::Vec3b, 3> faces;
    for (std::size_t f = 0; f < 3; ++f) {
      faces[f] = cv::Vec3b(static_cast<uchar>(c[0] * shades[f]), static_cast<uchar>(c[1] * shades[f]),
                           static_cast<uchar>(c[2] * shades[f]));
    }
    colours.push_back(faces);
  }
  return colours;
}

// The colour image from the z-buffer's ids and faces.
void Colourise(const Scene& scene, const PinholeCamera& camera, const Pose3& T_world_camera, const std::vector<float>& z,
               const std::vector<std::uint8_t>& face, RenderOutput& out) {
  const int w = camera.width();
  const PinholeIntrinsics& k = camera.intrinsics();
  const Eigen::Matrix3d R = T_world_camera.rotationMatrix();
  const Eigen::Vector3d o = T_world_camera.translation();
  out.bgr.create(camera.height(), w, CV_8UC3);
  const std::vector<std::array<cv::Vec3b, 3>> box_colours = BoxFaceColours(scene);
  // Per pixel only the floor's colour depends on where the ray lands; the others are looked up.
  const cv::Vec3b ceiling = BaseColour(scene, kIdCeiling, 0.0, 0.0);
  const cv::Vec3b nothing = BaseColour(scene, kIdNothing, 0.0, 0.0);
  const Eigen::Vector3f du = (R.col(0) / k.fx).cast<float>();  // world ray direction per unit u (optical z = 1)
  const float ox = static_cast<float>(o.x()), oy = static_cast<float>(o.y());
  for (int v = 0; v < camera.height(); ++v) {
    const int* ids = out.ids.ptr<int>(v);
    const float* zs = z.data() + static_cast<std::size_t>(v) * w;
    const std::uint8_t* faces = face.data() + static_cast<std::size_t>(v) * w;
    cv::Vec3b* bgr = out.bgr.ptr<cv::Vec3b>(v);
    const Eigen::Vector3f row = (R * Eigen::Vector3d(-k.cx / k.fx, (v - k.cy) / k.fy, 1.0)).cast<float>();
    for (int u = 0; u < w; ++u) {
      const int id = ids[u];
      if (id >= 0) {
        bgr[u] = box_colours[static_cast<std::size_t>(id)][faces[u]];
      } else if (id == kIdFloor) {
        // The pinhole approximation of the hit point is enough for the checker pattern.
        const float fu = static_cast<float>(u);
        bgr[u] = FloorColour(ox + zs[u] * (row.x() + du.x() * fu), oy + zs[u] * (row.y() + du.y() * fu));
      } else {
        bgr[u] = id == kIdCeiling ? ceiling : nothing;
      }
    }
  }
}

// Depth (optical z), visible pixel counts and colours from the z-buffer (shared by both paths).
void FinishRender(const Scene& scene, const PinholeCamera& camera, const Pose3& T_world_camera, bool colour,
                  const std::vector<float>& z, const std::vector<std::uint8_t>& face, RenderOutput& out) {
  const int w = camera.width();
  out.depth.create(camera.height(), w, CV_32FC1);
  for (int v = 0; v < camera.height(); ++v) {
    float* depth = out.depth.ptr<float>(v);
    const int* ids = out.ids.ptr<int>(v);
    const float* zs = z.data() + static_cast<std::size_t>(v) * w;
    for (int u = 0; u < w; ++u) {
      const int id = ids[u];
      depth[u] = id == kIdNothing ? 0.0f : zs[u];
      if (id >= 0) ++out.visible_pixels[static_cast<std::size_t>(id)];
    }
  }
  if (colour) Colourise(scene, camera, T_world_camera, z, face, out);
}

}  // namespace

void Scene::Render(const PinholeCamera& camera, const Pose3& T_world_camera, bool colour, double far,
                   RenderOutput& out) const {
  if (camera.has_distortion()) {
    RenderRayCast(camera, T_world_camera, colour, far, out);
    return;
  }
  const int w = camera.width();
  const int h = camera.height();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const PinholeIntrinsics& k = camera.intrinsics();
  const Pose3 T_camera_world = T_world_camera.inverse();
  const Eigen::Matrix3d R = T_world_camera.rotationMatrix();
  const Eigen::Vector3d o = T_world_camera.translation();
  // Scratch buffers live across calls: allocating them per frame cost more in page faults than the
  // rasterisation itself.
  thread_local std::vector<float> inverse_depth, z;
  thread_local std::vector<std::uint8_t> face;
  inverse_depth.resize(n);
  face.assign(n, 0);
  z.resize(n);
  out.ids.create(h, w, CV_32SC1);
  // Floor (z = 0) and ceiling: with r = (R q).z, z_optical = -o.z / r or (H - o.z) / r.
  const float inverse_far = static_cast<float>(1.0 / far);
  // Reciprocals hoisted out of the pixel loop: a division per pixel was a fifth of the render.
  const double inverse_floor = -1.0 / o.z();
  const double inverse_ceiling = 1.0 / (world_->wall_height - o.z());
  const double r_per_u = R(2, 0) / k.fx;
  for (int v = 0; v < h; ++v) {
    int* ids = out.ids.ptr<int>(v);
    const double qy = (v - k.cy) / k.fy;
    const double r0 = R(2, 1) * qy + R(2, 2) - R(2, 0) * k.cx / k.fx;
    for (int u = 0; u < w; ++u) {
      const double r = r0 + r_per_u * u;
      const float iz = static_cast<float>(r * (r < 0.0 ? inverse_floor : inverse_ceiling));
      // Every pixel is written here, so the buffers need no clearing pass.
      const bool hit = iz >= inverse_far;
      inverse_depth[static_cast<std::size_t>(v) * w + u] = hit ? iz : 0.0f;
      ids[u] = !hit ? kIdNothing : (r < 0.0 ? kIdFloor : kIdCeiling);
    }
  }
  out.visible_pixels.assign(boxes_.size(), 0);
  out.unoccluded_pixels.assign(boxes_.size(), 0);
  const internal::RasterTarget target{k, inverse_far, inverse_depth.data(), out.ids.ptr<int>(0), face.data()};
  // The four side planes of the view frustum (unit inward normals through the optical centre): a
  // box whose bounding sphere lies wholly outside one of them is skipped. Most of the building is
  // beside or behind the camera, and each such box still cost a scan over its rows.
  const std::array<Eigen::Vector3d, 4> side_normals = {
      Eigen::Vector3d(k.fx, 0.0, k.cx + 0.5).normalized(), Eigen::Vector3d(-k.fx, 0.0, w - 0.5 - k.cx).normalized(),
      Eigen::Vector3d(0.0, k.fy, k.cy + 0.5).normalized(), Eigen::Vector3d(0.0, -k.fy, h - 0.5 - k.cy).normalized()};
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    const SceneBox& box = boxes_[b];
    const Eigen::Vector3d c = T_camera_world * box.center;
    const double radius = box.half.norm();
    if (c.norm() - radius > far || c.z() < -radius) continue;
    if (std::any_of(side_normals.begin(), side_normals.end(), [&](const Eigen::Vector3d& n) { return n.dot(c) < -radius; })) {
      continue;
    }
    internal::RasterizeBox(target, box, T_camera_world, o, static_cast<int>(b), &out.unoccluded_pixels[b]);
  }
  // No branch per pixel: pixels that saw nothing get inf here and depth 0 in FinishRender, by their id.
  for (std::size_t i = 0; i < n; ++i) z[i] = 1.0f / inverse_depth[i];
  FinishRender(*this, camera, T_world_camera, colour, z, face, out);
}

void Scene::RenderRayCast(const PinholeCamera& camera, const Pose3& T_world_camera, bool colour, double far,
                          RenderOutput& out) const {
  const int w = camera.width();
  const int h = camera.height();
  const Pose3 T_camera_world = T_world_camera.inverse();
  const Eigen::Matrix3d R = T_world_camera.rotationMatrix();
  const Eigen::Vector3d o = T_world_camera.translation();
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  std::vector<float> ray_z(n);
  std::vector<Eigen::Vector3d> ray_world(n);
  std::vector<double> t_best(n, far);
  out.ids.create(h, w, CV_32SC1);
  out.ids.setTo(kIdNothing);
  std::vector<std::uint8_t> face(n, 0);
  for (int v = 0; v < h; ++v) {
    int* ids = out.ids.ptr<int>(v);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const Eigen::Vector3d r = camera.PixelRay(Eigen::Vector2d(u, v));
      ray_z[i] = static_cast<float>(r.z());
      ray_world[i] = R * r;
      const double dz = ray_world[i].z();
      const double t = dz < -1e-9 ? -o.z() / dz : (dz > 1e-9 ? (world_->wall_height - o.z()) / dz : far);
      if (t * r.z() < far) {
        t_best[i] = t;
        ids[u] = dz < 0 ? kIdFloor : kIdCeiling;
      }
    }
  }
  out.visible_pixels.assign(boxes_.size(), 0);
  out.unoccluded_pixels.assign(boxes_.size(), 0);
  for (std::size_t b = 0; b < boxes_.size(); ++b) {
    const SceneBox& box = boxes_[b];
    const Rect rect = ScreenRect(box, camera, T_camera_world, far);
    for (int v = rect.y0; v <= rect.y1; ++v) {
      int* ids = out.ids.ptr<int>(v);
      for (int u = rect.x0; u <= rect.x1; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        int axis = 0;
        const double t = RayBoxEntry(box, o, ray_world[i], &axis);
        if (t <= 0.0 || t * ray_z[i] >= far) continue;
        ++out.unoccluded_pixels[b];
        if (t < t_best[i]) {
          t_best[i] = t;
          ids[u] = static_cast<int>(b);
          face[i] = static_cast<std::uint8_t>(axis);
        }
      }
    }
  }
  std::vector<float> z(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) z[i] = static_cast<float>(t_best[i]) * ray_z[i];
  FinishRender(*this, camera, T_world_camera, colour, z, face, out);
}

}  // namespace semnav::sim
