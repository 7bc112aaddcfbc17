#include "sim/texture_mipmaps.h"

#include <algorithm>
#include <cmath>

namespace mexi {

namespace {

// where a destination texel's centre samples along one axis: the two source texels and the
// second one's weight in 1/256
struct Tap {
  int first = 0;
  int second = 0;
  int weight = 0;
};

std::vector<Tap> Taps(int src_size, int dst_size) {
  std::vector<Tap> taps(dst_size);
  for (int i = 0; i < dst_size; ++i) {
    const double at = ((i + 0.5) * src_size / dst_size - 0.5) * 256.0;
    const int fixed = std::max(0, static_cast<int>(std::floor(at + 0.5)));
    taps[i].first = fixed >> 8;
    taps[i].second = std::min(taps[i].first + 1, src_size - 1);  // clamped to the edge
    taps[i].weight = fixed & 255;
  }
  return taps;
}

int Lerp(int a, int b, int weight) { return a + (((b - a) * weight + 128) >> 8); }

}  // namespace

RgbLevel NextMipLevel(const RgbLevel& src) {
  RgbLevel dst;
  dst.width = std::max(1, src.width / 2);
  dst.height = std::max(1, src.height / 2);
  dst.rgb.resize(static_cast<size_t>(dst.width) * dst.height * 3);
  const std::vector<Tap> xs = Taps(src.width, dst.width), ys = Taps(src.height, dst.height);
  const auto texel = [&](int x, int y, int c) { return src.rgb[(static_cast<size_t>(y) * src.width + x) * 3 + c]; };
  std::uint8_t* out = dst.rgb.data();
  for (const Tap& y : ys) {
    for (const Tap& x : xs) {
      for (int c = 0; c < 3; ++c) {
        const int top = Lerp(texel(x.first, y.first, c), texel(x.second, y.first, c), x.weight);
        const int bottom = Lerp(texel(x.first, y.second, c), texel(x.second, y.second, c), x.weight);
        *out++ = static_cast<std::uint8_t>(Lerp(top, bottom, y.weight));
      }
    }
  }
  return dst;
}

std::vector<RgbLevel> MipChain(const std::uint8_t* rgb, int width, int height) {
  std::vector<RgbLevel> levels;
  if (width <= 1 && height <= 1) return levels;
  levels.push_back(
      NextMipLevel({width, height, std::vector<std::uint8_t>(rgb, rgb + static_cast<size_t>(width) * height * 3)}));
  while (levels.back().width > 1 || levels.back().height > 1) levels.push_back(NextMipLevel(levels.back()));
  return levels;
}

}  // namespace mexi
