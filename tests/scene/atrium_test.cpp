#include "scene/atrium.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/common.hpp>

#include "base/error.h"

namespace pathcast::scene {
namespace {

std::size_t total_triangles(const std::vector<TriangleMesh>& meshes) {
  std::size_t n = 0;
  for (const auto& m : meshes) n += m.triangle_count();
  return n;
}

class AtriumBudget : public ::testing::TestWithParam<std::int64_t> {};

TEST_P(AtriumBudget, TriangleCountWithinTenPercentOfTheBudget) {
  const std::int64_t budget = GetParam();
  const auto meshes = generate_atrium(budget, 1);
  const auto n = static_cast<double>(total_triangles(meshes));
  EXPECT_GE(n, 0.9 * budget);
  EXPECT_LE(n, 1.1 * budget);
  for (const auto& m : meshes) {
    EXPECT_NO_THROW(validate_mesh(m, m.name));
    TriangleMesh copy = m;
    EXPECT_EQ(drop_degenerate_triangles(copy), 0u) << m.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Budgets, AtriumBudget, ::testing::Values(10'000, 100'000, 1'000'000));

TEST(Atrium, DeterministicFromBudgetAndSeed) {
  const auto a = generate_atrium(10'000, 7);
  const auto b = generate_atrium(10'000, 7);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].name, b[i].name);
    EXPECT_EQ(a[i].positions, b[i].positions);
    EXPECT_EQ(a[i].indices, b[i].indices);
    EXPECT_EQ(a[i].color, b[i].color);
  }
}

TEST(Atrium, SeedChangesTheScene) {
  const auto a = generate_atrium(10'000, 1);
  const auto b = generate_atrium(10'000, 2);
  bool differs = a.size() != b.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i)
    differs = a[i].positions != b[i].positions || a[i].color != b[i].color;
  EXPECT_TRUE(differs);
}

TEST(Atrium, FootprintHeightAndPalette) {
  const auto meshes = generate_atrium(10'000, 1);
  glm::dvec3 lo(1e30), hi(-1e30);
  for (const auto& m : meshes)
    for (std::size_t i = 0; i < m.vertex_count(); ++i) {
      lo = glm::min(lo, m.vertex(i));
      hi = glm::max(hi, m.vertex(i));
    }
  EXPECT_NEAR(lo.x, -10.0, 1e-5);
  EXPECT_NEAR(hi.x, 10.0, 1e-5);
  EXPECT_NEAR(lo.z, -10.0, 1e-5);
  EXPECT_NEAR(hi.z, 10.0, 1e-5);
  EXPECT_NEAR(lo.y, 0.0, 1e-6);
  EXPECT_GE(hi.y, 8.0);
  EXPECT_LE(hi.y, 10.0);
  EXPECT_GE(meshes.size(), 5u);  // floor, columns, arcades, trim, vault at least
  for (const auto& m : meshes) {
    EXPECT_GE(m.color.r, 0.0);
    EXPECT_LE(m.color.r, 1.0);
  }
}

TEST(Atrium, BudgetOutsideTheRangeIsADataError) {
  for (std::int64_t bad : {std::int64_t{9'999}, std::int64_t{2'000'001}, std::int64_t{-5}}) {
    try {
      generate_atrium(bad, 1);
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ExitCode::DataError);
      EXPECT_NE(e.message().find("triangles"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace pathcast::scene
