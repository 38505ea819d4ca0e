// Mesh files through assimp (SPEC §6: OBJ, PLY, glTF/GLB, OFF, STL).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/geometry.h"

namespace pathcast::scene {

struct ImportedMesh {
  // The file's meshes, triangulated, node transforms applied, joined into one
  // part per distinct diffuse colour (so each keeps its material's colour).
  std::vector<TriangleMesh> parts;
  std::size_t degenerate_dropped = 0;  // zero-area triangles removed
};

// Errors name the file: a missing or unreadable file is Error(NoInput); a file
// assimp cannot read, an index out of range, a non-finite vertex or a mesh
// with no triangle of non-zero area is Error(DataError). The caller adds the
// place in the scene file.
ImportedMesh import_mesh(const std::string& path);

}  // namespace pathcast::scene
