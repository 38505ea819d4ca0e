# scene: the scene model, primitives, mesh import and the atrium generator.
pathcast_module(pathcast_scene DEPS pathcast_base glm::glm assimp::assimp)
