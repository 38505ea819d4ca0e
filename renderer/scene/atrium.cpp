// The atrium generator. Layout (scene units, y up, nave along z):
//   floor 20×20 of 2×2 checker tiles, a carpet down the nave;
//   two colonnades at x = ±3.5 of 10 columns (plinth, torus base, tapered
//   shaft, flared capital, abacus), arcades of round arches between them;
//   an entablature carrying an upper gallery of smaller columns and a beam;
//   side aisles under the gallery floor, outer walls with pilasters;
//   a barrel vault over the nave with transverse ribs, open along its crown
//   (the skylight that lets the sun in), and a few benches placed by the seed.
// Everything but the vault is tessellated from one density k; the vault grid
// then takes the rest of the budget, which makes the total land on it.
#include "scene/atrium.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "scene/mesh_builder.h"

namespace pathcast::scene {

namespace {

enum Material {
  FloorLight,
  FloorDark,
  Carpet,
  Marble,
  Accent,
  Stone,
  Trim,
  Plaster,
  Ochre,
  Wood,
  kMaterialCount
};

struct MaterialInfo {
  const char* name;
  glm::dvec3 color;  // linear RGB
};
constexpr std::array<MaterialInfo, kMaterialCount> kMaterials{{
    {"floor-light", {0.62, 0.57, 0.49}},
    {"floor-dark", {0.22, 0.20, 0.19}},
    {"carpet", {0.45, 0.07, 0.06}},
    {"marble", {0.82, 0.80, 0.76}},
    {"rose-marble", {0.62, 0.38, 0.33}},
    {"stone", {0.70, 0.60, 0.46}},
    {"terracotta", {0.58, 0.30, 0.19}},
    {"plaster", {0.86, 0.84, 0.80}},
    {"ochre", {0.76, 0.56, 0.32}},
    {"wood", {0.35, 0.22, 0.12}},
}};

// Layout constants.
constexpr double kHalf = 10.0;  // half footprint
constexpr double kNave = 3.5;   // colonnade line |x|
constexpr int kColumns = 10;    // per colonnade, at z = -9, -7, ..., 9
constexpr double kSpacing = 2.0;
constexpr double kColumnTop = 3.75;  // abacus top = arch springing
constexpr double kWallTop = 5.0;     // arcade wall top = gallery floor
constexpr double kEntablatureTop = 5.35;
constexpr double kGalleryTop = 6.95;
constexpr double kBeamTop = 7.25;  // vault springing
constexpr double kRoofTop = 7.5;
constexpr double kOuterWall = 9.7;                  // inner face of the outer walls
constexpr double kArchInner = 0.64;                 // intrados radius (meets the abacus edges)
constexpr double kArcadeHalf = 0.25;                // arcade wall half thickness
constexpr double kVaultA = 3.2;                     // vault half span (horizontal semi-axis)
constexpr double kVaultB = 2.0;                     // vault rise (vertical semi-axis)
constexpr double kVaultOpen = 56.0 * M_PI / 180.0;  // vault ends here; above is the skylight
constexpr int kBenches = 8;

double column_z(int i) { return -kHalf + 1.0 + kSpacing * i; }

// Tessellation from the density k (continuous; every count is non-decreasing in k).
struct Detail {
  int column_segments, base_steps, shaft_steps, capital_steps, gallery_segments, arch_steps, rib_steps,
      floor_subdiv;
};
Detail detail_for(double k) {
  const auto at_least = [k](int minimum, double per_k) {
    return std::max(minimum, static_cast<int>(std::lround(per_k * k)));
  };
  return {at_least(8, 10), at_least(1, 3),  at_least(2, 6), at_least(1, 3),
          at_least(6, 7),  at_least(6, 12), at_least(4, 8), at_least(1, 2)};
}

// Deterministic generator from the seed (splitmix64): same numbers on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed ^ 0x5eed5eed5eed5eedULL) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::uint64_t state_;
};

// Column profile (radius, height) from the floor to the abacus, for a column of
// height kColumnTop: torus base, tapered shaft with entasis, flared echinus.
std::vector<glm::dvec2> column_profile(const Detail& d) {
  std::vector<glm::dvec2> p;
  for (int i = 0; i <= d.base_steps; ++i) {  // half torus bulging out to r = 0.34
    const double phi = -M_PI / 2 + M_PI * i / d.base_steps;
    p.emplace_back(0.30 + 0.04 * std::cos(phi), 0.225 + 0.075 * std::sin(phi));
  }
  for (int i = 0; i <= d.shaft_steps; ++i) {
    const double s = static_cast<double>(i) / d.shaft_steps;
    p.emplace_back(0.27 - 0.04 * std::pow(s, 1.5), 0.30 + (3.35 - 0.30) * s);
  }
  for (int i = 1; i <= d.capital_steps; ++i) {  // the shaft's last point starts the echinus
    const double phi = 0.5 * M_PI * i / d.capital_steps;
    p.emplace_back(0.23 + 0.13 * (1.0 - std::cos(phi)), 3.35 + 0.25 * std::sin(phi));
  }
  return p;
}

class Builder {
 public:
  Builder(bool counting, const Detail& detail, std::uint64_t seed)
      : detail_(detail), seed_(seed), parts_{make_parts(counting)} {}

