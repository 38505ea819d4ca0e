#include "base/error.h"

namespace pathcast {

std::string to_string(const SourceMark& mark) {
  if (mark.file.empty()) return {};
  if (mark.line <= 0) return mark.file;
  return mark.file + ":" + std::to_string(mark.line) + ":" + std::to_string(mark.column);
}

namespace {
std::string compose(const SourceMark& where, const std::string& message) {
  const std::string place = to_string(where);
  return place.empty() ? message : place + ": " + message;
}
}  // namespace

Error::Error(ExitCode code, SourceMark where, const std::string& message)
    : std::runtime_error(compose(where, message)), code_(code), where_(std::move(where)), message_(message) {}

Error::Error(ExitCode code, const std::string& message) : Error(code, SourceMark{}, message) {}

std::string Error::formatted() const { return what(); }

void throw_data_error(const SourceMark& where, const std::string& message) {
  throw Error(ExitCode::DataError, where, message);
}

void throw_usage_error(const std::string& message) { throw Error(ExitCode::Usage, message); }

}  // namespace pathcast
