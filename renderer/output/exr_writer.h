// EXR encoding with OpenEXR directly (docs/outputs.md): the Film's planar
// buffers are handed to Imf::OutputFile as strided slices, so the only copy
// pathcast makes is the beauty's float -> half conversion; OpenEXR packs,
// predicts and deflates each block of scan lines into an in-memory stream.
// With ZIP, pathcast deflates the blocks itself (exr_zip.h) and OpenEXR
// writes the header and the table of block offsets.
// The file content is what the OIIO reference writer (encode_exr_oiio, kept for the tests and
// pathcast_bench in tests/output/exr_oiio_reference.h)
// produces for the same AOVs: channels, types, pixel bits, header
// attributes (names and types) and ZIP.
#pragma once

#include <vector>

#include "output/exr_encoding.h"
#include "output/frame_writer.h"
#include "render/film.h"

namespace pathcast::output {

// Half R G B A (saturated at the largest half), then the passes of
// encoding.aovs: float Z, half N.X N.Y N.Z, half albedo.R albedo.G
// albedo.B (docs/aovs.md); the metadata of docs/outputs.md. A pure function
// of its arguments. Throws Error 70 if OpenEXR fails or the film does not
// hold a pass asked for.
std::vector<unsigned char> encode_exr_openexr(const render::Film& film, const FrameMetadata& meta,
                                              const ExrEncoding& encoding = {});

}  // namespace pathcast::output
