#include "base/text_mark.h"

namespace pathcast {

SourceMark mark_at_offset(const std::string& file, std::string_view text, std::size_t offset) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++column;  // a character starts here, not a UTF-8 continuation byte
    }
  }
  return {file, line, column};
}

}  // namespace pathcast
