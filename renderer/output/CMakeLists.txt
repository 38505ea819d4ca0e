# output: everything pathcast writes for a frame — EXR (OpenEXR) and PNG (image/png_encoder.h) encoding,
# atomic files, output patterns, the write queue, ffmpeg video, metrics JSON.
pathcast_module(pathcast_output DEPS pathcast_base pathcast_path pathcast_render pathcast_image
  OpenEXR::OpenEXR PkgConfig::libdeflate fmt::fmt nlohmann_json::nlohmann_json)
