// Video (docs/outputs.md#video): frames encoded with ffmpeg as a child process — H.264
// (libx264, CRF 18) unless another codec is chosen (output/video_codec.h) —
// written to a temporary name and renamed.
//
// Input: the frame files in order, PNG or EXR (an EXR-only run needs no
// extra PNGs: its beauty goes through the same sRGB transfer and dither as
// PNG output). The frames are decoded here and piped to ffmpeg as raw RGB,
// so sparse frame lists, odd names and mixed formats all work and no shell
// or file-name pattern is involved. Odd sizes are padded by one black
// row/column to even dimensions (no resampling).
//
// Errors: ffmpeg missing or failing, or the video not writable, is exit 73
// (the output cannot be created — an environment problem, not a bug); the
// message carries ffmpeg's last stderr lines. A frame file that is missing
// or unreadable is exit 66.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "output/video_codec.h"

namespace pathcast::output {

struct VideoSettings {
  double fps = 30.0;
  VideoCodec codec = VideoCodec::H264;
  std::optional<int> crf = std::nullopt;  // none: the codec's default (crf_range)
  std::string ffmpeg = "ffmpeg";          // looked up in PATH unless it contains '/'
  // Called after each frame is handed to ffmpeg (frames done, frames in all):
  // the encoding's progress. ffmpeg finishes the last few after the last call.
  std::function<void(int done, int total)> progress = {};
};

void encode_video(const std::vector<std::filesystem::path>& frames, const std::filesystem::path& output,
                  const VideoSettings& settings = {});

// Whether settings.ffmpeg can be started (found in PATH, or the path it names
// is an executable file); check_ffmpeg throws the exit-73 error encode_video
// would, so a run can fail before it renders any frame. check_ffmpeg also
// asks ffmpeg (-encoders) whether it has the codec's encoder, and loads the
// image module that reads the frames back (Error 70 if it cannot,
// image/image_module.h).
bool ffmpeg_available(const VideoSettings& settings = {});
void check_ffmpeg(const std::filesystem::path& output, const VideoSettings& settings = {});

// The ffmpeg command line used for a W x H input (argv[0] included).
std::vector<std::string> ffmpeg_arguments(const VideoSettings& settings, int width, int height,
                                          const std::filesystem::path& output);

}  // namespace pathcast::output
