// Base-colour textures at primary hits, sampled with OpenImageIO's
// TextureSystem in the image module (image/module_abi.h,
// docs/architecture.md#the-image-module; internal to render/;
// docs/formats.md#scene-files, README "Textures").
//
// - One TextureSystem for the process, created on first use: every scene,
//   frame and job shares its tile cache. Each decoded scene::TextureImage is
//   registered once (a handle resolved at scene build, never per ray) and
//   read by the cache from memory through a small ImageInput, as a tiled,
//   MIP-mapped linear half-float image. The lanes of a packet are looked up
//   in one call to the module.
// - Lookups: bilinear within a level, anisotropic MIP filtering (at most
//   8:1), periodic wrap. The footprint is a ray differential: how far one
//   pixel to the right and down moves the hit on the triangle's plane,
//   mapped to texture space by the triangle's UV gradients. It depends only
//   on the pixel's own ray, so texturing keeps every pixel a pure function
//   of its inputs.
// - UVs: assimp's (OpenGL) convention, v = 0 at the image's bottom row;
//   OIIO's t = 1 − v (t = 0 is the first scanline).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "scene/geometry.h"

namespace pathcast::render {

// One textured lane of a primary packet.
struct TextureQuery {
  unsigned geom, prim;
  float u, v;              // Embree's barycentrics: P = (1 − u − v)·p0 + u·p1 + v·p2
  float D[3];              // the unnormalised ray direction (forward component 1): P = origin + depth·D
  float depth;             // view depth of the hit
  float n[3];              // surface normal, unit
  float dDdx[3], dDdy[3];  // change of D one pixel right / down
};

// Per render thread: OIIO's per-thread state, fetched on the first lookup
// of a tile (untextured scenes never load the image module).
struct TextureThread {
  void* perthread = nullptr;
};

struct TextureStat {
  std::string name;
  int width = 0, height = 0;
  int levels = 0;
  int source_channels = 0;
  std::string source_type;
  bool srgb = false;
  std::size_t bytes = 0;  // decoded pyramid (half floats)
};

class TextureTable {
 public:
  // For a scene of `geometries` Embree geometries (IDs 0 … geometries−1,
  // plus the miss entry `geometries`, never textured).
  explicit TextureTable(std::size_t geometries);
  ~TextureTable();
  TextureTable(const TextureTable&) = delete;
  TextureTable& operator=(const TextureTable&) = delete;

  // Registers `mesh` (world-space positions, with a texture) as geometry
  // `geom_id`. Throws Error(Internal) if OIIO refuses the texture or the
  // image module cannot be loaded.
  void add(unsigned geom_id, const scene::TriangleMesh& mesh);

  bool textured(unsigned geom) const { return flags_[geom] != 0; }
  // Multiplies r, g, b[k] by the texture at queries[k], k < count.
  void apply(const TextureQuery* queries, int count, float* r, float* g, float* b,
             TextureThread& thread) const;
  // The distinct textures, in the order they were added.
  std::vector<TextureStat> stats() const;

 private:
  struct Geometry;
  std::vector<unsigned char> flags_;                 // by geomID, + the miss entry
  std::vector<std::unique_ptr<Geometry>> geometry_;  // by geomID (null: untextured)
};

}  // namespace pathcast::render
