// EXR encoding with OpenEXR directly (SPEC §7, issue #6): the Film's planar
// buffers are handed to Imf::OutputFile as strided slices, so the only copy
// pathcast makes is the beauty's float -> half conversion; OpenEXR packs,
// predicts and deflates each block of scan lines into an in-memory stream.
// With ZIP, pathcast deflates the blocks itself (exr_zip.h) and OpenEXR
// writes the header and the table of block offsets.
// The file content is what the earlier OIIO writer produced: the same
// channels, types, pixel bits, header attributes (names and types) and ZIP.
#pragma once

#include <vector>

#include "output/frame_writer.h"
#include "render/film.h"

namespace pathcast::output {

// Lossless OpenEXR compressions (the lossy pxr24/b44/dwa are not offered:
// the float AOVs must read back exactly).
enum class ExrCompression { None, Rle, Zips, Zip, Piz };

struct ExrEncoding {
  ExrCompression compression = ExrCompression::Zip;  // 16 scan lines a block
  int zip_level = 1;  // deflate level of Zip/Zips; 1 is the fastest (BENCHMARKS.md)
  // OpenEXR worker threads for this file. 0: the calling thread does all the
  // work — the write queue already runs a writer per core (BENCHMARKS.md).
  int threads = 0;
  // Zip/Zips blocks deflated by libdeflate (exr_zip.h) instead of OpenEXR's
  // zlib: the same format, decoded alike, far less CPU.
  bool libdeflate = true;
};

// Half R G B A (saturated at the largest half), float Z, N.X N.Y N.Z,
// albedo.R albedo.G albedo.B, the metadata of SPEC §7. A pure function of
// its arguments. Throws Error 70 if OpenEXR fails.
std::vector<unsigned char> encode_exr_openexr(const render::Film& film, const FrameMetadata& meta,
                                              const ExrEncoding& encoding = {});

}  // namespace pathcast::output
