// Helpers shared by the tests: tiny instances built in code and paths to data files.
#pragma once

#include <string>
#include <vector>

#include "tspcn/instance.hpp"

namespace tspcn::testing {

inline std::string data_path(const std::string& name) {
  return std::string(TSPCN_TEST_DATA) + "/" + name;
}
inline std::string shared_path(const std::string& name) {
  return std::string(TSPCN_SHARED_DIR) + "/" + name;
}

/// Disks given as {x, y, r} rows, 2D, no depot.
inline Instance disks(const std::vector<std::vector<double>>& rows) {
  std::vector<Target> t;
  for (const auto& r : rows) t.push_back({{r[0], r[1], 0.0}, r[2], false});
  return Instance(t, 2, "test");
}

}  // namespace tspcn::testing
