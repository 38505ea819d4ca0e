#include "io/yaml_document.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "expect_error.h"

using namespace pathcast;
using namespace pathcast::io;
using pathcast::testing::throws_error;

namespace {

constexpr std::string_view kWhat = "a test map";

void root_of(const std::string& text, const YamlLimits& limits = {}) {
  YamlDocument::parse(text, "d.yaml", limits).root_map(kWhat);
}

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
  const auto dir = std::filesystem::path(PATHCAST_BINARY_DIR) / "tests" / "io" / "tmp";
  std::filesystem::create_directories(dir);
  const auto p = dir / (std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << content;
  return p;
}

}  // namespace

TEST(YamlDocument, ReadsAMap) {
  const YamlDocument d = YamlDocument::parse("a: 1\n", "d.yaml");
  EXPECT_FALSE(d.empty());
  EXPECT_TRUE(d.root_map(kWhat).is_map());
  EXPECT_EQ(d.file(), "d.yaml");
}

TEST(YamlDocument, EmptyAndCommentOnly) {
  EXPECT_TRUE(
      throws_error([] { root_of(""); }, ExitCode::DataError, "d.yaml:1:1", {"empty file", "a test map"}));
  EXPECT_TRUE(throws_error([] { root_of("  \n\n"); }, ExitCode::DataError, "d.yaml:1:1", {"empty file"}));
  EXPECT_TRUE(throws_error([] { root_of("# nothing\n  # here\n"); }, ExitCode::DataError, "d.yaml:1:1",
                           {"no YAML content (only comments)"}));
  EXPECT_TRUE(throws_error([] { root_of("---\n"); }, ExitCode::DataError, "d.yaml:1:1", {"empty document"}));
}

TEST(YamlDocument, RootMustBeAMap) {
  EXPECT_TRUE(throws_error([] { root_of("- 1\n- 2\n"); }, ExitCode::DataError, "d.yaml:1:1",
                           {"expected a test map, found a list of 2 items"}));
  EXPECT_TRUE(throws_error([] { root_of("just words\n"); }, ExitCode::DataError, "d.yaml:1:1",
                           {"expected a test map, found 'just words'"}));
}

TEST(YamlDocument, SyntaxErrorsArePlaced) {
  EXPECT_TRUE(throws_error([] { root_of("a: 1\nb: [1, 2\n"); }, ExitCode::DataError, "d.yaml:3:1",
                           {"invalid YAML", "end of sequence flow not found"}));
  EXPECT_TRUE(throws_error([] { root_of("a: 1\n\tb: 2\n"); }, ExitCode::DataError, "d.yaml:2:1",
                           {"invalid YAML", "illegal tab"}));
  EXPECT_TRUE(
      throws_error([] { root_of("a: b: c\n"); }, ExitCode::DataError, "d.yaml:1:5", {"invalid YAML"}));
}

TEST(YamlDocument, DeepNestingIsNamedAsSuch) {
  const std::string deep = "a: " + std::string(1000, '[') + std::string(1000, ']') + "\n";
  EXPECT_TRUE(
      throws_error([&] { root_of(deep); }, ExitCode::DataError, "d.yaml:1:2004", {"nesting too deep"}));
  const std::string block = [] {
    std::string s;
    for (int i = 0; i < 600; ++i) s += std::string(2 * i, ' ') + "a:\n";
    return s;
  }();
  EXPECT_TRUE(
      throws_error([&] { root_of(block); }, ExitCode::DataError, "d.yaml:499:999", {"nesting too deep"}));
  // Well below the limit is fine.
  root_of("a: " + std::string(100, '[') + std::string(100, ']') + "\n");
}

TEST(YamlDocument, BinaryGarbageIsNotText) {
  EXPECT_TRUE(throws_error([] { root_of(std::string("a: 1\nb: x\0y\n", 12)); }, ExitCode::DataError,
                           "d.yaml:2:5", {"not a YAML text file", "byte 0x00"}));
  EXPECT_TRUE(
      throws_error([] { root_of("a: \xff\xfe\n"); }, ExitCode::DataError, "d.yaml:1:4", {"byte 0xff"}));
  EXPECT_TRUE(throws_error([] { root_of("a: \xc0\xaf\n"); }, ExitCode::DataError, "d.yaml:1:4",
                           {"byte 0xc0"}));  // overlong
  EXPECT_TRUE(
      throws_error([] { root_of("a: \x1b[0m\n"); }, ExitCode::DataError, "d.yaml:1:4", {"byte 0x1b"}));
  // UTF-8 text, a BOM and CRLF line ends are fine.
  root_of(
      "\xef\xbb\xbf"
      "a: \"\xc3\xa9t\xc3\xa9\"\r\nb: 1\r\n");
  // Columns count characters, not bytes.
  EXPECT_TRUE(
      throws_error([] { root_of("a: \xc3\xa9\x01\n"); }, ExitCode::DataError, "d.yaml:1:5", {"byte 0x01"}));
}

