#pragma once

// A 2D pose graph (Lu & Milios 1997; Grisetti et al. 2010, "A tutorial on graph-based SLAM"): SE(2)
// vertices, relative-pose edges z_ab with information matrices Omega, solved by Gauss-Newton
// (Levenberg-Marquardt damped) on the sparse normal equations with Eigen's SimplicialLDLT.
// Edges may carry a Huber kernel (applied as iteratively reweighted least squares), so that a wrong
// loop closure cannot drag the whole map.
//
// Edge error (tutorial eq. 30): e_ab = t2v(Z_ab^-1 (X_a^-1 X_b)) with the translation part
// R_z^T (R_a^T (t_b - t_a) - t_z) and the angle part wrap(theta_b - theta_a - theta_z).

#include <Eigen/Core>
#include <vector>

#include "semnav/core/pose2.h"

namespace semnav::slam {

struct PoseGraphEdge {
  int a = 0;
  int b = 0;
  Pose2 measurement;                                   // T_a_b
  Eigen::Matrix3d information = Eigen::Matrix3d::Identity();
  double huber_delta = 0.0;                            // > 0: Huber kernel on the Mahalanobis norm
};

struct PoseGraphOptimizeOptions {
  int max_iterations = 10;
  double convergence_relative_decrease = 1e-4;  // stop when chi2 decreases by less than this fraction
};

struct PoseGraphSummary {
  int iterations = 0;
  double initial_chi2 = 0.0;
  double final_chi2 = 0.0;
};

class PoseGraph {
 public:
  int AddVertex(const Pose2& pose);
  void AddEdge(const PoseGraphEdge& edge);
  // Vertex held fixed (the gauge); vertex 0 by default.
  void SetFixed(int vertex) { fixed_ = vertex; }

  int num_vertices() const { return static_cast<int>(poses_.size()); }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  const Pose2& pose(int vertex) const { return poses_[static_cast<std::size_t>(vertex)]; }
  void SetPose(int vertex, const Pose2& pose) { poses_[static_cast<std::size_t>(vertex)] = pose; }

  PoseGraphSummary Optimize(const PoseGraphOptimizeOptions& options);
  // Robust total cost (sum of kernelised squared Mahalanobis errors).
  double Chi2() const;

 private:
  std::vector<Pose2> poses_;
  std::vector<PoseGraphEdge> edges_;
  int fixed_ = 0;
};

// The error vector of one edge at the given vertex poses.
Eigen::Vector3d EdgeError(const Pose2& a, const Pose2& b, const Pose2& z);

}  // namespace semnav::slam
