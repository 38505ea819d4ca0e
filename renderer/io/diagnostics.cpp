#include "io/diagnostics.h"

namespace pathcast::io {

void Diagnostics::warning(SourceMark where, std::string message) {
  warnings_.push_back({std::move(where), std::move(message)});
}

void Diagnostics::print(std::FILE* out) const {
  for (const auto& d : warnings_) std::fprintf(out, "pathcast: %s\n", format_warning(d).c_str());
}

std::string format_warning(const Diagnostic& d) {
  const std::string place = to_string(d.where);
  return (place.empty() ? std::string() : place + ": ") + "warning: " + d.message;
}

}  // namespace pathcast::io
