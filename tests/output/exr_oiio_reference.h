// The EXR as pathcast wrote it through OpenImageIO before it had its own
// writer (ZIP only): the reference that tests and pathcast_bench hold
// output::encode_exr's pixels and header against. Several times slower;
// never used for output, so it lives with the tests (and links OIIO).
#pragma once

#include <vector>

#include "output/frame_writer.h"

namespace pathcast::output {

std::vector<unsigned char> encode_exr_oiio(const render::Film& film, const FrameMetadata& meta,
                                           scene::AovSet aovs = {});

}  // namespace pathcast::output
