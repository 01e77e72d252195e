#include "autograsp/perception/contour/cns_image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "autograsp/perception/contour/cns_image_internal.h"

namespace autograsp::perception {
namespace {

constexpr float kSqrt2f = 1.41421356237309505f;

Status CheckImage(const GrayImage& image) {
  if (image.width < 3 || image.height < 3) {
    return InvalidInput("cns: image must be at least 3x3 pixels, got " +
                        std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  if (image.pixels.size() != static_cast<size_t>(image.width) * image.height) {
    return InvalidInput("cns: pixels.size() is " + std::to_string(image.pixels.size()) +
                        ", expected width*height = " +
                        std::to_string(static_cast<size_t>(image.width) * image.height));
  }
  return Status::Ok();
}

CnsImage EmptyCns(int width, int height) {
  CnsImage out;
  out.width = width;
  out.height = height;
  out.stride = 2 * (width + 2 * CnsImage::kPad);
  out.data.assign(static_cast<size_t>(height + 2 * CnsImage::kPad) * out.stride, 0);
  return out;
}

// Runs the separated fast path over every interior row; `emit(y, rows)` gets
// the three horizontal-pass rows around output row y.
template <typename Emit>
void RunFast(const GrayImage& image, bool avx2, Emit emit) {
  const int w = image.width;
  std::vector<int16_t> h(3 * static_cast<size_t>(w)), hd(3 * static_cast<size_t>(w));
  // hq rows have 16 extra entries (the AVX2 kernels' last-block slot).
  const size_t hq_w = static_cast<size_t>(w) + 16;
  std::vector<int32_t> hq(3 * hq_w);
  auto horizontal = [&](int row) {
    const size_t slot = static_cast<size_t>(row % 3) * w;
    const size_t hq_slot = static_cast<size_t>(row % 3) * hq_w;
    const uint8_t* src = image.pixels.data() + static_cast<size_t>(row) * w;
    if (avx2) {
      internal::CnsHorizontalAvx2(src, w, &h[slot], &hd[slot], &hq[hq_slot]);
    } else {
      internal::CnsHorizontalScalar(src, w, &h[slot], &hd[slot], &hq[hq_slot]);
    }
  };
  horizontal(0);
  horizontal(1);
  for (int y = 1; y + 1 < image.height; ++y) {
    horizontal(y + 1);
    internal::CnsRows rows;
    for (int k = 0; k < 3; ++k) {
      const size_t slot = static_cast<size_t>((y - 1 + k) % 3) * w;
      rows.h[k] = &h[slot];
      rows.hd[k] = &hd[slot];
      rows.hq[k] = &hq[static_cast<size_t>((y - 1 + k) % 3) * hq_w];
    }
    emit(y, rows);
  }
}

}  // namespace

namespace internal {

void CnsHorizontalScalar(const uint8_t* src, int w, int16_t* h, int16_t* hd, int32_t* hq) {
  for (int x = 1; x + 1 < w; ++x) {
    const int a = src[x - 1], b = src[x], c = src[x + 1];
    h[x] = static_cast<int16_t>(a + 2 * b + c);
    hd[x] = static_cast<int16_t>(c - a);
    hq[x] = a * a + 2 * b * b + c * c;
  }
}

namespace {
// Shared scalar vertical step for pixel x: c = sqrt(2) g / sqrt(d + reg).
inline void VerticalPixel(const CnsRows& r, int x, float reg, float* cx, float* cy) {
  const int gx = r.hd[0][x] + 2 * r.hd[1][x] + r.hd[2][x];
  const int gy = r.h[2][x] - r.h[0][x];
  const int s = r.h[0][x] + 2 * r.h[1][x] + r.h[2][x];
  const int q = r.hq[0][x] + 2 * r.hq[1][x] + r.hq[2][x];
  const float d = static_cast<float>(16 * q - s * s) + reg;
  const float inv = kSqrt2f / std::sqrt(d);
  *cx = static_cast<float>(gx) * inv;
  *cy = static_cast<float>(gy) * inv;
}

}  // namespace

int8_t CnsQuantize(float c) {
  // Round half away from zero (no libm call; the AVX2 path rounds half to even,
  // which differs only for values exactly halfway between two levels).
  const float s = c * static_cast<float>(CnsImage::kCnsScale);
  const int q = static_cast<int>(s + std::copysign(0.5f, s));
  return static_cast<int8_t>(std::clamp(q, -CnsImage::kCnsScale, CnsImage::kCnsScale));
}

void CnsVerticalFloatScalar(const CnsRows& rows, int w, float reg, float* cx, float* cy) {
  for (int x = 1; x + 1 < w; ++x) VerticalPixel(rows, x, reg, &cx[x], &cy[x]);
}

void CnsVerticalInt8Scalar(const CnsRows& rows, int w, float reg, int8_t* out) {
  for (int x = 1; x + 1 < w; ++x) {
    float cx, cy;
    VerticalPixel(rows, x, reg, &cx, &cy);
    out[2 * x] = CnsQuantize(cx);
    out[2 * x + 1] = CnsQuantize(cy);
  }
}

}  // namespace internal

Status CnsOptions::Check() const {
  if (!std::isfinite(regularizer) || regularizer <= 0 || regularizer > 1e9) {
    return InvalidInput("CnsOptions.regularizer must be finite and in (0, 1e9], got " +
                        std::to_string(regularizer));
  }
  return Status::Ok();
}

bool CnsHaveAvx2() {
#if AUTOGRASP_X86_SIMD
  static const bool have = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return have;
#else
  return false;  // not x86-64: the build has no AVX2 kernels
#endif
}

Result<GrayImage> GrayFromRgb(const robot::CameraImage& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<size_t>(image.width) * image.height * 3) {
    return InvalidInput("GrayFromRgb: bad image " + std::to_string(image.width) + "x" +
                        std::to_string(image.height) + " with " + std::to_string(image.rgb.size()) +
                        " rgb bytes (expected width*height*3)");
  }
  GrayImage g;
  g.width = image.width;
  g.height = image.height;
  g.pixels.resize(static_cast<size_t>(image.width) * image.height);
  const uint8_t* p = image.rgb.data();
  for (size_t i = 0; i < g.pixels.size(); ++i, p += 3) {
    g.pixels[i] = static_cast<uint8_t>((77 * p[0] + 150 * p[1] + 29 * p[2] + 128) >> 8);
  }
  return g;
}

Status ComputeCnsImageInto(const GrayImage& image, const CnsOptions& options, CnsImage* out) {
  if (out == nullptr) throw std::invalid_argument("ComputeCnsImageInto: out must not be null");
  AG_RETURN_IF_ERROR(CheckImage(image));
  AG_RETURN_IF_ERROR(options.Check());
  const int w = image.width, h = image.height;
  if (out->width != w || out->height != h || out->stride != 2 * (w + 2 * CnsImage::kPad) ||
      out->data.size() != static_cast<size_t>(h + 2 * CnsImage::kPad) * out->stride) {
    *out = EmptyCns(w, h);
  } else {
    // Everything the interior pass does not write: padding rows, rows 0 and
    // h-1, and the padding plus columns 0 and w-1 of the other rows.
    const size_t band = static_cast<size_t>(CnsImage::kPad + 1) * out->stride;
    std::memset(out->data.data(), 0, band);
    std::memset(out->at(-CnsImage::kPad, h - 1), 0, band);
    for (int v = 1; v + 1 < h; ++v) {
      std::memset(out->at(-CnsImage::kPad, v), 0, 2 * (CnsImage::kPad + 1));
      std::memset(out->at(w - 1, v), 0, 2 * (CnsImage::kPad + 1));
    }
  }
  const bool avx2 = options.use_simd && CnsHaveAvx2();
  const float reg = static_cast<float>(options.regularizer);
  RunFast(image, avx2, [&](int y, const internal::CnsRows& rows) {
    int8_t* dst = out->at(0, y);
    if (avx2) {
      internal::CnsVerticalInt8Avx2(rows, w, reg, dst);
    } else {
      internal::CnsVerticalInt8Scalar(rows, w, reg, dst);
    }
  });
  return Status::Ok();
}

Result<CnsImage> ComputeCnsImage(const GrayImage& image, const CnsOptions& options) {
  CnsImage out;
  AG_RETURN_IF_ERROR(ComputeCnsImageInto(image, options, &out));
  return out;
}

Result<CnsImage> ComputeCnsImageFromRgb(const robot::CameraImage& image,
                                        const CnsOptions& options) {
  Result<GrayImage> gray = GrayFromRgb(image);
  if (!gray.ok()) return gray.status();
  return ComputeCnsImage(*gray, options);
}

Result<CnsFloatImage> ComputeCnsImageFloat(const GrayImage& image, const CnsOptions& options) {
  AG_RETURN_IF_ERROR(CheckImage(image));
  AG_RETURN_IF_ERROR(options.Check());
  const bool avx2 = options.use_simd && CnsHaveAvx2();
  const float reg = static_cast<float>(options.regularizer);
  CnsFloatImage out;
  out.width = image.width;
  out.height = image.height;
  const size_t n = static_cast<size_t>(image.width) * image.height;
  out.cx.assign(n, 0.f);
  out.cy.assign(n, 0.f);
  RunFast(image, avx2, [&](int y, const internal::CnsRows& rows) {
    float* cx = &out.cx[static_cast<size_t>(y) * image.width];
    float* cy = &out.cy[static_cast<size_t>(y) * image.width];
    if (avx2) {
      internal::CnsVerticalFloatAvx2(rows, image.width, reg, cx, cy);
    } else {
      internal::CnsVerticalFloatScalar(rows, image.width, reg, cx, cy);
    }
    cx[0] = cy[0] = cx[image.width - 1] = cy[image.width - 1] = 0.f;
  });
  return out;
}

Result<CnsFloatImage> ComputeCnsImageReference(const GrayImage& image, const CnsOptions& options) {
  AG_RETURN_IF_ERROR(CheckImage(image));
  AG_RETURN_IF_ERROR(options.Check());
  static const double kSx[3][3] = {{1, 0, -1}, {2, 0, -2}, {1, 0, -1}};
  static const double kSy[3][3] = {{1, 2, 1}, {0, 0, 0}, {-1, -2, -1}};
  static const double kW[3][3] = {{1, 2, 1}, {2, 4, 2}, {1, 2, 1}};
  const int w = image.width, h = image.height;
  CnsFloatImage out;
  out.width = w;
  out.height = h;
  out.cx.assign(static_cast<size_t>(w) * h, 0.f);
  out.cy.assign(static_cast<size_t>(w) * h, 0.f);
  for (int v = 1; v + 1 < h; ++v) {
    for (int u = 1; u + 1 < w; ++u) {
      double gx = 0, gy = 0, s = 0, q = 0;
      // Convolution: kernel index (i, j) in [-1, 1]^2 meets X(u - j, v - i).
      for (int i = -1; i <= 1; ++i) {
        for (int j = -1; j <= 1; ++j) {
          const double x = image.pixels[static_cast<size_t>(v - i) * w + (u - j)];
          gx += kSx[i + 1][j + 1] * x;
          gy += kSy[i + 1][j + 1] * x;
          s += kW[i + 1][j + 1] * x;
          q += 16 * kW[i + 1][j + 1] * x * x;
        }
      }
      const double denom = std::sqrt(q - s * s + options.regularizer);
      out.cx[static_cast<size_t>(v) * w + u] = static_cast<float>(std::sqrt(2.0) * gx / denom);
      out.cy[static_cast<size_t>(v) * w + u] = static_cast<float>(std::sqrt(2.0) * gy / denom);
    }
  }
  return out;
}

CnsImage QuantizeCns(const CnsFloatImage& image) {
  CnsImage out = EmptyCns(image.width, image.height);
  for (int v = 0; v < image.height; ++v) {
    int8_t* dst = out.at(0, v);
    for (int u = 0; u < image.width; ++u) {
      const size_t i = static_cast<size_t>(v) * image.width + u;
      dst[2 * u] = internal::CnsQuantize(image.cx[i]);
      dst[2 * u + 1] = internal::CnsQuantize(image.cy[i]);
    }
  }
  return out;
}

CnsImage HalveCnsImage(const CnsImage& cns) {
  CnsImage out;
  out.width = cns.width / 2;
  out.height = cns.height / 2;
  out.stride = 2 * (out.width + 2 * CnsImage::kPad);
  out.data.assign(static_cast<size_t>(out.height + 2 * CnsImage::kPad) * out.stride, 0);
  if (out.width <= 0 || out.height <= 0) return out;
  for (int v = 1; v < out.height - 1; ++v) {
    const int8_t* a = cns.at(0, 2 * v);
    const int8_t* b = cns.at(0, 2 * v + 1);
    int8_t* o = out.at(0, v);
    // Component k of output pixel u: the 2x2 block's mean, rounded to
    // nearest (ties up): |sum| <= 508, so the mean stays in [-127, 127].
    for (int i = 2; i < 2 * (out.width - 1); ++i) {
      const int u = i >> 1, k = i & 1;
      const int sum = a[4 * u + k] + a[4 * u + 2 + k] + b[4 * u + k] + b[4 * u + 2 + k];
      o[i] = static_cast<int8_t>((sum + 2) >> 2);
    }
  }
  return out;
}

}  // namespace autograsp::perception
