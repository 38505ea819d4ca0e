#include "interop/json_input.h"

#include <sys/stat.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include "base/error.h"
#include "base/format.h"
#include "base/text_mark.h"

namespace pathcast::interop {

std::string read_file_bytes(const std::string& path, std::size_t max_bytes) {
  auto no_input = [&](const std::string& why) {
    throw Error(ExitCode::NoInput, SourceMark{path, 0, 0}, why);
  };
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) no_input(std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) no_input("cannot read: is a directory, expected a file");
  if (static_cast<std::size_t>(st.st_size) > max_bytes)
    throw Error(ExitCode::DataError, SourceMark{path, 0, 0},
                "file too large (" + std::to_string(st.st_size) + " bytes): the limit is " +
                    std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) no_input(std::string("cannot open: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) no_input(std::string("cannot read: ") + std::strerror(errno));
  return bytes;
}

nlohmann::json parse_json(std::string_view text, const std::string& file) {
  try {
    // Depth is bounded by nlohmann's recursive parser only by the stack:
    // refuse absurd nesting before parsing (no glTF or nerfstudio file nests
    // deeper than a handful of levels).
    int depth = 0, max_depth = 0;
    bool in_string = false, escaped = false;
    for (char c : text) {
      if (in_string) {
        if (escaped)
          escaped = false;
        else if (c == '\\')
          escaped = true;
        else if (c == '"')
          in_string = false;
      } else if (c == '"') {
        in_string = true;
      } else if (c == '[' || c == '{') {
        max_depth = std::max(max_depth, ++depth);
      } else if (c == ']' || c == '}') {
        --depth;
      }
    }
    if (max_depth > 256)
      throw Error(ExitCode::DataError, SourceMark{file, 0, 0},
                  "JSON nested deeper than 256 levels: expected a glTF or nerfstudio file");
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // e.byte is the 1-based offset just past the offending character.
    const std::size_t at = e.byte == 0 ? 0 : std::min<std::size_t>(e.byte - 1, text.size());
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 5: syntax error while parsing ..."
    if (auto p = what.find("syntax error"); p != std::string::npos)
      what = what.substr(p);
    else if (auto q = what.rfind(": "); q != std::string::npos)
      what = what.substr(q + 2);
    // The message quotes the bytes last read, which need not be UTF-8.
    throw Error(ExitCode::DataError, mark_at_offset(file, text, at), "invalid JSON: " + valid_utf8(what));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large for a double ("1e400"): nlohmann gives no position.
    std::string what = e.what();
    if (auto p = what.find("number overflow"); p != std::string::npos) what = what.substr(p);
    throw Error(ExitCode::DataError, SourceMark{file, 0, 0}, "invalid JSON: " + valid_utf8(what));
  }
}

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string describe(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::boolean:
      return v.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::string: {
      // dump() escapes control characters; shown() cuts between characters.
      const std::string s = shown(v.dump(), 42);
      return s.back() == '"' ? s : s + "\"";
    }
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return v.dump();
    case nlohmann::json::value_t::object:
      return v.empty() ? "an empty object" : "an object";
    case nlohmann::json::value_t::array:
      return v.empty() ? "an empty array" : "an array of " + std::to_string(v.size());
    default:
      return "a binary value";
  }
}

JsonRef::JsonRef(const nlohmann::json& value, const std::string& file)
    : JsonRef(value, std::make_shared<const std::string>(file), "") {}

JsonRef::JsonRef(const nlohmann::json& value, std::shared_ptr<const std::string> file, std::string pointer)
    : value_(&value), file_(std::move(file)), pointer_(std::move(pointer)) {}

void JsonRef::fail(const std::string& message) const {
  throw Error(ExitCode::DataError, SourceMark{*file_, 0, 0},
              (pointer_.empty() ? std::string("/") : pointer_) + ": " + message);
}

void JsonRef::fail_expected(std::string_view expected) const {
  fail("expected " + std::string(expected) + ", found " + describe(*value_));
}

bool JsonRef::has(std::string_view key) const { return value_->is_object() && value_->contains(key); }

std::optional<JsonRef> JsonRef::find(std::string_view key) const {
  if (!value_->is_object()) fail_expected("an object");
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonRef(*it, file_, pointer_ + "/" + pointer_token(key));
}

JsonRef JsonRef::get(std::string_view key) const {
  if (auto r = find(key)) return *r;
  fail("missing '" + std::string(key) + "'");
}

std::size_t JsonRef::size() const {
  if (!value_->is_array()) fail_expected("an array");
  return value_->size();
}

JsonRef JsonRef::at(std::size_t index) const {
  if (index >= size())
    fail("no element " + std::to_string(index) + " (the array has " + std::to_string(size()) + ")");
  return JsonRef((*value_)[index], file_, pointer_ + "/" + std::to_string(index));
}

std::vector<JsonRef> JsonRef::items() const {
  std::vector<JsonRef> out;
  out.reserve(size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    out.push_back(JsonRef((*value_)[i], file_, pointer_ + "/" + std::to_string(i)));
  return out;
}

double JsonRef::number() const {
  if (!value_->is_number()) fail_expected("a number");
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail_expected("a finite number");
  return v;
}

double JsonRef::number(const std::function<bool(double)>& ok, std::string_view expected) const {
  if (!value_->is_number()) fail_expected(expected);
  const double v = value_->get<double>();
  if (!std::isfinite(v) || !ok(v)) fail("expected " + std::string(expected) + ", found " + shortest(v));
  return v;
}

std::int64_t JsonRef::integer(const std::function<bool(std::int64_t)>& ok, std::string_view expected) const {
  if (value_->is_number_integer() || value_->is_number_unsigned()) {
    if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > INT64_MAX) fail_expected(expected);
    const std::int64_t v = value_->get<std::int64_t>();
    if (ok(v)) return v;
  } else if (value_->is_number_float()) {
    // JavaScript writes 3 as 3 but some tools write 3.0: accept whole floats.
    const double d = value_->get<double>();
    if (std::isfinite(d) && d == std::trunc(d) && std::abs(d) < 9e15 && ok(static_cast<std::int64_t>(d)))
      return static_cast<std::int64_t>(d);
  }
  fail_expected(expected);
}

std::size_t JsonRef::index(std::size_t count, std::string_view what) const {
  const std::string expected =
      count == 0 ? "an index into '" + std::string(what) + "', which is empty"
                 : "an index into '" + std::string(what) + "' (0 to " + std::to_string(count - 1) + ")";
  return static_cast<std::size_t>(
      integer([count](std::int64_t v) { return v >= 0 && static_cast<std::uint64_t>(v) < count; }, expected));
}

std::string JsonRef::string() const {
  if (!value_->is_string()) fail_expected("a string");
  return value_->get<std::string>();
}

bool JsonRef::boolean() const {
  if (!value_->is_boolean()) fail_expected("true or false");
  return value_->get<bool>();
}

std::vector<double> JsonRef::numbers(std::size_t n) const {
  const std::string expected = "an array of " + std::to_string(n) + " numbers";
  if (!value_->is_array() || value_->size() != n) fail_expected(expected);
  std::vector<double> out;
  out.reserve(n);
  for (const JsonRef& item : items()) out.push_back(item.number());
  return out;
}

}  // namespace pathcast::interop
