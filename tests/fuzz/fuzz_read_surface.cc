// libFuzzer: the OpenMesh-backed readers behind our byte checks. The first
// byte picks the format, the rest is the file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/read_surface.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  static const char* const kFormats[] = {"stl", "obj", "off", "ply", "msh"};
  const char* format = kFormats[data[0] % 5];
  (void)bicameral::read_surface_bytes(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), format);
  return 0;
}
