// Shared by the fuzz targets of the YAML loaders (camera path, scene, jobs):
// one loader call on the input, and the rule for the warnings it gave.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "io/diagnostics.h"

namespace pathcast::fuzz {

// `parse()` on the input `text` under accepts(): what it loaded, or none
// when it rejected the text (as a user error pointing into `text`).
template <class Parse>
auto load(const char* what, std::string_view text, Parse&& parse) -> std::optional<decltype(parse())> {
  std::optional<decltype(parse())> loaded;
  accepts(
      what, [&] { loaded.emplace(parse()); }, text);
  return loaded;
}

// Every warning is one line (docs/cli.md#messages) and, with `placed`, names
// a place in the input.
inline void check_warnings(const io::Diagnostics& diagnostics, bool placed) {
  for (const io::Diagnostic& d : diagnostics.warnings()) {
    const std::string line = io::format_warning(d);
    PATHCAST_FUZZ_CHECK(line.find('\n') == std::string::npos, "warning is not one line: " + line);
    if (placed)
      PATHCAST_FUZZ_CHECK(d.where.line >= 1 && d.where.column >= 1, "warning without a place: " + line);
  }
}

}  // namespace pathcast::fuzz
