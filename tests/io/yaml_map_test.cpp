#include "io/yaml_map.h"

#include <gtest/gtest.h>

#include <string>

#include "expect_error.h"
#include "io/yaml_document.h"

using namespace pathcast;
using namespace pathcast::io;
using pathcast::testing::throws_error;

namespace {

YamlMap read(const std::string& text, std::initializer_list<std::string_view> allowed) {
  static std::vector<YamlDocument> keep;
  keep.push_back(YamlDocument::parse(text, "m.yaml"));
  return YamlMap(keep.back().root_map("a map"), allowed);
}

}  // namespace

TEST(YamlMap, FindsKeysAndNamesChildren) {
  const YamlMap m = read("a: 1\nb:\n  c: 2\n", {"a", "b"});
  EXPECT_TRUE(m.has("a"));
  EXPECT_FALSE(m.has("z"));
  EXPECT_EQ(m.get("a").number(), 1.0);
  const YamlMap b(m.get("b"), {"c"});
  EXPECT_EQ(b.get("c").field(), "b.c");
  EXPECT_EQ(b.get("c").number(), 2.0);
  EXPECT_EQ(m.key_mark("b").line, 2);
  EXPECT_EQ(m.key_mark("b").column, 1);
  ASSERT_EQ(m.keys().size(), 2u);
  EXPECT_EQ(m.keys()[1], "b");
}

TEST(YamlMap, DuplicateKeyIsReportedAtItsSecondOccurrence) {
  // yaml-cpp would silently keep the first value.
  EXPECT_TRUE(throws_error(
      [] {
        read("a: 1\nb: 2\na: 3\n", {"a", "b"});
      },
      ExitCode::DataError, "m.yaml:3:1", {"duplicate key 'a'", "first given at line 1, column 1"}));
  EXPECT_TRUE(throws_error(
      [] {
        read("{a: 1, b: 2, a: 3}", {"a", "b"});
      },
      ExitCode::DataError, "m.yaml:1:14", {"duplicate key 'a'"}));
  // Nested maps name their path.
  EXPECT_TRUE(throws_error(
      [] {
        const YamlMap m = read("x:\n  p: 1\n  p: 2\n", {"x"});
        YamlMap(m.get("x"), {"p"});
      },
      ExitCode::DataError, "m.yaml:3:3", {"x: duplicate key 'p'"}));
}

TEST(YamlMap, UnknownKeySuggestsTheNearestName) {
  EXPECT_TRUE(throws_error(
      [] {
        read("postion: [0, 0, 0]\n", {"t", "position"});
      },
      ExitCode::DataError, "m.yaml:1:1", {"unknown key 'postion' (did you mean 'position'?)"}));
  EXPECT_TRUE(throws_error(
      [] {
        read("a: 1\nzzz: 2\n", {"a", "b"});
      },
      ExitCode::DataError, "m.yaml:2:1", {"unknown key 'zzz' (expected one of a, b)"}));
}

TEST(YamlMap, ProblemsComeInDocumentOrder) {
  // The unknown key on line 1 comes before the duplicate on line 3.
  EXPECT_TRUE(throws_error([] { read("q: 1\na: 1\na: 2\n", {"a"}); }, ExitCode::DataError, "m.yaml:1:1",
                           {"unknown key 'q'"}));
}

TEST(YamlMap, NonScalarKeysAndNonMaps) {
  EXPECT_TRUE(throws_error([] { read("? [1, 2]\n: 3\n", {"a"}); }, ExitCode::DataError, "m.yaml:1:3",
                           {"expected a key name, found a list of 2 items"}));
  EXPECT_TRUE(throws_error(
      [] {
        const YamlMap m = read("a: [1]\n", {"a"});
        YamlMap(m.get("a"), {"x"});
      },
      ExitCode::DataError, "m.yaml:1:4", {"a: expected a map, found a list of 1 item"}));
}

TEST(YamlMap, MissingRequiredKeyIsReportedAtTheMap) {
  const YamlMap m = read("x:\n  p: 1\n", {"x"});
  const YamlMap x(m.get("x"), {"p", "q"});
  EXPECT_TRUE(
      throws_error([&] { x.get("q"); }, ExitCode::DataError, "m.yaml:2:3", {"x: missing required key 'q'"}));
}

TEST(YamlMap, KeyNamesInMessagesAreOneLine) {
  // A quoted key may hold any character; the message quotes it printably
  // (found by fuzzing: a key with CRs made a multi-line error).
  EXPECT_TRUE(throws_error([] { read("\"po\\rs\": 1\n", {"position"}); }, ExitCode::DataError, "m.yaml:1:1",
                           {"unknown key 'po\\x0ds'"}));
  EXPECT_TRUE(throws_error([] { read("\"a\\nb\": 1\n\"a\\nb\": 2\n", {"a\nb"}); }, ExitCode::DataError,
                           "m.yaml:2:1", {"duplicate key 'a\\x0ab'"}));
}

TEST(YamlMap, FieldNamesOfChildrenAreOneLine) {
  // Loaders whose keys are names the user picks report errors below them
  // under the key's name: printable, like every quoted text.
  const YamlMap m = read("\"my\\nlamp\": {}\n", {"my\nlamp"});
  EXPECT_EQ(m.get("my\nlamp").field(), "my\\x0alamp");
  EXPECT_TRUE(throws_error([&] { m.get("my\nlamp").number(); }, ExitCode::DataError, "m.yaml:1:13",
                           {"my\\x0alamp: expected a finite number"}));
}
