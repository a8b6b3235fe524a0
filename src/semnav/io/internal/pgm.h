#pragma once

// Binary PGM (P5, 8 bit) read and write. Hand-rolled rather than cv::imread because map files need
// precise, line-numbered errors (cv::imread returns an empty Mat for every problem) and map_saver's
// exact header bytes.

#include <opencv2/core.hpp>
#include <filesystem>
#include <string>
#include <string_view>

namespace semnav::io::internal {

// Parses a P5 file's bytes into a CV_8UC1 Mat (row 0 = first image row = top). `file` names the
// file in errors: "<file>:<line>: <problem>" (line = header line; pixel data counts as the line
// after the header). Throws SemnavError. maxval must be 1..255; pixels are rescaled to 0..255 when
// maxval < 255 (as SDL_image, which map_server uses, does).
cv::Mat DecodePgm(std::string_view bytes, const std::string& file);

// "P5\n# CREATOR: <creator>\n<w> <h>\n255\n" + row-major pixels of a CV_8UC1 Mat.
std::string EncodePgm(const cv::Mat& image, const std::string& creator);

}  // namespace semnav::io::internal
