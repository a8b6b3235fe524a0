#pragma once

// Per-class presentation and priors: the colour of a class on the semantic map (seed 000 fig. 5:
// "different kinds of objects are represented by different colors") and a typical footprint used
// when a projector measures no extent (depth lookup, monocular ray).

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>

namespace semnav::objects {

// BGR colour of a class: a fixed palette for common indoor COCO classes, else a stable hash colour.
cv::Scalar ClassColor(const std::string& class_name);

// Typical size (x along the object's yaw, y, z) of a COCO class, metres; 0.4 m cube when unknown.
Eigen::Vector3d DefaultClassSize(const std::string& class_name);

}  // namespace semnav::objects
