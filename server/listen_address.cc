// File: listen_address.cc
#include "server/listen_address.h"

#include <arpa/inet.h>

#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_format.h"

namespace bicameral {
namespace {

absl::Status bad(const std::string& address, const std::string& why, bool show_form = true) {
  return absl::InvalidArgumentError(absl::StrFormat(
      "--listen %s: %s%s", address, why,
      show_form ? " (expected HOST:PORT, e.g. 127.0.0.1:50051, [::1]:50051 or localhost:0)" : ""));
}

// RFC 1123 host name: dot-separated labels of letters, digits and '-', no
// label empty or starting or ending with '-'.
bool is_host_name(const std::string& host) {
  if (host.empty() || host.size() > 253) return false;
  std::size_t label = 0;
  for (std::size_t i = 0; i <= host.size(); ++i) {
    if (i == host.size() || host[i] == '.') {
      if (label == 0 || host[i - 1] == '-' || host[i - label] == '-' || label > 63) return false;
      label = 0;
    } else if (absl::ascii_isalnum(static_cast<unsigned char>(host[i])) || host[i] == '-') {
      ++label;
    } else {
      return false;
    }
  }
  return true;
}

}  // namespace

absl::Status check_listen_address(const std::string& address) {
  if (absl::StartsWith(address, "unix:"))
    return address.size() > 5 ? absl::OkStatus() : bad(address, "unix: needs a socket path");
  std::string host, port;
  if (absl::StartsWith(address, "[")) {
    const auto close = address.find(']');
    if (close == std::string::npos) return bad(address, "the IPv6 address has no closing ']'");
    host = address.substr(1, close - 1);
    if (close + 1 >= address.size() || address[close + 1] != ':') return bad(address, "no :PORT after the IPv6 address");
    port = address.substr(close + 2);
    in6_addr ignored;
    if (inet_pton(AF_INET6, host.c_str(), &ignored) != 1)
      return bad(address, "'" + host + "' is not an IPv6 address");
  } else {
    const auto colon = address.rfind(':');
    if (colon == std::string::npos) return bad(address, "no :PORT");
    host = address.substr(0, colon);
    port = address.substr(colon + 1);
    if (host.empty()) return bad(address, "no host before the port (0.0.0.0 or [::] for every interface)");
    if (host.find(':') != std::string::npos) return bad(address, "an IPv6 address goes in brackets, [::1]:PORT");
    in_addr ignored;
    const bool dotted_digits = host.find_first_not_of("0123456789.") == std::string::npos;
    if (dotted_digits ? inet_pton(AF_INET, host.c_str(), &ignored) != 1 : !is_host_name(host))
      return bad(address, "'" + host + "' is not an IPv4 address or a host name");
  }
  if (port.empty()) return bad(address, "the port is empty");
  if (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos)
    return bad(address, "the port '" + port + "' is not a number from 0 to 65535");
  if (std::stoi(port) > 65535)
    return bad(address, "the port " + port + " is out of range (0 to 65535; 0 picks a free port)", false);
  return absl::OkStatus();
}

}  // namespace bicameral
