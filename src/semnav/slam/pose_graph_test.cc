#include "semnav/slam/pose_graph.h"

#include <gtest/gtest.h>

#include <cmath>

#include "semnav/core/angle.h"

namespace semnav::slam {
namespace {

PoseGraphEdge Edge(int a, int b, const Pose2& z, double huber_delta = 0.0) {
  PoseGraphEdge e;
  e.a = a;
  e.b = b;
  e.measurement = z;
  e.huber_delta = huber_delta;
  return e;
}

// Three poses on a line, odometry 0->1 and 1->2 of 1 m each and a "loop closure" 0->2 of 2.3 m, unit
// information: least squares on x gives 2 x1 = x2 and 2 x2 - x1 = 3.3, so x1 = 1.1, x2 = 2.2.
TEST(PoseGraph, ConflictingEdgesMeetAtTheLeastSquaresSolution) {
  PoseGraph graph;
  graph.AddVertex(Pose2(0.0, 0.0, 0.0));
  graph.AddVertex(Pose2(0.9, 0.2, 0.05));  // perturbed starts
  graph.AddVertex(Pose2(2.0, -0.1, -0.05));
  graph.AddEdge(Edge(0, 1, Pose2(1.0, 0.0, 0.0)));
  graph.AddEdge(Edge(1, 2, Pose2(1.0, 0.0, 0.0)));
  graph.AddEdge(Edge(0, 2, Pose2(2.3, 0.0, 0.0)));
  const PoseGraphSummary summary = graph.Optimize({.max_iterations = 20, .convergence_relative_decrease = 1e-12});
  EXPECT_LT(summary.final_chi2, summary.initial_chi2);
  EXPECT_NEAR(summary.final_chi2, 3 * 0.1 * 0.1, 1e-9);  // each edge 0.1 m off
  EXPECT_NEAR(graph.pose(1).x(), 1.1, 1e-6);
  EXPECT_NEAR(graph.pose(2).x(), 2.2, 1e-6);
  for (int v : {1, 2}) {
    EXPECT_NEAR(graph.pose(v).y(), 0.0, 1e-6);
    EXPECT_NEAR(graph.pose(v).theta(), 0.0, 1e-6);
  }
  EXPECT_LT(graph.pose(0).translation().norm(), 1e-9);  // the gauge (a stiff prior) stays put
}

// A square loop driven with a 5 degree heading error per corner: exact relative measurements,
// except the drifted initial guess, converge back onto the square; the fixed vertex is vertex 2.
TEST(PoseGraph, DriftedSquareLoopClosesOntoTheTruth) {
  const std::vector<Pose2> truth = {Pose2(0, 0, 0), Pose2(2, 0, kPi / 2), Pose2(2, 2, kPi), Pose2(0, 2, -kPi / 2)};
  PoseGraph graph;
  Pose2 drifted = truth[0];
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (i > 0) drifted = drifted * Pose2(0.0, 0.0, 0.087) * (truth[i - 1].inverse() * truth[i]);
    graph.AddVertex(i == 2 ? truth[2] : drifted);
  }
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const std::size_t j = (i + 1) % truth.size();
    graph.AddEdge(Edge(static_cast<int>(i), static_cast<int>(j), truth[i].inverse() * truth[j]));
  }
  graph.SetFixed(2);
  graph.Optimize({.max_iterations = 30, .convergence_relative_decrease = 1e-12});
  EXPECT_LT(graph.Chi2(), 1e-12);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    EXPECT_NEAR((graph.pose(static_cast<int>(i)).translation() - truth[i].translation()).norm(), 0.0, 1e-6) << i;
    EXPECT_NEAR(WrapAngle(graph.pose(static_cast<int>(i)).theta() - truth[i].theta()), 0.0, 1e-6) << i;
  }
}

// A wrong loop closure 3 m off: with a Huber kernel it pulls far less than without one.
TEST(PoseGraph, HuberKernelLimitsAWrongLoopClosure) {
  const auto solve = [](double huber_delta) {
    PoseGraph graph;
    for (int i = 0; i < 6; ++i) graph.AddVertex(Pose2(i, 0.0, 0.0));
    for (int i = 0; i < 5; ++i) graph.AddEdge(Edge(i, i + 1, Pose2(1.0, 0.0, 0.0)));
    graph.AddEdge(Edge(0, 5, Pose2(2.0, 0.0, 0.0), huber_delta));  // truth is 5 m
    graph.Optimize({.max_iterations = 100, .convergence_relative_decrease = 1e-14});
    return graph.pose(5).x();
  };
  // Unit information, 1D. Chain residuals r each, x5 = 5 + 5 r, closure residual e = 3 + 5 r.
  // Quadratic: d/dr [5 r^2 + e^2] = 10 r + 10 e = 0 -> r = -0.5, x5 = 2.5.
  // Huber (cost 2 delta |e| - delta^2 beyond delta): 10 r + 10 delta = 0 -> r = -delta, x5 = 5 - 5 delta.
  EXPECT_NEAR(solve(0.0), 2.5, 1e-4);
  EXPECT_NEAR(solve(0.1), 4.5, 1e-3);
}

}  // namespace
}  // namespace semnav::slam
