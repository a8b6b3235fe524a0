#include "semnav/io/internal/pgm.h"

#include <fmt/format.h>

#include <cctype>
#include <charconv>

#include "semnav/core/error.h"

namespace semnav::io::internal {
namespace {

class HeaderCursor {
 public:
  HeaderCursor(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  [[noreturn]] void Fail(const std::string& message) const {
    throw SemnavError(MakeError(ErrorCode::kParseError, message).WithFile(file_).WithLine(line_));
  }

  // Skips whitespace and '#' comments (to end of line), counting lines.
  void SkipSpace() {
    while (pos_ < bytes_.size()) {
      const char c = bytes_[pos_];
      if (c == '#') {
        while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }

  int ReadNumber(const char* name) {
    SkipSpace();
    std::size_t end = pos_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end])) && bytes_[end] != '#') ++end;
    const std::string_view token = bytes_.substr(pos_, end - pos_);
    if (token.empty()) Fail(fmt::format("header ends before the {}", name));
    int value = 0;
    const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || ptr != token.data() + token.size()) {
      Fail(fmt::format("{}: '{}' is not a number", name, token.substr(0, 20)));
    }
    pos_ = end;
    return value;
  }

  // The single whitespace character that ends the header.
  void EndHeader() {
    if (pos_ >= bytes_.size() || !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      Fail("header must end with one whitespace character after maxval");
    }
    if (bytes_[pos_] == '\n') ++line_;
    ++pos_;
  }

  std::size_t pos() const { return pos_; }
  void Advance(std::size_t n) { pos_ += n; }
  int line() const { return line_; }

 private:
  std::string_view bytes_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
};

}  // namespace

cv::Mat DecodePgm(std::string_view bytes, const std::string& file) {
  HeaderCursor cursor(bytes, file);
  if (bytes.size() < 2 || bytes[0] != 'P' || bytes[1] != '5') {
    std::string magic;
    for (char c : bytes.substr(0, 2)) magic += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
    cursor.Fail(fmt::format("not a binary PGM: magic number '{}', expected 'P5'", magic));
  }
  cursor.Advance(2);
  const int width = cursor.ReadNumber("width");
  const int height = cursor.ReadNumber("height");
  const int maxval = cursor.ReadNumber("maxval");
  if (width <= 0 || height <= 0) cursor.Fail(fmt::format("image size {} x {} must be positive", width, height));
  if (maxval <= 0 || maxval > 255) {
    cursor.Fail(fmt::format("maxval {} is not in 1..255 (16-bit PGM unsupported)", maxval));
  }
  cursor.EndHeader();
  const std::size_t expected = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  const std::size_t available = bytes.size() - cursor.pos();
  if (available < expected) {
    cursor.Fail(fmt::format("truncated pixel data: {} of {} bytes ({} x {})", available, expected, width, height));
  }
  if (available > expected) {
    cursor.Fail(fmt::format("pixel data has {} bytes, {} x {} needs {}", available, width, height, expected));
  }
  cv::Mat image(height, width, CV_8UC1);
  std::memcpy(image.data, bytes.data() + cursor.pos(), expected);
  if (maxval != 255) {
    for (std::size_t i = 0; i < expected; ++i) {
      const int v = std::min<int>(image.data[i], maxval);
      image.data[i] = static_cast<std::uint8_t>((v * 255 + maxval / 2) / maxval);
    }
  }
  return image;
}

std::string EncodePgm(const cv::Mat& image, const std::string& creator) {
  SEMNAV_CHECK(image.type() == CV_8UC1, "EncodePgm needs a CV_8UC1 image");
  std::string out = fmt::format("P5\n# CREATOR: {}\n{} {}\n255\n", creator, image.cols, image.rows);
  for (int r = 0; r < image.rows; ++r) {
    out.append(reinterpret_cast<const char*>(image.ptr<std::uint8_t>(r)), static_cast<std::size_t>(image.cols));
  }
  return out;
}

}  // namespace semnav::io::internal
