// examples/character/raster.hpp — a small CPU rasterizer for the character pictures: an
// orthographic camera, a z-buffer, flat Lambert shading with a per-triangle colour, 2x2
// supersampling, a 5x7 bitmap font for labels, and PNG output through stb_image_write.
#pragma once

#include <dualq/vec3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <stb_image_write.h>

namespace character {

using rgb = std::array<float, 3>;

/// An RGB image with a depth buffer, drawn at `scale`x its size and averaged down on save.
class canvas {
 public:
  canvas(int width, int height, rgb background, int scale = 2)
      : width_(width * scale), height_(height * scale), scale_(scale),
        color_(static_cast<std::size_t>(width_ * height_), background),
        depth_(static_cast<std::size_t>(width_ * height_), std::numeric_limits<float>::infinity()) {}

  int width() const { return width_ / scale_; }
  /// Restricts triangle() to a rectangle (output pixels).
  void clip(int x, int y, int w, int h) {
    clip_x0_ = x * scale_;
    clip_y0_ = y * scale_;
    clip_x1_ = std::min(width_, (x + w) * scale_) - 1;
    clip_y1_ = std::min(height_, (y + h) * scale_) - 1;
  }
  int height() const { return height_ / scale_; }

  /// Fills the triangle with screen coordinates (x, y in output pixels, z = depth, smaller is
  /// nearer), in `color`, where it is nearer than what is drawn.
  void triangle(const dualq::vec3f& a, const dualq::vec3f& b, const dualq::vec3f& c, const rgb& color) {
    const float s = float(scale_);
    const float ax = a.x * s, ay = a.y * s, bx = b.x * s, by = b.y * s, cx = c.x * s, cy = c.y * s;
    const float area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
    if (area == 0) return;
    const int x0 = std::max(clip_x0_, int(std::floor(std::min({ax, bx, cx}))));
    const int x1 = std::min(clip_x1_, int(std::ceil(std::max({ax, bx, cx}))));
    const int y0 = std::max(clip_y0_, int(std::floor(std::min({ay, by, cy}))));
    const int y1 = std::min(clip_y1_, int(std::ceil(std::max({ay, by, cy}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const float px = float(x) + 0.5f, py = float(y) + 0.5f;
        const float w0 = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
        const float w1 = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
        const float w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const float z = w0 * a.z + w1 * b.z + w2 * c.z;
        const auto i = static_cast<std::size_t>(y * width_ + x);
        if (z < depth_[i]) {
          depth_[i] = z;
          color_[i] = color;
        }
      }
  }

  /// A filled rectangle in output pixels (no depth test), for frames and separators.
  void rectangle(int x, int y, int w, int h, const rgb& color) {
    for (int j = y * scale_; j < (y + h) * scale_; ++j)
      for (int i = x * scale_; i < (x + w) * scale_; ++i)
        if (i >= 0 && j >= 0 && i < width_ && j < height_) color_[static_cast<std::size_t>(j * width_ + i)] = color;
  }

  /// Text in a 5x7 pixel font (upper case, digits, a few signs), `size` output pixels a dot.
  void text(int x, int y, const std::string& s, const rgb& color, int size = 2) {
    for (const char ch : s) {
      const auto& g = glyph(ch);
      for (int row = 0; row < 7; ++row)
        for (int col = 0; col < 5; ++col)
          if (g[static_cast<std::size_t>(row)] & (0x10 >> col)) rectangle(x + col * size, y + row * size, size, size, color);
      x += 6 * size;
    }
  }

  /// Averages the supersamples and writes an 8-bit RGB PNG; true on success.
  bool write_png(const std::string& path) const {
    const int w = width(), h = height();
    std::vector<std::uint8_t> pixels(static_cast<std::size_t>(w * h * 3));
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < 3; ++k) {
          float sum = 0;
          for (int j = 0; j < scale_; ++j)
            for (int i = 0; i < scale_; ++i)
              sum += color_[static_cast<std::size_t>((y * scale_ + j) * width_ + x * scale_ + i)][static_cast<std::size_t>(k)];
          const float v = std::clamp(sum / float(scale_ * scale_), 0.0f, 1.0f);
          pixels[static_cast<std::size_t>((y * w + x) * 3 + k)] = static_cast<std::uint8_t>(std::lround(v * 255));
        }
    return stbi_write_png(path.c_str(), w, h, 3, pixels.data(), w * 3) != 0;
  }

 private:
  static const std::array<std::uint8_t, 7>& glyph(char c) {
    static const std::array<std::uint8_t, 7> blank{};
    struct entry {
      char c;
      std::array<std::uint8_t, 7> rows;
    };
    static const entry font[] = {
        // clang-format off
        {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
        {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E}},
        {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
        {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
        {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
        {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
        {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
        {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
        {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
        {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
        {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
        {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
        {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
        {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
        {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
        {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
        {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
        {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
        {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
        {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}}, {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
        {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
        {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}},
        {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}}, {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
        // clang-format on
    };
    const char u = (c >= 'a' && c <= 'z') ? char(c - 'a' + 'A') : c;
    for (const auto& e : font)
      if (e.c == u) return e.rows;
    return blank;
  }

  int width_, height_, scale_;
  int clip_x0_ = 0, clip_y0_ = 0, clip_x1_ = width_ - 1, clip_y1_ = height_ - 1;
  std::vector<rgb> color_;
  std::vector<float> depth_;
};

/// An orthographic camera: screen x = right · p, y = −up · p (image rows go down), depth =
/// −forward · p, mapped so that a world box fits a viewport.
struct camera {
  dualq::vec3f right, up, forward;  // orthonormal, forward = up × right... points at the viewer
  dualq::vec3f centre;
  float pixels_per_unit = 1;
  float viewport_x = 0, viewport_y = 0, viewport_w = 1, viewport_h = 1;

  dualq::vec3f project(const dualq::vec3f& p) const {
    const dualq::vec3f d = p - centre;
    return {viewport_x + viewport_w / 2 + pixels_per_unit * dualq::dot(right, d),
            viewport_y + viewport_h / 2 - pixels_per_unit * dualq::dot(up, d),
            -dualq::dot(forward, d)};
  }
};

/// Draws a triangle mesh with flat two-sided Lambert shading; colour per triangle.
inline void draw_mesh(canvas& c, const camera& cam, const std::vector<dualq::vec3f>& positions,
                      const std::vector<std::array<std::uint32_t, 3>>& triangles, const std::vector<rgb>& colors) {
  const dualq::vec3f light = dualq::normalize(0.4f * cam.right + 0.6f * cam.up + 1.0f * cam.forward);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const auto& tri = triangles[t];
    const dualq::vec3f& a = positions[tri[0]];
    const dualq::vec3f& b = positions[tri[1]];
    const dualq::vec3f& d = positions[tri[2]];
    const dualq::vec3f n = dualq::cross(b - a, d - a);
    const float len = dualq::length(n);
    const float lambert = len > 0 ? std::fabs(dualq::dot(n, light)) / len : 0.0f;
    const float shade = 0.25f + 0.75f * lambert;
    const rgb& base = colors[t];
    c.triangle(cam.project(a), cam.project(b), cam.project(d), {base[0] * shade, base[1] * shade, base[2] * shade});
  }
}

}  // namespace character
