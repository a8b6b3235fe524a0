#include "semnav/slam/pose_graph.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>

#include "semnav/core/error.h"

namespace semnav::slam {
namespace {

Eigen::Matrix2d Rot(double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  return r;
}

// Huber weight for squared Mahalanobis norm chi2 and threshold delta (IRLS form), and its cost.
double HuberWeight(double chi2, double delta) {
  if (delta <= 0.0) return 1.0;
  const double norm = std::sqrt(chi2);
  return norm <= delta ? 1.0 : delta / norm;
}
double HuberCost(double chi2, double delta) {
  if (delta <= 0.0) return chi2;
  const double norm = std::sqrt(chi2);
  return norm <= delta ? chi2 : 2.0 * delta * norm - delta * delta;
}

// Adds edge e's Gauss-Newton terms (Huber-weighted J^T Omega J and J^T Omega e) at poses pa, pb.
void AddToNormalEquations(const PoseGraphEdge& e, const Pose2& pa, const Pose2& pb,
                          std::vector<Eigen::Triplet<double>>& triplets, Eigen::VectorXd& g) {
  const Eigen::Vector3d err = EdgeError(pa, pb, e.measurement);
  const double w = HuberWeight(err.dot(e.information * err), e.huber_delta);
  const Eigen::Matrix3d omega = w * e.information;
  // Jacobians of the error w.r.t. (t_a, theta_a) and (t_b, theta_b).
  const Eigen::Matrix2d RzT = Rot(e.measurement.theta()).transpose();
  const Eigen::Matrix2d RaT = Rot(pa.theta()).transpose();
  Eigen::Matrix2d dRaT;
  dRaT << -std::sin(pa.theta()), std::cos(pa.theta()), -std::cos(pa.theta()), -std::sin(pa.theta());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();
  A.topLeftCorner<2, 2>() = -RzT * RaT;
  A.block<2, 1>(0, 2) = RzT * dRaT * (pb.translation() - pa.translation());
  A(2, 2) = -1.0;
  B.topLeftCorner<2, 2>() = RzT * RaT;
  B(2, 2) = 1.0;
  const Eigen::Matrix3d blocks[2][2] = {{A.transpose() * omega * A, A.transpose() * omega * B},
                                        {B.transpose() * omega * A, B.transpose() * omega * B}};
  const int idx[2] = {3 * e.a, 3 * e.b};
  // Only the lower triangle: SimplicialLDLT (UpLo = Lower) reads nothing else, and half the
  // triplets halve the peak memory of the solve.
  for (int r = 0; r < 2; ++r) {
    for (int c = 0; c < 2; ++c) {
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
          if (idx[r] + i >= idx[c] + j) triplets.emplace_back(idx[r] + i, idx[c] + j, blocks[r][c](i, j));
        }
      }
    }
  }
  g.segment<3>(idx[0]) += A.transpose() * omega * err;
  g.segment<3>(idx[1]) += B.transpose() * omega * err;
}

}  // namespace

Eigen::Vector3d EdgeError(const Pose2& a, const Pose2& b, const Pose2& z) {
  const Eigen::Vector2d t = Rot(z.theta()).transpose() *
                            (Rot(a.theta()).transpose() * (b.translation() - a.translation()) - z.translation());
  return {t.x(), t.y(), WrapAngle(b.theta() - a.theta() - z.theta())};
}

int PoseGraph::AddVertex(const Pose2& pose) {
  poses_.push_back(pose);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::AddEdge(const PoseGraphEdge& edge) {
  SEMNAV_CHECK(edge.a >= 0 && edge.b >= 0 && edge.a < num_vertices() && edge.b < num_vertices() && edge.a != edge.b,
               "pose graph edge refers to a missing vertex");
  edges_.push_back(edge);
}

double PoseGraph::Chi2() const {
  double chi2 = 0.0;
  for (const PoseGraphEdge& e : edges_) {
    const Eigen::Vector3d err = EdgeError(pose(e.a), pose(e.b), e.measurement);
    chi2 += HuberCost(err.dot(e.information * err), e.huber_delta);
  }
  return chi2;
}

PoseGraphSummary PoseGraph::Optimize(const PoseGraphOptimizeOptions& options) {
  PoseGraphSummary summary;
  const int n = 3 * num_vertices();
  summary.initial_chi2 = summary.final_chi2 = Chi2();
  if (edges_.empty() || n == 0) return summary;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analyzed = false;
  double lambda = 1e-6;
  for (int it = 0; it < options.max_iterations; ++it) {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(edges_.size() * 21 + static_cast<std::size_t>(n));
    Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
    for (const PoseGraphEdge& e : edges_) AddToNormalEquations(e, pose(e.a), pose(e.b), triplets, g);
    // Gauge: a stiff prior on the fixed vertex; damping on the diagonal (Levenberg).
    for (int i = 0; i < n; ++i) triplets.emplace_back(i, i, lambda + (i / 3 == fixed_ ? 1e12 : 0.0));
    Eigen::SparseMatrix<double> H(n, n);
    H.setFromTriplets(triplets.begin(), triplets.end());
    if (!analyzed) {
      solver.analyzePattern(H);
      analyzed = true;
    }
    solver.factorize(H);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd dx = solver.solve(-g);
    const std::vector<Pose2> backup = poses_;
    for (int v = 0; v < num_vertices(); ++v) {
      const Pose2& p = poses_[static_cast<std::size_t>(v)];
      poses_[static_cast<std::size_t>(v)] = Pose2(p.x() + dx(3 * v), p.y() + dx(3 * v + 1), p.theta() + dx(3 * v + 2));
    }
    const double chi2 = Chi2();
    summary.iterations = it + 1;
    if (chi2 > summary.final_chi2) {  // rejected step: undo and damp harder
      poses_ = backup;
      lambda = lambda * 100.0 + 1e-3;
      continue;
    }
    const double decrease = (summary.final_chi2 - chi2) / std::max(summary.final_chi2, 1e-12);
    summary.final_chi2 = chi2;
    lambda = std::max(1e-9, lambda * 0.1);
    if (decrease < options.convergence_relative_decrease) break;
  }
  return summary;
}

}  // namespace semnav::slam
