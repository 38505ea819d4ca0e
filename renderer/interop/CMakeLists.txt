# interop: camera paths from and to other tools — glTF 2.0 (.gltf/.glb)
# camera animations, nerfstudio camera_path.json, and the commented pathcast
# YAML written from them. Reads JSON itself (nlohmann_json): assimp drops
# the sampler details (interpolation, tangents) an exact import needs.
pathcast_module(pathcast_interop DEPS pathcast_base pathcast_path pathcast_io nlohmann_json::nlohmann_json)
