// Line numbers of a JSON document's top-level keys and of its "targets" elements (internal), so
// that messages about a problem file can name the line.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace tspcn::io {

struct JsonLines {
  std::map<std::string, int> keys;  ///< top-level key -> line of the key
  std::vector<int> targets;         ///< line where each element of "targets" starts
};

/// Scans the text (assumed to be valid JSON; on invalid text the lines found so far).
JsonLines find_json_lines(const std::string& text);

/// The 1-based line of a byte offset.
int line_of_offset(const std::string& text, std::size_t offset);

}  // namespace tspcn::io
