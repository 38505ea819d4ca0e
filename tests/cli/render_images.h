// Helpers for the render command tests: files, images (OIIO), videos
// (ffprobe) and the reference-image comparison of docs/architecture.md#tests.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "run_pathcast.h"  // read_bytes

namespace pathcast::testing {

void write_text(const std::filesystem::path& file, const std::string& text);

// The files of `dir` (names only), sorted.
std::vector<std::string> list_dir(const std::filesystem::path& dir);

// A fresh empty directory under the test scratch directory.
std::filesystem::path fresh_dir(const std::string& name);

struct Image {
  int width = 0, height = 0, channels = 0;
  std::vector<float> pixels;  // interleaved
  std::string error;          // non-empty when the file could not be read
  bool ok() const { return error.empty(); }
};
Image read_image(const std::filesystem::path& file);

// Number of distinct pixel values in an image (a blank frame has 1).
std::size_t distinct_pixels(const Image& image);

// Frames in a video, counted by decoding it (ffprobe -count_frames); -1 on failure.
int video_frame_count(const std::filesystem::path& video);

// The OIIO testsuite's thresholds (tests/references/README.md): a value differing by more than 0.004
// fails; at most 0.02 % of the pixels may fail; none may differ by more than 0.012.
struct CompareThresholds {
  double fail = 0.004;
  double fail_percent = 0.02;
  double hard_fail = 0.012;
};

struct Comparison {
  bool passed = false;
  std::string message;  // what failed, or the statistics
};

// Compares the RGBA of `rendered` with `reference` via
// OIIO::ImageBufAlgo::compare. A missing, empty or unreadable file on either
// side, or a size or channel mismatch, always fails.
Comparison compare_images(const std::filesystem::path& rendered, const std::filesystem::path& reference,
                          const CompareThresholds& thresholds = {});

}  // namespace pathcast::testing
