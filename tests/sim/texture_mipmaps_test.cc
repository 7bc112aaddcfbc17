// The renderer's own mipmaps: the levels' sizes and rounding, and the same bytes as the ones
// llvmpipe's glGenerateMipmap makes, which they stand in for.

#include "sim/texture_mipmaps.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "sim/gl_context.h"

namespace mexi {
namespace {

RgbLevel Grey(int width, int height, std::vector<int> values) {
  RgbLevel level{width, height, {}};
  for (int v : values) level.rgb.insert(level.rgb.end(), 3, static_cast<std::uint8_t>(v));
  return level;
}

TEST(TextureMipmapsTest, EachSideHalvesDownToOneTexel) {
  const std::vector<std::uint8_t> image(111 * 128 * 3, 90);
  const std::vector<RgbLevel> chain = MipChain(image.data(), 111, 128);
  const std::vector<std::pair<int, int>> expected = {{55, 64}, {27, 32}, {13, 16}, {6, 8}, {3, 4}, {1, 2}, {1, 1}};
  ASSERT_EQ(chain.size(), expected.size());
  for (size_t i = 0; i < chain.size(); ++i) {
    EXPECT_EQ(chain[i].width, expected[i].first) << "level " << i + 1;
    EXPECT_EQ(chain[i].height, expected[i].second) << "level " << i + 1;
    EXPECT_EQ(chain[i].rgb, std::vector<std::uint8_t>(expected[i].first * expected[i].second * 3, 90))
        << "a uniform texture stays uniform";
  }
  EXPECT_TRUE(MipChain(image.data(), 1, 1).empty());
}

TEST(TextureMipmapsTest, TwoByTwoIsTwoRoundedLerpsNotTheMean) {
  // rows 10 13 / 20 21: along the rows 11.5 -> 12 and 20.5 -> 21, between them 16.5 -> 17;
  // the mean of the four is 16
  const RgbLevel below = NextMipLevel(Grey(2, 2, {10, 13, 20, 21}));
  EXPECT_EQ(below.width, 1);
  EXPECT_EQ(below.rgb, std::vector<std::uint8_t>(3, 17));
}

TEST(TextureMipmapsTest, AnOddSideSamplesBetweenTexels) {
  // three texels to one: its centre falls on the middle texel
  EXPECT_EQ(NextMipLevel(Grey(3, 1, {0, 200, 50})).rgb, std::vector<std::uint8_t>(3, 200));
  // five to two: centres at 0.75 and 3.25, weights 192 and 64 of 256
  const RgbLevel below = NextMipLevel(Grey(5, 1, {0, 100, 0, 40, 200}));
  ASSERT_EQ(below.width, 2);
  EXPECT_EQ(below.rgb[0], 75);  // 0 + 100 * 0.75
  EXPECT_EQ(below.rgb[3], 80);  // 40 + 160 * 0.25
}

// glGenerateMipmap of a random texture on the current GL context, every level read back
std::vector<RgbLevel> GlMipChain(const RgbLevel& image) {
  using Gen = void (*)(int, unsigned*);
  using Del = void (*)(int, const unsigned*);
  using Mip = void (*)(unsigned);
  using Get = void (*)(unsigned, int, unsigned, unsigned, void*);
  const auto gen = reinterpret_cast<Gen>(FindGlFunction("glGenTextures"));
  const auto del = reinterpret_cast<Del>(FindGlFunction("glDeleteTextures"));
  const auto mip = reinterpret_cast<Mip>(FindGlFunction("glGenerateMipmap"));
  const auto get = reinterpret_cast<Get>(FindGlFunction("glGetTexImage"));
  const GlFunctions& gl = Gl();
  if (!gen || !del || !mip || !get || !gl.bind_texture || !gl.tex_image_2d || !gl.pixel_storei) return {};
  constexpr unsigned kTexture2d = 0x0DE1, kRgb = 0x1907, kUnsignedByte = 0x1401;
  unsigned texture = 0;
  gen(1, &texture);
  gl.bind_texture(kTexture2d, texture);
  gl.pixel_storei(0x0CF5, 1);  // unpack alignment
  gl.pixel_storei(0x0D05, 1);  // pack alignment
  gl.tex_image_2d(kTexture2d, 0, kRgb, image.width, image.height, 0, kRgb, kUnsignedByte, image.rgb.data());
  mip(kTexture2d);
  std::vector<RgbLevel> levels;
  for (RgbLevel level = image; level.width > 1 || level.height > 1;) {
    level.width = std::max(1, level.width / 2);
    level.height = std::max(1, level.height / 2);
    level.rgb.assign(static_cast<size_t>(level.width) * level.height * 3, 0);
    get(kTexture2d, static_cast<int>(levels.size()) + 1, kRgb, kUnsignedByte, level.rgb.data());
    levels.push_back(level);
  }
  del(1, &texture);
  return levels;
}

TEST(TextureMipmapsTest, TheLevelsAreGlGenerateMipmapsOnLlvmpipe) {
  const auto gl = MakeOsMesaContext();
  const std::string renderer = CurrentGlRenderer();
  if (renderer.find("llvmpipe") == std::string::npos) GTEST_SKIP() << "rounding checked on llvmpipe only: " << renderer;
  std::mt19937 random(7);
  // the floor's and two faces' sizes, and odd ones
  for (const auto& [width, height] : std::vector<std::pair<int, int>>{
           {256, 256}, {128, 128}, {111, 128}, {128, 111}, {13, 7}, {300, 17}, {1, 9}, {77, 333}}) {
    RgbLevel image{width, height, std::vector<std::uint8_t>(static_cast<size_t>(width) * height * 3)};
    for (auto& byte : image.rgb) byte = static_cast<std::uint8_t>(random() & 255);
    const std::vector<RgbLevel> ours = MipChain(image.rgb.data(), width, height);
    const std::vector<RgbLevel> theirs = GlMipChain(image);
    ASSERT_EQ(ours.size(), theirs.size()) << width << " x " << height;
    for (size_t i = 0; i < ours.size(); ++i) {
      int differing = 0;
      for (size_t b = 0; b < ours[i].rgb.size(); ++b) differing += ours[i].rgb[b] != theirs[i].rgb[b];
      EXPECT_EQ(differing, 0) << width << " x " << height << ", level " << i + 1;
    }
  }
}

}  // namespace
}  // namespace mexi
