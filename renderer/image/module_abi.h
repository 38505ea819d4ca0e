// The plain C interface between pathcast and its image module
// (pathcast_oiio.so, docs/architecture.md#the-image-module): the only place
// OpenImageIO is linked. Both sides include this header and nothing else of
// each other, so no pathcast library (and none of its globals) exists twice
// in a process. Strings are UTF-8, errors are written into the caller's
// buffer; every call is thread-safe.
#pragma once

#include <stddef.h>
#include <stdint.h>

extern "C" {

// Bumped whenever a struct or function below changes.
#define PATHCAST_IMAGE_ABI 1
#define PATHCAST_IMAGE_ENTRY "pathcast_image_module"

// An image file's first subimage, as its reader describes it.
typedef struct PcImageInfo {
  int width, height, depth, channels;
  int is_float;          // pixels are floating point in the file
  int declared_linear;   // the file says its values are linear light
  int r, g, b;           // channel indices named R, G, B, or -1
  char type_name[16];    // the file's pixel type: "uint8", "half", ...
  char format_name[32];  // the reader: "png", "openexr", ...
} PcImageInfo;

enum PcPixelType { PC_FLOAT = 0, PC_UINT8 = 1 };
enum PcOpenMode {
  PC_OPEN_READER = 0,   // the file's reader, pixels converted as they are read
  PC_OPEN_DECODED = 1,  // decoded whole into float first (textures)
};

// One MIP level of a texture: half floats, 3 a texel, rows top to bottom.
// The texels must stay alive, unchanged, for the process.
typedef struct PcTextureLevel {
  int width, height;
  const uint16_t* rgb;
} PcTextureLevel;

typedef struct PcImageModule {
  int abi;  // PATHCAST_IMAGE_ABI
  const char* library_version;
  // A file (bytes == NULL) or `size` bytes in memory whose reader is chosen by
  // the extension of `path`. NULL on failure, with the reason in `error`.
  void* (*open)(const char* path, const unsigned char* bytes, size_t size, int mode, PcImageInfo* info,
                char* error, size_t error_size);
  // Channels [first, end) of every pixel, contiguous, converted to `type`.
  int (*read)(void* image, int type, int first, int end, void* pixels, char* error, size_t error_size);
  void (*close)(void* image);

  // Textures: one sampler for the process, created on first use and never
  // destroyed. add() returns a handle (NULL on failure); thread() the
  // calling thread's state for lookup().
  void* (*texture_add)(const char* name, const PcTextureLevel* levels, int level_count, char* error,
                       size_t error_size);
  void* (*texture_thread)(void);
  // For k < count: texture[k] at coords[6k..6k+5] = (s, t, ds/dx, dt/dx,
  // ds/dy, dt/dy), periodic wrap, bilinear, anisotropic MIP (8:1), into
  // rgb[3k..3k+2] (black where the lookup fails).
  void (*texture_lookup)(void* thread, int count, void* const* textures, const float* coords, float* rgb);
} PcImageModule;

typedef const PcImageModule* (*PcImageEntry)(void);
}
