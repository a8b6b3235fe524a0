#pragma once

// Where the errors of an object map come from, for object_map_benchmark: every mapped object that
// matches no ground-truth object (a false positive) and every seen ground-truth object that no
// mapped object matches (a false negative) is given a cause, from the simulator's labels of the
// detections that were projected near it. Benchmark-only: it needs the simulator's ground truth.
//
// False positives, by the label most of the same-class observations within `radius` of it carry:
//   duplicate   true detections of an object that another mapped object already matches
//               (association failed to keep them together, or a merge was missed);
//   displaced   true detections of an object nobody matches (the estimate is > match distance off);
//   contact     detections with the bottom edge off the floor contact (seed 002 cluster 2);
//   confusion   detections of a real object under a similar class;
//   blur        motion-blur boxes near real objects (seed 002 cluster 1);
//   background  background false positives;
//   unexplained no same-class observation within `radius` (moved by a merge).
// False negatives:
//   displaced   a same-class mapped object within 1 m, matched to nothing;
//   relabelled  a mapped object of another class within the match distance (class confusion won);
//   merged      a same-class mapped object within 1 m matched to another object (two became one);
//   lost        nothing near: never confirmed, or removed by missed views.

#include <fmt/format.h>

#include <Eigen/Core>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "semnav/objects/evaluation.h"
#include "semnav/objects/mapped_object.h"
#include "semnav/projection/observation.h"

namespace semnav::benchmark {

struct LabelledObservation {
  projection::ObjectObservation observation;
  std::string source;  // sim_source
  int object_id = -1;  // index into the ground-truth list, -1 for false positives
  int frame = -1;      // index of its camera frame
  double angular_speed = 0.0;  // rad/s, the frame's (from odometry)
};

struct ErrorCauses {
  std::map<std::string, int> false_positives;           // cause -> count
  std::map<std::string, int> false_positives_by_class;  // class -> count
  std::map<std::string, int> false_negatives;           // cause -> count
  std::map<std::string, int> false_negatives_by_class;  // "class cause" -> count
  // Per class: distances from each seen ground-truth object to the nearest mapped object of its
  // class (matched or not; 9 m when none), to tell a bad centre estimate from a missed object.
  std::map<std::string, std::vector<double>> nearest_by_class;
};

inline double NearestSameClass(const objects::MappedObject& t, const std::vector<objects::MappedObject>& mapped) {
  double best = 9.0;
  for (const auto& m : mapped) {
    if (m.class_name == t.class_name) best = std::min(best, (m.position - t.position).head<2>().norm());
  }
  return best;
}

inline std::string FalsePositiveCause(const objects::MappedObject& mapped, const objects::Evaluation& e,
                                      const std::vector<objects::MappedObject>& truth,
                                      const std::vector<LabelledObservation>& observations, double radius) {
  std::map<std::string, int> votes;
  std::map<int, int> object_votes;
  for (const LabelledObservation& l : observations) {
    if (l.observation.class_name != mapped.class_name) continue;
    if ((l.observation.position - mapped.position).head<2>().norm() > radius) continue;
    ++votes[l.source];
    if (l.object_id >= 0) ++object_votes[l.object_id];
  }
  if (votes.empty()) return "unexplained";
  const auto top = std::max_element(votes.begin(), votes.end(), [](auto& a, auto& b) { return a.second < b.second; });
  const std::string& source = top->first;
  if (source == "background") return "background";
  if (source == "motion_blur") return "blur";
  if (source == "contact_error") return "contact";
  if (source == "confused") return "confusion";
  const int object = std::max_element(object_votes.begin(), object_votes.end(),
                                      [](auto& a, auto& b) { return a.second < b.second; })->first;
  if (truth[object].class_name != mapped.class_name) return "confusion";
  for (int j : e.match_of_mapped) {
    if (j == object) return "duplicate";
  }
  return "displaced";
}

inline std::string FalseNegativeCause(int truth_index, const std::vector<objects::MappedObject>& mapped,
                                      const objects::Evaluation& e, const std::vector<objects::MappedObject>& truth,
                                      double match_distance) {
  const objects::MappedObject& t = truth[truth_index];
  std::string cause = "lost";
  for (std::size_t i = 0; i < mapped.size(); ++i) {
    const double d = (mapped[i].position - t.position).head<2>().norm();
    if (mapped[i].class_name == t.class_name && d < 1.0) {
      if (e.match_of_mapped[i] < 0) return "displaced";
      cause = "merged";
    } else if (mapped[i].class_name != t.class_name && d < match_distance && cause == "lost") {
      cause = "relabelled";
    }
  }
  return cause;
}

// --list: one false positive with the same-class observations within 0.4 m of it.
inline void ListFalsePositive(const objects::MappedObject& m, const std::string& cause,
                              const std::vector<LabelledObservation>& labelled,
                              const std::vector<objects::MappedObject>& truth) {
  fmt::print(stderr, "  FP {} {} at ({:.2f}, {:.2f}, {:.2f}) size ({:.2f}, {:.2f}, {:.2f}), {} observations, confidence {:.2f}\n",
             cause, m.class_name, m.position.x(), m.position.y(), m.position.z(), m.size.x(), m.size.y(), m.size.z(),
             m.observations, m.confidence);
  for (const LabelledObservation& l : labelled) {
    if (l.observation.class_name != m.class_name || (l.observation.position - m.position).head<2>().norm() > 0.4) continue;
    fmt::print(stderr, "      frame {} turn {:.2f} rad/s {} object {} at ({:.2f}, {:.2f}) sigma {:.2f}\n", l.frame,
               l.angular_speed, l.source, l.object_id >= 0 ? truth[l.object_id].class_name : "-",
               l.observation.position.x(), l.observation.position.y(),
               std::sqrt(l.observation.covariance.topLeftCorner<2, 2>().trace()));
  }
}

// --list: one false negative with its own-class observations.
inline void ListFalseNegative(int j, const std::string& cause, int detections, int projected,
                              const std::vector<objects::MappedObject>& mapped,
                              const std::vector<LabelledObservation>& labelled,
                              const std::vector<objects::MappedObject>& truth) {
  const objects::MappedObject& t = truth[j];
  fmt::print(stderr, "  FN {} {} at ({:.2f}, {:.2f}, {:.2f}) size ({:.2f}, {:.2f}, {:.2f}): {} own-class detections, "
             "{} projected; nearest same-class mapped {:.2f} m\n", cause, t.class_name, t.position.x(), t.position.y(),
             t.position.z(), t.size.x(), t.size.y(), t.size.z(), detections, projected, NearestSameClass(t, mapped));
  for (const LabelledObservation& l : labelled) {
    if (l.object_id != j || l.observation.class_name != t.class_name) continue;
    fmt::print(stderr, "      frame {} turn {:.2f} rad/s {} err {:.2f} sigma {:.2f}\n", l.frame, l.angular_speed, l.source,
               (l.observation.position - t.position).head<2>().norm(),
               std::sqrt(l.observation.covariance.topLeftCorner<2, 2>().trace()));
  }
}

}  // namespace semnav::benchmark
