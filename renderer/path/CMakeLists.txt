# path: the camera-path maths (SPEC §4-§5). GLM only — no YAML, Embree or I/O.
pathcast_module(pathcast_path DEPS glm::glm)