TEST(YamlDocument, OneDocumentPerFile) {
  EXPECT_TRUE(throws_error([] { root_of("a: 1\n---\nb: 2\n"); }, ExitCode::DataError, "d.yaml:3:1",
                           {"second YAML document", "exactly one"}));
}

TEST(YamlDocument, SizeLimit) {
  YamlLimits small;
  small.max_bytes = 64;
  root_of("a: 1\n", small);
  EXPECT_TRUE(throws_error([&] { root_of("a: " + std::string(100, '1') + "\n", small); }, ExitCode::DataError,
                           "d.yaml", {"file too large", "limit"}));
  const auto p = temp_file("big.yaml", "a: " + std::string(100, '1') + "\n");
  EXPECT_TRUE(throws_error([&] { YamlDocument::load_file(p.string(), small); }, ExitCode::DataError,
                           p.string(), {"file too large"}));
  std::filesystem::remove(p);
}

TEST(YamlDocument, MissingOrUnreadableFileIsNoInput) {
  EXPECT_TRUE(throws_error([] { YamlDocument::load_file("/nonexistent/dir/p.yaml"); }, ExitCode::NoInput,
                           "/nonexistent/dir/p.yaml", {"cannot open", "No such file"}));
  const auto dir = std::filesystem::path(PATHCAST_BINARY_DIR);
  EXPECT_TRUE(throws_error([&] { YamlDocument::load_file(dir.string()); }, ExitCode::NoInput, dir.string(),
                           {"is a directory"}));
}

TEST(YamlDocument, LoadsAFile) {
  const auto p = temp_file("ok.yaml", "a: [1, 2]\n");
  const YamlDocument d = YamlDocument::load_file(p.string());
  EXPECT_EQ(d.file(), p.string());
  EXPECT_EQ(d.root_map(kWhat).mark().file, p.string());
  std::filesystem::remove(p);
}

TEST(YamlDocument, StrayCommaOutsideAFlowCollectionIsAnErrorNotAHang) {
  // yaml-cpp 0.7's LoadAll never returns on these (its parser stops at the
  // ',' and yields empty documents until memory runs out; found by fuzzing).
  EXPECT_TRUE(
      throws_error([] { root_of(","); }, ExitCode::DataError, "d.yaml:1:1", {"',' outside a [ ] list"}));
  EXPECT_TRUE(throws_error([] { root_of("[1, 2],"); }, ExitCode::DataError, "d.yaml:1:7", {"',' outside"}));
  EXPECT_TRUE(throws_error([] { root_of("{a: 1},\n"); }, ExitCode::DataError, "d.yaml:1:7", {"',' outside"}));
  EXPECT_TRUE(
      throws_error([] { root_of("- a\n, b\n"); }, ExitCode::DataError, "d.yaml:2:1", {"',' outside"}));
  // After a second document, that document is reported (and nothing hangs).
  EXPECT_TRUE(throws_error([] { root_of("a: 1\n---\n- b\n,\n"); }, ExitCode::DataError, "d.yaml:3:1",
                           {"a second YAML document"}));
}

TEST(YamlDocument, AnErrorPastTheEndIsAtTheEndOfTheLastLine) {
  // yaml-cpp reads an escape's hex digits ahead, past the end of the text,
  // and marks its error there, on a line that does not exist.
  EXPECT_TRUE(throws_error([] { root_of("a: 1\nb: \"\\U0\n"); }, ExitCode::DataError, "d.yaml:2:8", {"hex"}));
  EXPECT_TRUE(throws_error([] { root_of("a: 1\nb: \"\\U0"); }, ExitCode::DataError, "d.yaml:2:8", {"hex"}));
}
