// File: file_bytes.h
// Whole-file reads and writes for the path overloads of the readers and
// writers, with errors that name the path.
#pragma once

#include <functional>
#include <ostream>
#include <string>

#include "absl/status/status.h"
#include "absl/status/statusor.h"

namespace bicameral {

// The bytes of the file; NotFound if it does not exist, another code from
// errno if it cannot be read.
absl::StatusOr<std::string> read_file_bytes(const std::string& path);

// Opens `path` for writing, runs `write` on it and flushes; the I/O error,
// with the path, if opening or writing fails.
absl::Status write_file_with(const std::string& path, const std::function<absl::Status(std::ostream&)>& write);

}  // namespace bicameral
