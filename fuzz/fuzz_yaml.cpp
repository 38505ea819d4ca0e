// Fuzz target: the strict YAML layer every loader stands on (io/yaml_*.h) on
// arbitrary bytes. The document guards (size, UTF-8, syntax, nesting, one
// document) must turn anything into a document or a one-line
// pathcast::Error; then every typed getter is tried on every node, and what
// they return must be what they promise (finite numbers equal to the text's
// value, 1-based marks, maps without duplicate keys).
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fuzz_check.h"
#include "io/diagnostics.h"
#include "io/yaml_document.h"
#include "io/yaml_map.h"
#include "io/yaml_node.h"
#include "io/yaml_suggest.h"

namespace {

using namespace pathcast;
using io::YamlMap;
using io::YamlNode;

// The input being walked: every error must point into it.
std::string_view g_text;

template <class F>
bool accepts(const char* what, F&& f) {
  return pathcast::fuzz::accepts(what, std::forward<F>(f), g_text);
}

constexpr std::array<std::string_view, 6> kNames = {"camera-path", "position", "look_at",
                                                    "fov_deg",     "keys",     "t"};

void check_mark(const YamlNode& n) {
  const SourceMark m = n.mark();
  PATHCAST_FUZZ_CHECK(m.line >= 0 && m.column >= 0 && (m.line > 0) == (m.column > 0),
                      "bad mark for " + n.field());
}

void try_scalar(const YamlNode& n) {
  accepts("number", [&] {
    const double v = n.number();
    PATHCAST_FUZZ_CHECK(std::isfinite(v), "number() returned a non-finite value");
    // The value the text denotes (strtod reads every YAML 1.2 decimal).
    const std::string& s = n.yaml().Scalar();
    PATHCAST_FUZZ_CHECK(std::strtod(s.c_str(), nullptr) == v, "number() differs from the text '" + s + "'");
  });
  accepts("number>0", [&] { n.number([](double v) { return v > 0; }, "a number > 0"); });
  accepts("integer", [&] {
    const std::int64_t v = n.integer();
    PATHCAST_FUZZ_CHECK(std::strtoll(n.yaml().Scalar().c_str(), nullptr, 10) == v,
                        "integer() differs from its text");
  });
  accepts("boolean", [&] { n.boolean(); });
  accepts("text", [&] { n.text(); });
  accepts("choice", [&] {
    const std::size_t i = n.choice(kNames);
    PATHCAST_FUZZ_CHECK(i < kNames.size() && kNames[i] == n.yaml().Scalar(),
                        "choice() returned another name");
  });
}

// Aliases can make a small text a huge (DAG-shaped) tree: `budget` bounds
// the nodes visited so the target measures the library, not the walk.
void walk(const YamlNode& n, int& budget) {
  if (--budget < 0) return;
  check_mark(n);
  const std::string described = n.describe();
  PATHCAST_FUZZ_CHECK(described.find('\n') == std::string::npos, "describe() is not one line: " + described);
  io::Diagnostics diagnostics;
  n.warn(diagnostics, "fuzz");
  PATHCAST_FUZZ_CHECK(io::format_warning(diagnostics.warnings().at(0)).find('\n') == std::string::npos,
                      "a warning is not one line");

  try_scalar(n);
  accepts("numbers<3>", [&] {
    for (double v : n.numbers<3>())
      PATHCAST_FUZZ_CHECK(std::isfinite(v), "numbers<3>() gave a non-finite value");
  });
  accepts("numbers<4>", [&] { n.numbers<4>([](double v) { return v >= 0; }, "a number >= 0"); });

  std::vector<YamlNode> children;
  accepts("items", [&] { children = n.items(); });
  if (n.is_map()) {
    // Every key allowed: only duplicates and non-scalar keys can fail.
    std::vector<std::string> names;
    for (auto it = n.yaml().begin(); it != n.yaml().end(); ++it)
      if (it->first.IsScalar()) names.push_back(it->first.Scalar());
    const std::vector<std::string_view> allowed(names.begin(), names.end());
    accepts("map", [&] {
      const YamlMap map(n, allowed);
      const std::vector<std::string_view> keys = map.keys();
      PATHCAST_FUZZ_CHECK(std::set<std::string_view>(keys.begin(), keys.end()).size() == keys.size(),
                          "YamlMap kept a duplicate key");
      for (std::string_view k : keys) {
        children.push_back(map.get(k));
        const SourceMark m = map.key_mark(k);
        PATHCAST_FUZZ_CHECK(m.line >= 1 && m.column >= 1, "key without a place");
      }
    });
    // A fixed schema: unknown keys and their suggestions.
    accepts("schema map", [&] {
      const YamlMap map(n, kNames);
      for (std::string_view k : kNames) map.find(k);
      map.get("keys");
    });
  }
  for (const YamlNode& c : children) walk(c, budget);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  g_text = text;
  accepts("YamlDocument", [&] {
    const io::YamlDocument doc = io::YamlDocument::parse(text, "fuzz.yaml");
    if (doc.empty()) return;
    int budget = 2000;
    walk(doc.root_map("a map"), budget);
  });
  // Suggestions on arbitrary words (bounded: edit distance is quadratic):
  // only ever one of the candidates, and only a near one.
  const std::string_view word = text.substr(0, 256);
  if (auto near = io::nearest_name(word, kNames)) {
    bool listed = false;
    for (std::string_view name : kNames) listed = listed || name.data() == near->data();
    PATHCAST_FUZZ_CHECK(listed, "nearest_name() returned a name that is not a candidate");
  }
  return 0;
}
