# io: reading what users write — strict YAML with FILE:LINE:COL errors, the
# camera-path and scene loaders.
pathcast_module(pathcast_io DEPS pathcast_base pathcast_path pathcast_scene yaml-cpp)
