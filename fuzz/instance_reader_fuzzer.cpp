// libFuzzer target: the benchmark-format readers (Mennell, Behdani, native CSV) on any bytes. The
// first byte chooses the flags (--3d, --no-depot, --radius 1.5, --open); InputError is the only
// way to refuse.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tspcn/io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  tspcn::ReadOptions options;
  options.three_d = data[0] & 1;
  options.no_depot = data[0] & 2;
  if (data[0] & 4) options.radius = 1.5;
  options.open = data[0] & 8;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try {
    const tspcn::Instance instance = tspcn::read_instance(in, "fuzz.cetsp", options);
    if (instance.size() == 0) __builtin_trap();  // a read instance has targets
  } catch (const tspcn::InputError&) {
  }
  return 0;
}
