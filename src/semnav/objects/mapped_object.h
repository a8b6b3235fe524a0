#pragma once

// One object of a semantic map (seed 001 eq. 4: M_hybrid = M_obj + M_grid; this is an element of
// M_obj) and of a ground-truth object list. The objects.json schema (schema_version 1):
//   {"schema_version": 1, "frame": "map", "objects": [{"id", "class", "position": [x, y, z],
//    "size": [sx, sy, sz], "yaw", "confidence", "observations"}]}
// Ground-truth files (sim's ground_truth/objects.json) leave out confidence and observations.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace semnav::objects {

struct MappedObject {
  std::string id;                                      // unique within a map ("chair_3")
  std::string class_name;                              // COCO name
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // map frame, m: the object's centre
  Eigen::Vector3d size = Eigen::Vector3d::Zero();      // m, along the object's x (yaw), y and z
  double yaw = 0.0;                                    // rad, about +z (REP-103)
  double confidence = 1.0;                             // in [0, 1]
  int observations = 0;                                // detections fused into it
};

struct ObjectMapFile {
  int schema_version = 1;
  std::string frame = "map";
  std::vector<MappedObject> objects;
};

}  // namespace semnav::objects