  std::size_t triangles() const {
    std::size_t n = 0;
    for (const auto& p : parts_) n += p.triangles();
    return n;
  }

  // Everything but the vault shell.
  void build_structure() {
    floor();
    const std::vector<glm::dvec2> profile = column_profile(detail_);
    const int pattern = static_cast<int>(seed_ % 3);  // which columns are rose marble
    for (int side = -1; side <= 1; side += 2)
      for (int i = 0; i < kColumns; ++i) {
        const bool accent = (pattern == 1 && i % 2 == 1) || (pattern == 2 && i % 3 == 1);
        const glm::dvec3 base(side * kNave, 0.0, column_z(i));
        column(accent ? Accent : Marble, base, profile, 1.0, 1.0, detail_.column_segments);
        const double gallery_scale = (kGalleryTop - kEntablatureTop) / kColumnTop;
        column(accent ? Accent : Marble, base + glm::dvec3(0, kEntablatureTop, 0), profile, gallery_scale,
               0.6, detail_.gallery_segments);
        if (i + 1 < kColumns) arcade_bay(side, column_z(i) + 0.5 * kSpacing);
        sorted_box(Stone, {side * (kOuterWall - 0.15), 0.0, column_z(i) - 0.3},
                   {side * kOuterWall, kWallTop, column_z(i) + 0.3});  // pilaster
      }
    for (int side = -1; side <= 1; side += 2) {
      const double s = side;
      sorted_box(Stone, {s * (kNave - 0.4), kWallTop, -kHalf}, {s * (kNave + 0.4), kEntablatureTop, kHalf});
      sorted_box(Stone, {s * (kNave + 0.4), kWallTop, -kHalf},
                 {s * kOuterWall, 5.3, kHalf});  // gallery floor
      sorted_box(Stone, {s * (kNave - 0.3), kGalleryTop, -kHalf}, {s * (kNave + 0.3), kBeamTop, kHalf});
      sorted_box(Stone, {s * (kNave + 0.3), kBeamTop, -kHalf}, {s * kHalf, kRoofTop, kHalf});  // gallery roof
      sorted_box(Ochre, {s * kOuterWall, 0.0, -kHalf}, {s * kHalf, kBeamTop, kHalf});
      // Curb along the skylight edge.
      const double x = s * kVaultA * std::cos(kVaultOpen), y = kBeamTop + kVaultB * std::sin(kVaultOpen);
      sorted_box(Trim, {x - 0.12, y - 0.05, -kHalf}, {x + 0.12, y + 0.2, kHalf});
      for (int i = 0; i < kColumns; ++i) rib(side, column_z(i));
    }
    add_box(parts_[Carpet], {-1.2, 0.0, -kHalf}, {1.2, 0.012, kHalf});
    benches();
  }

  void build_vault(int n_theta, int n_z) {
    for (int side = -1; side <= 1; side += 2)
      add_patch(parts_[Plaster], n_theta, n_z, [side](double u, double t) {
        const double theta = u * kVaultOpen;
        return glm::dvec3(side * kVaultA * std::cos(theta), kBeamTop + kVaultB * std::sin(theta),
                          -kHalf + 2 * kHalf * t);
      });
  }

  std::vector<TriangleMesh> take() {
    // Seeded variation of the palette: each material shifted by up to ±4 %.
    Random random(seed_);
    std::vector<TriangleMesh> meshes;
    for (int m = 0; m < kMaterialCount; ++m) {
      const double shift = 1.0 + 0.08 * (random.uniform() - 0.5);
      TriangleMesh mesh = std::move(parts_[m].mesh());
      if (mesh.triangle_count() == 0) continue;
      mesh.name = kMaterials[m].name;
      mesh.color = glm::min(kMaterials[m].color * shift, glm::dvec3(1.0));
      meshes.push_back(std::move(mesh));
    }
    return meshes;
  }

