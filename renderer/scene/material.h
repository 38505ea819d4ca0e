// What pathcast takes from an assimp material: its base colour and its
// base-colour texture (internal to scene/, used by mesh_import.cpp).
#pragma once

#include <glm/vec3.hpp>
#include <memory>
#include <string>

#include "scene/texture_image.h"

struct aiScene;

namespace pathcast::scene {

struct MaterialLook {
  glm::dvec3 color;                             // linear RGB; with a texture, its factor
  std::shared_ptr<const TextureImage> texture;  // null: untextured
};

// The look of material `index` of `scene`, read from the mesh file
// `mesh_path` (texture files are relative to it). Rules:
// - glTF (a PBR base colour): baseColorTexture × baseColorFactor.
// - other formats: the diffuse map (OBJ map_Kd) alone, as Blender's OBJ
//   importer does (assimp cannot tell a missing Kd from its 0.6 default),
//   else the diffuse colour.
// - assimp's stand-in material or no colour: kDefaultColor.
// Embedded images (glTF data URIs, GLB buffers, "*N") are decoded too.
// Errors as import_mesh describes; they name `mesh_path` as the file.
MaterialLook material_look(const aiScene& scene, unsigned index, const std::string& mesh_path, bool textures);

}  // namespace pathcast::scene
