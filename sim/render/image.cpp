#include "sim/render/image.h"

#include <libdeflate.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace sim {

Image::Image(int w, int h, Rgb fill) : width(w), height(h), pixels(static_cast<size_t>(w) * h * 3) {
  for (size_t i = 0; i < pixels.size(); i += 3) {
    pixels[i] = fill.r, pixels[i + 1] = fill.g, pixels[i + 2] = fill.b;
  }
}

Rgb Image::at(int x, int y) const {
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  return {pixels[i], pixels[i + 1], pixels[i + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const size_t i = (static_cast<size_t>(y) * width + x) * 3;
  pixels[i] = c.r, pixels[i + 1] = c.g, pixels[i + 2] = c.b;
}

void Image::Disc(double cx, double cy, double r, Rgb c, double alpha) {
  const int x0 = static_cast<int>(std::floor(cx - r - 1)),
            x1 = static_cast<int>(std::ceil(cx + r + 1));
  const int y0 = static_cast<int>(std::floor(cy - r - 1)),
            y1 = static_cast<int>(std::ceil(cy + r + 1));
  for (int y = std::max(0, y0); y <= std::min(height - 1, y1); ++y) {
    for (int x = std::max(0, x0); x <= std::min(width - 1, x1); ++x) {
      // coverage of the pixel centre, antialiased over one pixel
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const double cover = std::clamp(r + 0.5 - d, 0.0, 1.0) * alpha;
      if (cover <= 0.0) continue;
      const Rgb old = at(x, y);
      auto mix = [cover](uint8_t a, uint8_t b) {
        return static_cast<uint8_t>(std::lround(a + (b - a) * cover));
      };
      set(x, y, {mix(old.r, c.r), mix(old.g, c.g), mix(old.b, c.b)});
    }
  }
}

void Image::Line(double x0, double y0, double x1, double y1, double w, Rgb c, double alpha) {
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.5)));
  for (int i = 0; i <= steps; ++i) {
    const double u = static_cast<double>(i) / steps;
    Disc(x0 + u * (x1 - x0), y0 + u * (y1 - y0), w / 2.0, c, alpha);
  }
}

void WritePng(const std::string& path, const Image& image, int compression) {
  WritePng(path, image.width, image.height, image.pixels.data(), compression);
}

namespace {

void Put32(uint8_t* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

// what a thread encodes with, kept from one image to the next: a run's frames are a few MB each,
// and buffers allocated for each would cost more in the kernel (pages mapped and cleared) than
// their deflating saves
struct Encoder {
  std::vector<std::unique_ptr<libdeflate_compressor, void (*)(libdeflate_compressor*)>> levels;
  std::vector<uint8_t> filtered, deflated;
  libdeflate_compressor* At(int level) {
    while (static_cast<int>(levels.size()) <= level)
      levels.emplace_back(nullptr, libdeflate_free_compressor);
    if (!levels[level]) levels[level].reset(libdeflate_alloc_compressor(level));
    return levels[level].get();
  }
};

}  // namespace

void WritePng(const std::string& path, int width, int height, const uint8_t* rgb, int compression) {
  thread_local Encoder encoder;
  // the rows, each after its filter type (0: none; on the rendered frames and the drawn boards
  // deflate alone is the fastest and the smallest: a 1280 x 720 frame at zlib's level 3 took
  // 7.1 ms for 122 kB, against 9.4 ms and 123 kB with the Sub filter on every row, and libpng's
  // default, trying all five filters on each row, longer still)
  const size_t row = static_cast<size_t>(width) * 3;
  std::vector<uint8_t>& filtered = encoder.filtered;
  filtered.resize((row + 1) * height);
  for (int y = 0; y < height; ++y) {
    filtered[y * (row + 1)] = 0;
    std::copy_n(rgb + y * row, row, filtered.data() + y * (row + 1) + 1);
  }
  // libdeflate: the same stream format as zlib's, a third less time for smaller files (a frame at
  // its level 1: 3.9 ms and 102 kB, against zlib's level 3: 5.5 ms and 114 kB)
  libdeflate_compressor* compressor = encoder.At(std::clamp(compression, 0, 12));
  if (compressor == nullptr) throw std::runtime_error(path + ": PNG encoding failed (no memory)");
  std::vector<uint8_t>& deflated = encoder.deflated;
  deflated.resize(libdeflate_zlib_compress_bound(compressor, filtered.size()));
  const size_t size = libdeflate_zlib_compress(compressor, filtered.data(), filtered.size(),
                                               deflated.data(), deflated.size());
  if (size == 0) throw std::runtime_error(path + ": PNG encoding failed");

  // the signature; the header (8-bit RGB, deflate, PNG's filtering, not interlaced); the image
  // data in one chunk; the end. Each chunk: its length, type, data, and the CRC of type and data.
  uint8_t head[8 + 25 + 8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  uint8_t* ihdr = head + 8;
  Put32(ihdr, 13);
  std::copy_n("IHDR", 4, ihdr + 4);
  Put32(ihdr + 8, static_cast<uint32_t>(width));
  Put32(ihdr + 12, static_cast<uint32_t>(height));
  const uint8_t format[5] = {8, 2, 0, 0, 0};
  std::copy_n(format, 5, ihdr + 16);
  Put32(ihdr + 21, libdeflate_crc32(0, ihdr + 4, 17));
  Put32(ihdr + 25, static_cast<uint32_t>(size));
  std::copy_n("IDAT", 4, ihdr + 29);
  uint8_t tail[4 + 12] = {0, 0, 0, 0, 0, 0, 0, 0, 'I', 'E', 'N', 'D'};
  Put32(tail, libdeflate_crc32(libdeflate_crc32(0, "IDAT", 4), deflated.data(), size));
  Put32(tail + 16 - 4, libdeflate_crc32(0, "IEND", 4));

  const std::string tmp = path + ".tmp";
  FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(path + ": cannot write");
  const bool written = std::fwrite(head, 1, sizeof(head), file) == sizeof(head) &&
                       std::fwrite(deflated.data(), 1, size, file) == size &&
                       std::fwrite(tail, 1, sizeof(tail), file) == sizeof(tail);
  if (std::fclose(file) != 0 || !written) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw std::runtime_error(path + ": cannot move into place");
}

}  // namespace sim
