#pragma once
// Suggestions for misspelt names (problem names, scene keys).

#include <span>
#include <string>
#include <string_view>

namespace odeval::json_input {

// Levenshtein distance (insertions, deletions, substitutions).
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

// The closest candidate when it is close enough to be a likely typo
// (distance <= max(2, |word| / 3)), else empty.
[[nodiscard]] std::string_view closest_name(std::string_view word, std::span<const std::string_view> candidates);

// "; did you mean 'x'?" or "".
[[nodiscard]] std::string did_you_mean(std::string_view word, std::span<const std::string_view> candidates);

// "a, b, c".
[[nodiscard]] std::string join_names(std::span<const std::string_view> names, std::string_view separator = ", ");

}  // namespace odeval::json_input
