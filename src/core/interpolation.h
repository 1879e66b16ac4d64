#pragma once
// Bilinear sampling of images at sub-pixel positions, with the exact derivative of the
// interpolant, in the caller's precision S (float in the trackers' and factors' per-pixel loops,
// double where a factor's error() is evaluated). One implementation for tracking and the factors.
// These run inside every per-pixel loop, so they are inline and unchecked: the caller keeps
// (x, y) inside [0, w−1] × [0, h−1] (see in_interpolation_domain). Pixel centres are at integer
// coordinates.
#include <Eigen/Core>
#include <cstddef>

#include "core/image.h"

namespace df {

/// True where bilinear sampling of a width × height image reads only pixels inside it.
template <typename S>
inline bool in_interpolation_domain(int width, int height, S x, S y) {
  return x >= S(0) && y >= S(0) && x <= S(width - 1) && y <= S(height - 1);
}
template <typename S>
inline bool in_interpolation_domain(const ImageF& img, S x, S y) {
  return in_interpolation_domain(img.width(), img.height(), x, y);
}

/// The 2×2 stencil of (x, y): top-left pixel and fractional offsets.
template <typename S>
struct BilinearStencil {
  int x0, y0;
  S ax, ay;
  BilinearStencil(int width, int height, S x, S y) {
    x0 = static_cast<int>(x);
    y0 = static_cast<int>(y);
    // On the last row/column step back one pixel so that the stencil stays inside.
    if (x0 >= width - 1) x0 = width - 2;
    if (y0 >= height - 1) y0 = height - 2;
    ax = x - S(x0);
    ay = y - S(y0);
  }
  /// Weights of (x0, y0), (x0+1, y0), (x0, y0+1), (x0+1, y0+1).
  Eigen::Matrix<S, 4, 1> weights() const {
    return {(S(1) - ax) * (S(1) - ay), ax * (S(1) - ay), (S(1) - ax) * ay, ax * ay};
  }
  /// Value and (d/dx, d/dy) of the interpolant of the four corner values v.
  Eigen::Matrix<S, 3, 1> interpolate(const S v[4]) const {
    const S top = v[0] + ax * (v[1] - v[0]);
    const S bottom = v[2] + ax * (v[3] - v[2]);
    const S dx = (S(1) - ay) * (v[1] - v[0]) + ay * (v[3] - v[2]);
    return {top + ay * (bottom - top), dx, bottom - top};
  }
};

/// Bilinear value at (x, y).
template <typename S>
inline S bilinear(const ImageF& img, S x, S y) {
  const BilinearStencil<S> s(img.width(), img.height(), x, y);
  const float* r0 = img.row(s.y0) + s.x0;
  const float* r1 = r0 + img.width();
  const S top = S(r0[0]) + s.ax * (S(r0[1]) - S(r0[0]));
  const S bottom = S(r1[0]) + s.ax * (S(r1[1]) - S(r1[0]));
  return top + s.ay * (bottom - top);
}

/// Bilinear value and its exact derivative at (x, y): (value, d/dx, d/dy).
template <typename S>
inline Eigen::Matrix<S, 3, 1> bilinear_with_gradient(const ImageF& img, S x, S y) {
  const BilinearStencil<S> s(img.width(), img.height(), x, y);
  const float* r0 = img.row(s.y0) + s.x0;
  const float* r1 = r0 + img.width();
  const S v[4] = {S(r0[0]), S(r0[1]), S(r1[0]), S(r1[1])};
  return s.interpolate(v);
}

/// Bilinear values of `img`, `gx`, `gy` (same size) at (x, y) on one shared stencil: the image
/// and its sampled gradients, as the photometric factor needs them per pixel.
template <typename S>
inline Eigen::Matrix<S, 3, 1> bilinear3(const ImageF& img, const ImageF& gx, const ImageF& gy, S x, S y) {
  const BilinearStencil<S> s(img.width(), img.height(), x, y);
  const Eigen::Matrix<S, 4, 1> w = s.weights();
  const std::size_t i0 = std::size_t(s.y0) * img.width() + s.x0, i1 = i0 + img.width();
  const auto blend = [&](const float* d) {
    return w[0] * S(d[i0]) + w[1] * S(d[i0 + 1]) + w[2] * S(d[i1]) + w[3] * S(d[i1 + 1]);
  };
  return {blend(img.data()), blend(gx.data()), blend(gy.data())};
}

}  // namespace df
