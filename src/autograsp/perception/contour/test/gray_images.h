#pragma once
/// Test-only: grayscale images from a function of the pixel (u, v).
#include <algorithm>
#include <functional>

#include "autograsp/perception/contour/cns_image.h"

namespace autograsp::perception::testing {

/// A w x h image whose pixel (u, v) is f(u, v), clamped to [0, 255].
inline GrayImage MakeGray(int w, int h, const std::function<int(int, int)>& f) {
  GrayImage g;
  g.width = w;
  g.height = h;
  g.pixels.resize(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      g.pixels[static_cast<size_t>(v) * w + u] = static_cast<uint8_t>(std::clamp(f(u, v), 0, 255));
    }
  }
  return g;
}

}  // namespace autograsp::perception::testing
