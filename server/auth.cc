// File: auth.cc
#include "server/auth.h"

#include <fstream>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"

namespace bicameral {
namespace {

// Compares without an early exit, so timing does not leak the token.
bool constant_time_equal(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  const std::size_t n = std::max(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
    diff |= static_cast<unsigned char>((i < a.size() ? a[i] : 0) ^ (i < b.size() ? b[i] : 0));
  return diff == 0;
}

}  // namespace

absl::StatusOr<TokenAuth> TokenAuth::from_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return absl::NotFoundError("--token_file " + path + ": cannot open");
  std::string line;
  std::getline(in, line);
  std::string token(absl::StripAsciiWhitespace(line));
  if (token.size() < 16) return absl::InvalidArgumentError("--token_file " + path + ": the token must have at least 16 characters");
  TokenAuth auth;
  auth.token_ = token;
  return auth;
}

absl::Status TokenAuth::check(const grpc::ServerContext& context) const {
  if (!token_) return absl::OkStatus();
  const auto& metadata = context.client_metadata();
  auto it = metadata.find("authorization");
  if (it == metadata.end()) return absl::UnauthenticatedError("missing authorization metadata (Bearer token)");
  const std::string value(it->second.data(), it->second.size());
  if (!absl::StartsWith(value, "Bearer ") || !constant_time_equal(value.substr(7), *token_))
    return absl::UnauthenticatedError("invalid bearer token");
  return absl::OkStatus();
}

}  // namespace bicameral
