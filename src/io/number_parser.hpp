// Strict parsing of one decimal number, for the instance readers.
#pragma once

#include <optional>
#include <string_view>

namespace tspcn::io {

/// The largest magnitude a coordinate, radius or other length of the input may have: squares of
/// differences stay finite (1e308 was read and made every length infinite; found by
/// tests/mutation/run).
inline constexpr double kLargestMagnitude = 1e100;

/// The finite double that `text` spells in full, or nullopt (empty, trailing characters, NaN,
/// infinity, out of range).
std::optional<double> parse_finite_double(std::string_view text);

}  // namespace tspcn::io