 private:
  static std::array<MeshBuilder, kMaterialCount> make_parts(bool counting) {
    return {MeshBuilder(counting), MeshBuilder(counting), MeshBuilder(counting), MeshBuilder(counting),
            MeshBuilder(counting), MeshBuilder(counting), MeshBuilder(counting), MeshBuilder(counting),
            MeshBuilder(counting), MeshBuilder(counting)};
  }

  void sorted_box(Material m, const glm::dvec3& a, const glm::dvec3& b) {
    if (a == b) return;
    add_box(parts_[m], glm::min(a, b), glm::max(a, b));
  }

  void floor() {
    constexpr int kTiles = 10;
    const double tile = 2 * kHalf / kTiles;
    for (int j = 0; j < kTiles; ++j)
      for (int i = 0; i < kTiles; ++i) {
        const glm::dvec3 corner(-kHalf + i * tile, 0.0, -kHalf + j * tile);
        // s along +x, t along -z: the front faces point up (+y).
        add_patch(parts_[(i + j) % 2 ? FloorDark : FloorLight], detail_.floor_subdiv, detail_.floor_subdiv,
                  [&](double s, double t) { return corner + glm::dvec3(s * tile, 0.0, (1.0 - t) * tile); });
      }
  }

  // Plinth, lathe body and abacus; `height` and `width` scale the unit column.
  void column(Material m, const glm::dvec3& base, const std::vector<glm::dvec2>& profile, double height,
              double width, int segments) {
    std::vector<glm::dvec2> scaled(profile);
    for (auto& p : scaled) p *= glm::dvec2(width, height);
    const glm::dvec3 plinth(0.36 * width, 0.15 * height, 0.36 * width);
    add_box(parts_[m], base - glm::dvec3(plinth.x, 0, plinth.z), base + plinth);
    add_lathe(parts_[m], base, scaled, segments);
    add_box(parts_[m], base + glm::dvec3(-0.36 * width, 3.6 * height, -0.36 * width),
            base + glm::dvec3(0.36 * width, kColumnTop * height, 0.36 * width));
  }

  // The arcade wall of one bay, centred at z = zc on the colonnade of `side`:
  // both faces (from the intrados to the bay rectangle), the soffit and an
  // archivolt band on the nave side.
  void arcade_bay(int side, double zc) {
    const int n = detail_.arch_steps;
    const double half = 0.5 * kSpacing, rise = kWallTop - kColumnTop;
    if (parts_[Stone].counting()) {
      const std::size_t points =
          static_cast<std::size_t>(n) + 3;  // uniform samples + the two rectangle corners
      parts_[Stone].count(3 * 2 * points, 3 * 2 * (points - 1));
    } else {
      std::vector<double> angles;
      for (int i = 0; i <= n; ++i) angles.push_back(M_PI * i / n);
      const double corner = std::atan2(rise, half);
      angles.push_back(corner);
      angles.push_back(M_PI - corner);
      std::sort(angles.begin(), angles.end());
      const auto plane_point = [&](double x, double u, double v) {
        return glm::dvec3(x, kColumnTop + v, zc + u);
      };
      MeshBuilder& b = parts_[Stone];
      const double faces[2] = {side * kNave - kArcadeHalf, side * kNave + kArcadeHalf};
      for (double x : faces) {
        std::uint32_t first = 0;
        for (std::size_t j = 0; j < angles.size(); ++j) {
          const double c = std::cos(angles[j]), s = std::sin(angles[j]);
          // Radial projection of the direction onto the bay rectangle [-half, half] × [0, rise].
          double t = std::abs(c) > 1e-12 ? half / std::abs(c) : 1e300;
          if (s > 1e-12) t = std::min(t, rise / s);
          const std::uint32_t i = b.vertex(plane_point(x, kArchInner * c, kArchInner * s));
          b.vertex(plane_point(x, t * c, t * s));
          if (j == 0) first = i;
        }
        for (std::uint32_t j = 0; j + 1 < angles.size(); ++j)
          b.quad(first + 2 * j, first + 2 * j + 1, first + 2 * j + 3, first + 2 * j + 2);
      }
      std::uint32_t first = 0;
      for (std::size_t j = 0; j < angles.size(); ++j) {
        const double c = std::cos(angles[j]), s = std::sin(angles[j]);
        const std::uint32_t i = b.vertex(plane_point(faces[0], kArchInner * c, kArchInner * s));
        b.vertex(plane_point(faces[1], kArchInner * c, kArchInner * s));
        if (j == 0) first = i;
      }
      for (std::uint32_t j = 0; j + 1 < angles.size(); ++j)
        b.quad(first + 2 * j, first + 2 * j + 2, first + 2 * j + 3, first + 2 * j + 1);
    }
    std::vector<glm::dvec3> path, normal;
    const double x = side * kNave - side * kArcadeHalf;  // nave-side face
    if (!parts_[Trim].counting())
      for (int i = 0; i <= n; ++i) {
        const double a = M_PI * i / n;
        path.emplace_back(x, kColumnTop, zc);
        normal.emplace_back(0.0, std::sin(a), std::cos(a));
      }
    else
      path.resize(static_cast<std::size_t>(n) + 1);
    add_tube(parts_[Trim], path, normal, {1, 0, 0}, 0.04, kArchInner - 0.04, kArchInner + 0.12);
  }

