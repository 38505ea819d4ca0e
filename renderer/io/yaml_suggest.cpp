#include "io/yaml_suggest.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <vector>

namespace pathcast::io {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rolling rows of the Damerau (OSA) table.
  const std::size_t n = b.size();
  std::vector<std::size_t> before(n + 1), prev(n + 1), cur(n + 1);
  for (std::size_t j = 0; j <= n; ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= n; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[n];
}

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

std::optional<std::string_view> nearest_name(std::string_view word,
                                             std::span<const std::string_view> candidates) {
  if (word.empty()) return std::nullopt;
  const std::string w = lower(word);
  std::optional<std::string_view> best;
  std::size_t best_score = std::numeric_limits<std::size_t>::max();
  for (std::string_view c : candidates) {
    const std::string lc = lower(c);
    // Ranked by edit distance; a long-enough prefix ("fov" for "fov_deg")
    // qualifies even when its distance is beyond the limit.
    const std::size_t score = edit_distance(w, lc);
    const std::size_t limit = std::max<std::size_t>(1, std::max(w.size(), lc.size()) / 3);
    const bool prefix = std::min(w.size(), lc.size()) >= 3 && (lc.starts_with(w) || w.starts_with(lc));
    if (score > limit && !prefix) continue;
    if (score < best_score) {
      best_score = score;
      best = c;
    }
  }
  return best;
}

std::string join_names(std::span<const std::string_view> names, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += separator;
    out += names[i];
  }
  return out;
}

}  // namespace pathcast::io
