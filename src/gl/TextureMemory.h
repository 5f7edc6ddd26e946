// What a texture occupies, as the driver reports it: the memory reports' measurement.
#pragma once

#include <cstdint>

#include "gl/Handles.h"

namespace svo {

// Bytes of one texture, all its levels, as the driver reports them (each level's size and
// component bits, glGetTextureLevelParameteriv); 0 for no texture.
std::uint64_t measuredTextureBytes(const gl::Texture& texture);

}  // namespace svo
