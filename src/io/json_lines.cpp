#include "io/json_lines.hpp"

#include <algorithm>

namespace tspcn::io {

int line_of_offset(const std::string& text, std::size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

JsonLines find_json_lines(const std::string& text) {
  JsonLines out;
  int line = 1, depth = 0;
  bool in_targets = false, expect_element = false;
  std::string last_string;
  bool last_was_key = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (in_targets && depth == 2 && expect_element && c != ']') {
      out.targets.push_back(line);
      expect_element = false;
    }
    if (c == '"') {
      const int start_line = line;
      std::string s;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size())
          s += text[++i];
        else
          s += text[i];
        if (text[i] == '\n') ++line;
      }
      // A key at depth 1 is a string followed by ':'.
      std::size_t j = i + 1;
      while (j < text.size() &&
             (text[j] == ' ' || text[j] == '\t' || text[j] == '\r' || text[j] == '\n'))
        ++j;
      last_was_key = j < text.size() && text[j] == ':';
      if (last_was_key && depth == 1) {
        out.keys.emplace(s, start_line);
        last_string = s;
      }
      continue;
    }
    if (c == '{' || c == '[') {
      ++depth;
      if (c == '[' && depth == 2 && last_string == "targets" && last_was_key) {
        in_targets = true;
        expect_element = true;
      }
      last_was_key = false;
      continue;
    }
    if (c == '}' || c == ']') {
      if (depth == 2 && in_targets && c == ']') in_targets = false;
      --depth;
      continue;
    }
    if (c == ':') continue;  // between a key and its value
    if (c == ',' && in_targets && depth == 2) expect_element = true;
    last_was_key = false;
  }
  return out;
}

}  // namespace tspcn::io
