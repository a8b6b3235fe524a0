#pragma once

// sensor_msgs/Image, CameraInfo and vision_msgs/Detection2D equivalents. Images hold a cv::Mat;
// depth images are CV_32FC1 metres (REP-118: 0 or NaN = no depth) or CV_16UC1 with a scale.

#include <array>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "semnav/messages/header.h"

namespace semnav::msg {

struct Image {
  Header header;            // frame_id: the camera's optical frame
  std::string encoding;     // "bgr8", "rgb8", "mono8"
  cv::Mat data;
  int height() const { return data.rows; }
  int width() const { return data.cols; }
};

struct DepthImage {
  Header header;
  cv::Mat depth_m;          // CV_32FC1, metres along the optical z axis; 0 = no depth
  int height() const { return depth_m.rows; }
  int width() const { return depth_m.cols; }
};

struct CameraInfo {
  Header header;
  int height = 0;
  int width = 0;
  std::string distortion_model = "plumb_bob";
  std::vector<double> d;                  // k1, k2, p1, p2, k3
  std::array<double, 9> k{};              // row-major intrinsic matrix
  std::array<double, 9> r{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 12> p{};
};

// vision_msgs/BoundingBox2D in pixels: centre and size.
struct BoundingBox2D {
  double center_x = 0.0;
  double center_y = 0.0;
  double size_x = 0.0;
  double size_y = 0.0;
  double min_x() const { return center_x - 0.5 * size_x; }
  double min_y() const { return center_y - 0.5 * size_y; }
  double max_x() const { return center_x + 0.5 * size_x; }
  double max_y() const { return center_y + 0.5 * size_y; }
  double area() const { return size_x * size_y; }
  static BoundingBox2D FromXywh(double x, double y, double w, double h) { return {x + 0.5 * w, y + 0.5 * h, w, h}; }
};

// vision_msgs/Detection2D with a single hypothesis (the one semnav keeps after NMS).
struct Detection2D {
  Header header;
  BoundingBox2D bbox;
  int class_id = -1;          // COCO-80 contiguous index (0 = person ... 79 = toothbrush)
  std::string class_name;     // official COCO name ("tv", "couch", "dining table" ...)
  double score = 0.0;         // in [0, 1]
  std::string text;           // optional: text read on the object (door plates)
};

}  // namespace semnav::msg
