// libFuzzer: the MSH 4.1 reader on arbitrary text must return a Surface or
// an error, never crash, hang or allocate without bound.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/read_msh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto result = bicameral::read_msh41(std::string_view(reinterpret_cast<const char*>(data), size));
  if (result.ok() && result->triangles.empty()) __builtin_trap();  // a success must carry triangles
  return 0;
}
