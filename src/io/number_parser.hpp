// Strict parsing of one decimal number, for the instance readers.
#pragma once

#include <optional>
#include <string_view>

namespace tspcn::io {

/// The finite double that `text` spells in full, or nullopt (empty, trailing characters, NaN,
/// infinity, out of range).
std::optional<double> parse_finite_double(std::string_view text);

}  // namespace tspcn::io
