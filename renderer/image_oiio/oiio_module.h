// The image module's halves (renderer/image_oiio): reading and textures.
#pragma once

#include <cstddef>
#include <string>

#include "image/module_abi.h"

namespace pathcast_oiio {

void set_error(char* error, std::size_t size, const std::string& text);
void fill_reading(PcImageModule& module);
void fill_textures(PcImageModule& module);

}  // namespace pathcast_oiio
