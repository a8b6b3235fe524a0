#pragma once

// Per-class presentation: the colour of a class on the semantic map (seed 000 fig. 5: "different
// kinds of objects are represented by different colors"). Typical sizes: projection/class_priors.h.

#include <opencv2/core.hpp>
#include <string>

namespace semnav::objects {

// BGR colour of a class: a fixed palette for common indoor COCO classes, else a stable hash colour.
cv::Scalar ClassColor(const std::string& class_name);

}  // namespace semnav::objects
