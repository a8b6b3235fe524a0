#pragma once

// Line-by-line reading of a plain or gzip-compressed text file through zlib. gzopen() reads files
// that are not gzip streams transparently, so one code path serves `.clf` and `.clf.gz`.

#include <zlib.h>

#include <filesystem>
#include <string>
#include <string_view>

namespace semnav::io::internal {

class LineReader {
 public:
  // Throws SemnavError (kNotFound) naming the file when it cannot be opened.
  explicit LineReader(const std::filesystem::path& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  // Reads the next line without its end-of-line characters ("\n" or "\r\n"). Returns false at the
  // end of the file; throws SemnavError (kIoError, with the line number) on a read or inflate error
  // (e.g. a truncated .gz file).
  bool Next(std::string_view* line);
  // 1-based number of the line last returned by Next().
  int line_number() const { return line_number_; }
  // Goes back to the start of the file (used for a first pass over a log).
  void Rewind();
  const std::string& path() const { return path_; }

 private:
  gzFile file_ = nullptr;
  std::string path_;
  std::string buffer_;
  int line_number_ = 0;
};

}  // namespace semnav::io::internal
