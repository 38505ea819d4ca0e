// Where a byte of a text file is, as the messages give it
// (docs/cli.md#messages): the loaders of YAML and JSON both report a parser's
// byte offset this way.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "base/error.h"

namespace pathcast {

// The mark of byte `offset` of `text`, read from `file`: 1-based line and
// column, the column counted in characters, not UTF-8 bytes.
SourceMark mark_at_offset(const std::string& file, std::string_view text, std::size_t offset);

}  // namespace pathcast
