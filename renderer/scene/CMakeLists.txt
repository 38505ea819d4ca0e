# scene: the scene model, primitives, mesh import (with base-colour textures) and the atrium generator.
pathcast_module(pathcast_scene DEPS pathcast_base glm::glm assimp::assimp pathcast_image Imath::Imath)
