// File: file_bytes.cpp
// See file_bytes.h.
#include "core/io/file_bytes.h"

#include <cerrno>
#include <fstream>
#include <sstream>

#include "absl/strings/str_cat.h"

namespace bicameral {

absl::StatusOr<std::string> read_file_bytes(const std::string& path) {
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int e = errno != 0 ? errno : ENOENT;
    return absl::ErrnoToStatus(e, absl::StrCat("cannot open '", path, "'"));
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) return absl::DataLossError(absl::StrCat("cannot read '", path, "'"));
  return std::move(bytes).str();
}

absl::Status write_file_with(const std::string& path, const std::function<absl::Status(std::ostream&)>& write) {
  errno = 0;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    const int e = errno != 0 ? errno : EIO;
    return absl::ErrnoToStatus(e, absl::StrCat("cannot open '", path, "' for writing"));
  }
  absl::Status s = write(out);
  if (!s.ok()) return s;
  out.flush();
  if (!out) return absl::DataLossError(absl::StrCat("cannot write '", path, "'"));
  return absl::OkStatus();
}

}  // namespace bicameral
