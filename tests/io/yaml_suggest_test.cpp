#include "io/yaml_suggest.h"

#include <gtest/gtest.h>

#include <array>
#include <string_view>

using namespace pathcast::io;

TEST(EditDistance, ClosedCases) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("position", "position"), 0u);
  EXPECT_EQ(edit_distance("postion", "position"), 1u);    // deletion
  EXPECT_EQ(edit_distance("possition", "position"), 1u);  // insertion
  EXPECT_EQ(edit_distance("pisition", "position"), 1u);   // substitution
  EXPECT_EQ(edit_distance("psoition", "position"), 1u);   // adjacent transposition
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("squad", "slerp"), 4u);
  // Symmetric.
  EXPECT_EQ(edit_distance("look_at", "lookat"), edit_distance("lookat", "look_at"));
}

TEST(NearestName, SuggestsTheIntendedKey) {
  constexpr std::array<std::string_view, 6> keys = {"t",       "frame",   "position",
                                                    "look_at", "fov_deg", "quat_wxyz"};
  EXPECT_EQ(nearest_name("postion", keys), "position");
  EXPECT_EQ(nearest_name("lookat", keys), "look_at");
  EXPECT_EQ(nearest_name("Position", keys), "position");  // case
  EXPECT_EQ(nearest_name("fov", keys), "fov_deg");        // prefix
  EXPECT_EQ(nearest_name("quat", keys), "quat_wxyz");
  EXPECT_EQ(nearest_name("frames", keys), "frame");
  EXPECT_FALSE(nearest_name("banana", keys).has_value());
  EXPECT_FALSE(nearest_name("", keys).has_value());
  // Too short to be a meaningful prefix of "position".
  EXPECT_FALSE(nearest_name("po", keys).has_value());
}

TEST(NearestName, PrefersTheCloserCandidate) {
  constexpr std::array<std::string_view, 3> names = {"slerp", "squad", "squad-uniform"};
  EXPECT_EQ(nearest_name("sqaud", names), "squad");
  EXPECT_EQ(nearest_name("squad_uniform", names), "squad-uniform");
  EXPECT_EQ(nearest_name("slrep", names), "slerp");
}

TEST(JoinNames, CommaSeparated) {
  constexpr std::array<std::string_view, 3> names = {"a", "bb", "c"};
  EXPECT_EQ(join_names(names), "a, bb, c");
  EXPECT_EQ(join_names(std::span<const std::string_view>{}), "");
}
