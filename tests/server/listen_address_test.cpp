// --listen is checked before gRPC sees it: gRPC takes a port modulo 65536.
#include "server/listen_address.h"

#include <gtest/gtest.h>

namespace bicameral {
namespace {

TEST(ListenAddress, AcceptsHostPortForms) {
  for (const char* ok : {"127.0.0.1:50051", "127.0.0.1:0", "0.0.0.0:65535", "localhost:0", "[::1]:50051", "[::]:1",
                         "mesher-0.mesher.svc.cluster.local:50051", "unix:/tmp/bicameral.sock"})
    EXPECT_TRUE(check_listen_address(ok).ok()) << ok << ": " << check_listen_address(ok);
}

TEST(ListenAddress, RefusesMalformedOnesSayingWhy) {
  const std::pair<const char*, const char*> cases[] = {
      {"127.0.0.1:99999", "the port 99999 is out of range (0 to 65535"},
      {"127.0.0.1:65536", "out of range"},
      {"127.0.0.1:-1", "is not a number from 0 to 65535"},
      {"127.0.0.1:", "the port is empty"},
      {"127.0.0.1", "no :PORT"},
      {"127.0.0.1:80x", "is not a number"},
      {"localhost:+80", "is not a number"},
      {"127.0.0.300:80", "'127.0.0.300' is not an IPv4 address"},
      {":50051", "no host"},
      {"::1:50051", "in brackets"},
      {"[::1:50051", "no closing ']'"},
      {"[::1]50051", "no :PORT after the IPv6 address"},
      {"[12345::1]:80", "is not an IPv6 address"},
      {"bad_host:80", "is not an IPv4 address or a host name"},
      {"-bad.example:80", "is not an IPv4 address or a host name"},
      {"unix:", "needs a socket path"},
  };
  for (const auto& [address, why] : cases) {
    const absl::Status st = check_listen_address(address);
    EXPECT_EQ(st.code(), absl::StatusCode::kInvalidArgument) << address;
    EXPECT_NE(st.message().find(std::string("--listen ") + address + ": "), std::string::npos) << st;
    EXPECT_NE(st.message().find(why), std::string::npos) << st;
  }
}

}  // namespace
}  // namespace bicameral
