// Nearest-name suggestions for misspelt keys and enum values
// ("unknown key 'postion' (did you mean 'position'?)").
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace pathcast::io {

// Optimal-string-alignment distance: insertions, deletions, substitutions
// and adjacent transpositions each cost 1 ("postion"→"position" is 1,
// "psoition"→"position" is 1).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate a user most plausibly meant by `word`, or nothing when no
// candidate is close: a case-insensitive match, a prefix of at least 3
// characters either way ("fov"→"fov_deg"), or an edit distance of at most a third of the longer
// name (at least 1). Ties go to the earlier candidate.
std::optional<std::string_view> nearest_name(std::string_view word, std::span<const std::string_view> candidates);

// "a, b, c" — for "expected one of …".
std::string join_names(std::span<const std::string_view> names, std::string_view separator = ", ");

}  // namespace pathcast::io
