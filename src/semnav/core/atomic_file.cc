#include "semnav/core/atomic_file.h"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

namespace semnav {
namespace {

std::filesystem::path TemporaryPathFor(const std::filesystem::path& path) {
  static std::atomic<int> counter{0};
  const std::string name = fmt::format(".{}.tmp-{}-{}{}", path.stem().string(), ::getpid(), counter++,
                                       path.extension().string());
  return path.parent_path() / name;
}

Status EnsureParent(const std::filesystem::path& path) {
  const auto parent = path.parent_path();
  if (parent.empty()) return Status::Ok();
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) {
    return MakeError(ErrorCode::kIoError, "cannot create folder: " + ec.message()).WithFile(parent.string());
  }
  return Status::Ok();
}

}  // namespace

Status WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  return WriteFileAtomically(path, [&](const std::filesystem::path& temporary) -> Status {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      return MakeError(ErrorCode::kIoError, std::string("cannot open for writing: ") + std::strerror(errno))
          .WithFile(path.string());
    }
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) return MakeError(ErrorCode::kIoError, "write failed").WithFile(path.string());
    return Status::Ok();
  });
}

Status WriteFileAtomically(const std::filesystem::path& path,
                           const std::function<Status(const std::filesystem::path& temporary)>& writer) {
  if (Status s = EnsureParent(path); !s.ok()) return s;
  const std::filesystem::path temporary = TemporaryPathFor(path);
  std::error_code ec;
  Status status;
  try {
    status = writer(temporary);
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
  if (!status.ok()) {
    std::filesystem::remove(temporary, ec);
    return status;
  }
  if (!std::filesystem::exists(temporary, ec)) {
    return MakeError(ErrorCode::kIoError, "writer produced no file").WithFile(path.string());
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    return MakeError(ErrorCode::kIoError, "cannot rename temporary file: " + ec.message()).WithFile(path.string());
  }
  return Status::Ok();
}

Result<std::string> ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return MakeError(ErrorCode::kNotFound, std::string("cannot open: ") + std::strerror(errno)).WithFile(path.string());
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return MakeError(ErrorCode::kIoError, "read failed").WithFile(path.string());
  return buffer.str();
}

}  // namespace semnav
