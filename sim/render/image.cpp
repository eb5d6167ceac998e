#include "sim/render/image.h"

#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "sim/files/atomic.h"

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

void WritePng(const std::string& path, int width, int height, const uint8_t* rgb, int compression) {
  const std::string tmp = path + ".tmp";
  FILE* file = std::fopen(tmp.c_str(), "wb");
  if (file == nullptr) throw std::runtime_error(path + ": cannot write");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(file);
    throw std::runtime_error(path + ": PNG encoding failed");
  }
  png_init_io(png, file);
  png_set_compression_level(png, compression);
  // no filter: on the rendered frames and the drawn boards, deflate alone is the fastest and the
  // smallest (a 1280 x 720 frame at level 3: 7.1 ms and 122 kB, against 9.4 ms and 123 kB with
  // the Sub filter on every row; a run's board: 1.8 ms and 17 kB against 2.6 ms and 21 kB; the
  // report's boards at level 6: 38 ms and 75 kB against 44 ms and 100 kB), and libpng's default
  // (trying all five filters on each row) took longer still
  png_set_filter(png, 0, PNG_FILTER_NONE);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, const_cast<png_bytep>(rgb + static_cast<size_t>(y) * width * 3));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot move into place");
  }
}

namespace {

void Put32(uint8_t* out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(v >> (24 - 8 * i));
}

// a buffer kept from one image to the next, not cleared when made (a bound of the compressed size
// is mostly never filled)
struct Buffer {
  std::unique_ptr<uint8_t[]> bytes;
  size_t capacity = 0;
  uint8_t* Of(size_t size) {
    if (size > capacity) bytes.reset(new uint8_t[size]), capacity = size;
    return bytes.get();
  }
};
}  // namespace

struct PngSequenceWriter::Buffers {
  Buffer filtered, deflated;
};

PngSequenceWriter::PngSequenceWriter(int level)
    : compressor_(libdeflate_alloc_compressor(std::clamp(level, 0, 12))),
      buffers_(std::make_unique<Buffers>()) {
  if (compressor_ == nullptr) throw std::runtime_error("PNG encoding: no memory for libdeflate");
}

PngSequenceWriter::~PngSequenceWriter() { libdeflate_free_compressor(compressor_); }

void PngSequenceWriter::Write(const std::string& path, int width, int height, const uint8_t* rgb) {
  // the rows, each after its filter type (0: none, as WritePng's)
  const size_t row = static_cast<size_t>(width) * 3, filtered_size = (row + 1) * height;
  uint8_t* filtered = buffers_->filtered.Of(filtered_size);
  for (int y = 0; y < height; ++y) {
    filtered[y * (row + 1)] = 0;
    std::copy_n(rgb + y * row, row, filtered + y * (row + 1) + 1);
  }
  const size_t bound = libdeflate_zlib_compress_bound(compressor_, filtered_size);
  uint8_t* deflated = buffers_->deflated.Of(bound);
  const size_t size =
      libdeflate_zlib_compress(compressor_, filtered, filtered_size, deflated, bound);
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
  Put32(tail, libdeflate_crc32(libdeflate_crc32(0, "IDAT", 4), deflated, size));
  Put32(tail + 16 - 4, libdeflate_crc32(0, "IEND", 4));

  WriteFileAtomic(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(head), sizeof(head));
    out.write(reinterpret_cast<const char*>(deflated), static_cast<std::streamsize>(size));
    out.write(reinterpret_cast<const char*>(tail), sizeof(tail));
  });
}

}  // namespace sim
