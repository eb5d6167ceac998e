// RGB images: PNG encoding (libpng; libdeflate for sequences) and a few raster drawing helpers
// for figures.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

struct libdeflate_compressor;  // (libdeflate.h)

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
// renamed). compression: zlib's level 0-9 (libpng's writer: little to set up, for single images).
void WritePng(const std::string& path, const Image& image, int compression = 6);
void WritePng(const std::string& path, int width, int height, const uint8_t* rgb_top_down,
              int compression = 6);

// Writes PNGs one after another (a run's frames), each as WritePng would write its pixels, deflated
// by libdeflate: a third less time than zlib for each frame (at level 1: 3.9 ms and 102 kB for a
// 1280 x 720 frame, against zlib's level 3: 5.5 ms and 114 kB), but its compressor and buffers
// take longer to make than a single small image takes to deflate with zlib (a run's whiteboard).
// One writer for one thread.
class PngSequenceWriter {
 public:
  explicit PngSequenceWriter(int level);  // libdeflate's level, 0-12
  ~PngSequenceWriter();
  PngSequenceWriter(const PngSequenceWriter&) = delete;
  PngSequenceWriter& operator=(const PngSequenceWriter&) = delete;
  void Write(const std::string& path, int width, int height, const uint8_t* rgb_top_down);

 private:
  ::libdeflate_compressor* compressor_;
  struct Buffers;
  std::unique_ptr<Buffers> buffers_;
};

}  // namespace sim
