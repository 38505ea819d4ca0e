# io: YAML loaders with file:line:col errors, frame output (OIIO), video, plots.
pathcast_module(pathcast_io DEPS pathcast_base pathcast_path pathcast_scene pathcast_render
  yaml-cpp OpenImageIO::OpenImageIO fmt::fmt nlohmann_json::nlohmann_json)
