// A loaded texture as linear float texels, for the CPU reference (the GPU decodes sRGB in its
// sampler; the reference decodes it here, with the IEC 61966-2-1 formula).
#pragma once

#include "frame.h"
#include "texture_image.h"

namespace texmap {

Frame textureToLinearFrame(const TextureImage& image);

}  // namespace texmap
