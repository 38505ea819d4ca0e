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

// The candidate a user most plausibly meant by `word` (case-insensitive),
// or nothing when none is close: the smallest edit distance among those at
// most a third of the longer name away (at least 1), or that are a prefix of
// at least 3 characters either way ("fov"→"fov_deg"). Ties go to the earlier
// candidate.
std::optional<std::string_view> nearest_name(std::string_view word,
                                             std::span<const std::string_view> candidates);

// "a, b, c" — for "expected one of …".
std::string join_names(std::span<const std::string_view> names, std::string_view separator = ", ");

}  // namespace pathcast::io
