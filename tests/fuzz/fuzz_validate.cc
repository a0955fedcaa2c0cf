// libFuzzer: the request validators on arbitrary surfaces and sizings.
#include "core/validate/validate_sizing.h"
#include "core/validate/validate_surface.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bicameral::fuzz::Bytes in(data, size);
  const bicameral::Surface surface = bicameral::fuzz::surface_from(in, in.next() % 2);
  const bicameral::SizingRequest sizing = bicameral::fuzz::sizing_from(in);
  (void)bicameral::validate_surface(surface, {});
  (void)bicameral::validate_sizing(sizing);
  return 0;
}
