#include "semnav/io/png.h"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <memory>
#include <string>

#include "semnav/core/atomic_file.h"

namespace semnav::io {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// libpng reports errors by longjmp; the message is kept here so the Status can carry it.
struct ErrorSink {
  std::string message;
};

void OnPngError(png_structp png, png_const_charp message) {
  static_cast<ErrorSink*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

int ColourType(int channels) {
  switch (channels) {
    case 1: return PNG_COLOR_TYPE_GRAY;
    case 3: return PNG_COLOR_TYPE_RGB;
    case 4: return PNG_COLOR_TYPE_RGB_ALPHA;
    default: return -1;
  }
}

// Everything between png_create_write_struct and png_destroy_write_struct, kept free of C++
// objects with destructors because libpng leaves it by longjmp on error.
bool EncodeRows(png_structp png, png_infop info, std::FILE* file, const cv::Mat& image, int bit_depth,
                const PngOptions& options) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows), bit_depth,
               ColourType(image.channels()), PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Fast: no row filter and zlib's default strategy, whose fast levels find the repeats in flat-shaded
  // colour rows and quantised depth directly. Measured on simulator frames against the Sub filter
  // with zlib's run-length strategy (benchmarks/sim_benchmark.cc): 20-30 % less CPU, and 16-bit
  // depth files a third smaller.
  png_set_filter(png, PNG_FILTER_TYPE_BASE, options.adaptive_row_filters ? PNG_ALL_FILTERS : PNG_FILTER_NONE);
  png_set_compression_level(png, options.compression_level);
  png_write_info(png, info);
  if (bit_depth == 16) png_set_swap(png);       // PNG is big-endian; cv::Mat holds native (little-endian) words
  if (image.channels() >= 3) png_set_bgr(png);  // OpenCV's channel order
  for (int row = 0; row < image.rows; ++row) png_write_row(png, image.ptr<png_byte>(row));
  png_write_end(png, info);
  return true;
}

Status EncodeFile(const std::filesystem::path& temporary, const std::filesystem::path& path, const cv::Mat& image,
                  int bit_depth, const PngOptions& options) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(temporary.c_str(), "wb"));
  if (!file) return MakeError(ErrorCode::kIoError, "cannot open the file for writing").WithFile(path.string());
  ErrorSink sink;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, OnPngError, OnPngWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return MakeError(ErrorCode::kIoError, "out of memory for the PNG encoder").WithFile(path.string());
  }
  const bool encoded = EncodeRows(png, info, file.get(), image, bit_depth, options);
  png_destroy_write_struct(&png, &info);
  const bool flushed = std::fflush(file.get()) == 0 && !std::ferror(file.get());
  if (!encoded) return MakeError(ErrorCode::kIoError, "PNG encoder failed: " + sink.message).WithFile(path.string());
  if (!flushed) return MakeError(ErrorCode::kIoError, "cannot write the PNG (disk full?)").WithFile(path.string());
  return Status::Ok();
}

}  // namespace

Status PngOptions::Validate() const {
  if (compression_level < 0 || compression_level > 9) {
    return MakeError(ErrorCode::kInvalidArgument, "compression_level must be 0-9").WithField("compression_level");
  }
  return Status::Ok();
}

Status WritePng(const std::filesystem::path& path, const cv::Mat& image, const PngOptions& options) {
  if (Status s = options.Validate(); !s.ok()) return s;
  int bit_depth = 0;
  if (image.depth() == CV_8U && ColourType(image.channels()) >= 0) bit_depth = 8;
  if (image.depth() == CV_16U && image.channels() == 1) bit_depth = 16;
  if (image.empty() || bit_depth == 0) {
    return MakeError(ErrorCode::kInvalidArgument,
                     "a PNG holds an 8-bit 1/3/4-channel or 16-bit 1-channel image, not this (empty or other type)")
        .WithFile(path.string());
  }
  return WriteFileAtomically(path, [&](const std::filesystem::path& temporary) {
    return EncodeFile(temporary, path, image, bit_depth, options);
  });
}

}  // namespace semnav::io
