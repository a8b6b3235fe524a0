#include "semnav/io/internal/line_reader.h"

#include <cerrno>
#include <cstring>

#include "semnav/core/error.h"

namespace semnav::io::internal {
namespace {
constexpr int kChunk = 1 << 16;
}

LineReader::LineReader(const std::filesystem::path& path) : path_(path.string()) {
  if (std::filesystem::is_directory(path)) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, "cannot open: is a folder").WithFile(path_));
  }
  file_ = gzopen(path_.c_str(), "rb");
  if (file_ == nullptr) {
    throw SemnavError(MakeError(ErrorCode::kNotFound, std::string("cannot open: ") + std::strerror(errno))
                          .WithFile(path_));
  }
  gzbuffer(file_, 1 << 17);
}

LineReader::~LineReader() {
  if (file_ != nullptr) gzclose(file_);
}

bool LineReader::Next(std::string_view* line) {
  buffer_.clear();
  char chunk[kChunk];
  // gzgets stops at a newline or when the chunk is full; long lines take several calls.
  while (true) {
    if (gzgets(file_, chunk, kChunk) == nullptr) break;
    buffer_.append(chunk);
    if (!buffer_.empty() && buffer_.back() == '\n') break;
  }
  int error_number = 0;
  const char* message = gzerror(file_, &error_number);
  if (error_number == Z_BUF_ERROR) {
    // zlib's way of saying the compressed stream ended before its trailer.
    throw SemnavError(
        MakeError(ErrorCode::kIoError, "gzip data is truncated").WithFile(path_).WithLine(line_number_ + 1));
  }
  if (error_number != Z_OK) {
    throw SemnavError(MakeError(ErrorCode::kIoError, std::string("read error: ") + message)
                          .WithFile(path_)
                          .WithLine(line_number_ + 1));
  }
  if (buffer_.empty()) return false;
  ++line_number_;
  std::string_view view(buffer_);
  while (!view.empty() && (view.back() == '\n' || view.back() == '\r')) view.remove_suffix(1);
  *line = view;
  return true;
}

void LineReader::Rewind() {
  gzrewind(file_);
  line_number_ = 0;
}

}  // namespace semnav::io::internal
