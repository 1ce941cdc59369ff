// libFuzzer target: the problem JSON reader on any bytes; InputError is the only way to refuse.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tspcn/problem.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const tspcn::Problem problem = tspcn::read_problem(in, "fuzz.json");
    if (problem.instance.size() == 0) __builtin_trap();
  } catch (const tspcn::InputError&) {
  }
  return 0;
}
