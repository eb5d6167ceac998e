// RGB images: PNG encoding (deflated by libdeflate) and a few raster drawing helpers for figures.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace sim {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

struct Image {
  Image() = default;
  Image(int w, int h, Rgb fill = {255, 255, 255});

  int width = 0, height = 0;
  std::vector<uint8_t> pixels;  // rows top to bottom, 3 bytes a pixel

  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb c);
  // a filled disc of radius r (pixels), blended with `alpha`
  void Disc(double x, double y, double r, Rgb c, double alpha = 1.0);
  // a line of width w (pixels) from (x0, y0) to (x1, y1)
  void Line(double x0, double y0, double x1, double y1, double w, Rgb c, double alpha = 1.0);
};

// Writes a PNG (deterministic bytes for the same pixels), in place whole (written beside it, then
// renamed). compression: libdeflate's level, 0-12 (1 the fastest, 6 like zlib's default).
void WritePng(const std::string& path, const Image& image, int compression = 6);
void WritePng(const std::string& path, int width, int height, const uint8_t* rgb_top_down,
              int compression = 6);

}  // namespace sim
