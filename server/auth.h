// File: auth.h
// Optional bearer-token check: with --token_file, every call must carry
// "authorization: Bearer <token>" metadata. gRPC 1.51's server interceptors
// cannot fail a call before the handler runs, and its AuthMetadataProcessor
// needs secure credentials, so each handler asks this first (one line).
#pragma once

#include <optional>
#include <string>

#include <grpcpp/server_context.h>

#include "absl/status/statusor.h"

namespace bicameral {

class TokenAuth {
 public:
  // No token: every call is allowed.
  TokenAuth() = default;
  // Reads the token (first line, trimmed) from a file; NotFound/InvalidArgument.
  static absl::StatusOr<TokenAuth> from_file(const std::string& path);

  // Unauthenticated when the metadata is missing or wrong.
  absl::Status check(const grpc::ServerContext& context) const;
  bool enabled() const { return token_.has_value(); }

 private:
  std::optional<std::string> token_;
};

}  // namespace bicameral