  // A transverse rib under the vault at z.
  void rib(int side, double z) {
    const int n = detail_.rib_steps;
    std::vector<glm::dvec3> path, normal;
    if (!parts_[Trim].counting())
      for (int i = 0; i <= n; ++i) {
        const double theta = kVaultOpen * i / n;
        path.emplace_back(side * kVaultA * std::cos(theta), kBeamTop + kVaultB * std::sin(theta), z);
        normal.push_back(
            glm::normalize(glm::dvec3(side * std::cos(theta) / kVaultA, std::sin(theta) / kVaultB, 0.0)));
      }
    else
      path.resize(static_cast<std::size_t>(n) + 1);
    add_tube(parts_[Trim], path, normal, {0, 0, 1}, 0.1, -0.15, 0.02);  // hangs 0.15 below the vault
  }

  // Benches in distinct aisle bays chosen by the seed (a partial shuffle).
  void benches() {
    Random random(seed_ * 0x2545f4914f6cdd1dULL + 7);
    std::array<int, 2 * (kColumns - 1)> slots{};
    for (std::size_t i = 0; i < slots.size(); ++i) slots[i] = static_cast<int>(i);
    for (int b = 0; b < kBenches; ++b) {
      const std::size_t pick = b + random.next() % (slots.size() - b);
      std::swap(slots[b], slots[pick]);
      const int side = slots[b] % 2 ? 1 : -1;
      const double zc = column_z(slots[b] / 2) + 0.5 * kSpacing + 0.3 * (random.uniform() - 0.5);
      const double xc = side * (6.0 + 2.0 * random.uniform());
      sorted_box(Wood, {xc - 0.3, 0.42, zc - 0.8}, {xc + 0.3, 0.5, zc + 0.8});
      for (int e = -1; e <= 1; e += 2)
        sorted_box(Wood, {xc - 0.25, 0.0, zc + e * 0.7 - 0.06}, {xc + 0.25, 0.42, zc + e * 0.7 + 0.06});
    }
  }

  Detail detail_;
  std::uint64_t seed_;
  std::array<MeshBuilder, kMaterialCount> parts_;
};

std::size_t structure_triangles(double k, std::uint64_t seed) {
  Builder counter(true, detail_for(k), seed);
  counter.build_structure();
  return counter.triangles();
}

}  // namespace

std::vector<TriangleMesh> generate_atrium(std::int64_t triangles, std::uint64_t seed) {
  if (triangles < kAtriumMinTriangles || triangles > kAtriumMaxTriangles)
    throw_data_error({}, "atrium: expected triangles between " + std::to_string(kAtriumMinTriangles) +
                             " and " + std::to_string(kAtriumMaxTriangles) + ", found " +
                             std::to_string(triangles));
  const auto budget = static_cast<double>(triangles);
  // Largest density whose structure stays within 85 % of the budget
  // (bisection: the count never decreases with k).
  double lo = 0.0, hi = 64.0;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    (static_cast<double>(structure_triangles(mid, seed)) <= 0.85 * budget ? lo : hi) = mid;
  }
  const std::size_t structure = structure_triangles(lo, seed);
  // The vault takes the rest: two grids of n_theta × n_z quads, cells about
  // as long as they are wide (the vault's arc is ~0.16 of its length).
  const double rest = budget - static_cast<double>(structure);
  const int n_theta = std::max(4, static_cast<int>(std::lround(std::sqrt(rest / 4.0 * 0.16))));
  const int n_z = std::max(1, static_cast<int>(std::lround(rest / (4.0 * n_theta))));

  Builder builder(false, detail_for(lo), seed);
  builder.build_structure();
  builder.build_vault(n_theta, n_z);
  return builder.take();
}

}  // namespace pathcast::scene
