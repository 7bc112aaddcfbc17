#pragma once
// A 2D texture's mipmap chain computed on the CPU, as Mesa's llvmpipe computes it for
// glGenerateMipmap, so that the renderer uploads every level itself: on llvmpipe,
// glGenerateMipmap compiles a blit shader with LLVM in every process, most of MuJoCo's
// context build (docs/performance.md, "Start-up").
#include <cstdint>
#include <vector>

namespace mexi {

/// One level of an RGB texture: rows top to bottom as MuJoCo stores them, 3 bytes a texel.
struct RgbLevel {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;
};

/// The level below `src`: each side halved (rounded down, at least 1). Each texel is sampled
/// bilinearly at its centre's place in `src`, the weights in 1/256 steps and each of the two
/// lerps rounded (along a row first, then between the rows): llvmpipe's blit, bit for bit.
RgbLevel NextMipLevel(const RgbLevel& src);

/// Levels 1 .. n below a `width` x `height` image (`rgb` as in RgbLevel), down to 1 x 1.
std::vector<RgbLevel> MipChain(const std::uint8_t* rgb, int width, int height);

}  // namespace mexi
