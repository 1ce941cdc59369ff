// libFuzzer target: the readers of --initial-tour, the solution JSON of a benchmark instance and
// the routes solution of a problem JSON, on any bytes (written to a file: both read a path). The
// ids read must be targets, each at most once; InputError is the only way to refuse.
#include <unistd.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tspcn/io.hpp"
#include "tspcn/problem.hpp"

namespace {

const char* kInstance = "//Depot: 0, 0, 0\n1 2 0 0.5\n4 5 0 0.5\n7 1 0 1\n3 8 0 0.7\n9 9 0 0.3\n";
const char* kProblem =
    R"({"dimension": 2, "start": [0, 0], "closed": false, "targets": [)"
    R"({"type": "disk", "center": [1, 2], "radius": 0.5}, {"type": "point", "at": [4, 5]},)"
    R"({"type": "polygon", "vertices": [[6, 6], [7, 6], [7, 7]]}]})";

// The ids read are targets of the instance, each at most once (solve() checks that all are there).
void check_ids(std::vector<int> order, std::size_t size) {
  std::sort(order.begin(), order.end());
  for (std::size_t i = 0; i < order.size(); ++i)
    if (order[i] < 0 || order[i] >= static_cast<int>(size) || (i > 0 && order[i] == order[i - 1]))
      __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static std::istringstream instance_text(kInstance), problem_text(kProblem);
  static const tspcn::Instance instance = tspcn::read_instance(instance_text, "fuzz.cetsp");
  static const tspcn::Problem problem = tspcn::read_problem(problem_text, "fuzz.json");
  static const std::string path = "/tmp/tspcn-fuzz-solution-" + std::to_string(getpid()) + ".json";
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), size);
  try {
    check_ids(tspcn::read_solution_json(path, instance).order, instance.size());
  } catch (const tspcn::InputError&) {
  }
  try {
    check_ids(tspcn::read_routes_order(path, problem), problem.instance.size());
  } catch (const tspcn::InputError&) {
  }
  return 0;
}
