// File: listen_address.h
// The --listen flag, checked before gRPC sees it: gRPC takes the port modulo
// 65536 (127.0.0.1:99999 listened on 34463) and resolves whatever else it is
// given, so a typo would quietly listen somewhere else.
#pragma once

#include <string>

#include "absl/status/status.h"

namespace bicameral {

// OK for HOST:PORT with PORT a decimal number in [0, 65535] (0 picks a free
// port) and HOST an IPv4 address, a bracketed IPv6 address ([::1]) or a DNS
// name (letters, digits, '-' and '.'), or for unix:PATH. Otherwise
// InvalidArgument quoting the flag and saying what is wrong.
absl::Status check_listen_address(const std::string& address);

}  // namespace bicameral
