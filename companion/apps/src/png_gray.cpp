// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/png_gray.hpp"

#include <zlib.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

namespace perch::companion {
namespace {

void put_be32(std::vector<uint8_t>& out, uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<uint8_t>(v >> shift));
}

// One chunk: length, type, data, CRC-32 of type and data (PNG spec 5.3).
void put_chunk(std::vector<uint8_t>& out, const char type[4], const uint8_t* data, size_t n) {
  put_be32(out, static_cast<uint32_t>(n));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data, data + n);
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(n + 4));
  put_be32(out, static_cast<uint32_t>(crc));
}

}  // namespace

Status write_png_gray(const cv::Mat& gray, const std::string& path, double dots_per_inch) {
  if (gray.type() != CV_8UC1 || gray.empty())
    return make_error(path + ": only a non-empty 8-bit gray image can be written");
  const auto w = static_cast<uint32_t>(gray.cols), h = static_cast<uint32_t>(gray.rows);
  // Each row: filter type 0 (none), then the pixels.
  std::vector<uint8_t> raw;
  raw.reserve(static_cast<size_t>(h) * (w + 1));
  for (int r = 0; r < gray.rows; ++r) {
    raw.push_back(0);
    const uint8_t* row = gray.ptr<uint8_t>(r);
    raw.insert(raw.end(), row, row + w);
  }
  uLongf packed_n = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> packed(packed_n);
  if (compress2(packed.data(), &packed_n, raw.data(), static_cast<uLong>(raw.size()),
                Z_BEST_COMPRESSION) != Z_OK) {
    return make_error(path + ": cannot compress the image (zlib)");
  }
  std::vector<uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<uint8_t> ihdr;
  put_be32(ihdr, w);
  put_be32(ihdr, h);
  ihdr.insert(ihdr.end(), {8, 0, 0, 0, 0});  // depth 8, gray, deflate, filter 0, no interlace
  put_chunk(png, "IHDR", ihdr.data(), ihdr.size());
  if (dots_per_inch > 0.0) {
    const auto ppm = static_cast<uint32_t>(std::lround(dots_per_inch / 0.0254));
    std::vector<uint8_t> phys;
    put_be32(phys, ppm);
    put_be32(phys, ppm);
    phys.push_back(1);  // unit: the metre
    put_chunk(png, "pHYs", phys.data(), phys.size());
  }
  put_chunk(png, "IDAT", packed.data(), packed_n);
  put_chunk(png, "IEND", nullptr, 0);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return make_error(path + ": cannot create: " + std::strerror(errno));
  const bool written = std::fwrite(png.data(), 1, png.size(), f) == png.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) return make_error(path + ": cannot write PNG: " + std::strerror(errno));
  return ok_status();
}

}  // namespace perch::companion
