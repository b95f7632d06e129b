#include "reports/render/png_file.hpp"

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <zlib.h>

namespace pedilab {

namespace {

using Bytes = std::vector<std::uint8_t>;

void put_u32(Bytes& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void put_u16(Bytes& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

// length, type, data, CRC of type and data (PNG spec, 5.3)
void put_chunk(Bytes& out, std::string_view type, const Bytes& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type.begin(), type.end());
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(out.size() - type_at));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

Bytes header(int width, int height) {
  Bytes ihdr;
  put_u32(ihdr, static_cast<std::uint32_t>(width));
  put_u32(ihdr, static_cast<std::uint32_t>(height));
  ihdr.insert(ihdr.end(), {8, 2, 0, 0, 0});  // 8 bits, truecolour, deflate, adaptive filters, no interlace
  Bytes out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  put_chunk(out, "IHDR", ihdr);
  return out;
}

// The zlib stream of the image, each row with the "up" filter (rendered scenes are flat areas).
Bytes compressed_rows(const RgbImage& image) {
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  Bytes filtered((stride + 1) * static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    std::uint8_t* row = filtered.data() + (stride + 1) * static_cast<std::size_t>(y);
    row[0] = 2;  // up
    const std::uint8_t* now = image.pixel(0, y);
    for (std::size_t i = 0; i < stride; ++i) {
      row[1 + i] = static_cast<std::uint8_t>(now[i] - (y > 0 ? now[i - stride] : 0));
    }
  }
  uLongf size = compressBound(static_cast<uLong>(filtered.size()));
  Bytes out(size);
  if (compress2(out.data(), &size, filtered.data(), static_cast<uLong>(filtered.size()), 6) != Z_OK) {
    throw std::runtime_error("PNG: zlib compression failed");
  }
  out.resize(size);
  return out;
}

void check_size(const RgbImage& image, int width, int height) {
  if (image.width != width || image.height != height ||
      image.rgb.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
    throw std::invalid_argument(fmt::format("PNG: a {}x{} frame in a {}x{} image", image.width, image.height, width, height));
  }
}

std::filesystem::path staging_path(const std::filesystem::path& path) {
  return path.parent_path() / (".tmp-" + path.filename().string());
}

void write_bytes(std::ofstream& file, const Bytes& bytes, const std::filesystem::path& path) {
  file.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!file) throw std::runtime_error(fmt::format("{}: cannot write", path.string()));
}

}  // namespace

void write_png(const std::filesystem::path& path, const RgbImage& image) {
  check_size(image, image.width, image.height);
  Bytes out = header(image.width, image.height);
  put_chunk(out, "IDAT", compressed_rows(image));
  put_chunk(out, "IEND", {});
  const std::filesystem::path staging = staging_path(path);
  {
    std::ofstream file(staging, std::ios::binary | std::ios::trunc);
    if (!file) throw std::runtime_error(fmt::format("{}: cannot create", staging.string()));
    write_bytes(file, out, staging);
  }
  std::error_code ec;
  std::filesystem::rename(staging, path, ec);
  if (ec) {
    std::filesystem::remove(staging, ec);
    throw std::runtime_error(fmt::format("{}: cannot rename into place", path.string()));
  }
}

AnimatedPngWriter::AnimatedPngWriter(std::filesystem::path path, int width, int height, int frames_per_second)
    : path_(std::move(path)), staging_(staging_path(path_)), width_(width), height_(height), fps_(frames_per_second) {
  file_.open(staging_, std::ios::binary | std::ios::trunc);
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot create", staging_.string()));
  Bytes out = header(width, height);
  frame_count_at_ = static_cast<std::streamoff>(out.size());
  Bytes actl;
  put_u32(actl, 0);  // frame count, rewritten by finish()
  put_u32(actl, 0);  // loop forever
  put_chunk(out, "acTL", actl);
  write_bytes(file_, out, staging_);
}

AnimatedPngWriter::~AnimatedPngWriter() {
  if (finished_) return;
  file_.close();
  std::error_code ec;
  std::filesystem::remove(staging_, ec);
}

void AnimatedPngWriter::add(const RgbImage& frame) {
  check_size(frame, width_, height_);
  Bytes out;
  Bytes fctl;
  put_u32(fctl, sequence_++);
  put_u32(fctl, static_cast<std::uint32_t>(width_));
  put_u32(fctl, static_cast<std::uint32_t>(height_));
  put_u32(fctl, 0);  // x offset
  put_u32(fctl, 0);  // y offset
  put_u16(fctl, 1);  // delay 1 / fps s
  put_u16(fctl, static_cast<std::uint16_t>(fps_));
  fctl.push_back(0);  // dispose: none
  fctl.push_back(0);  // blend: source
  put_chunk(out, "fcTL", fctl);
  Bytes data = compressed_rows(frame);
  if (frames_ == 0) {
    put_chunk(out, "IDAT", data);  // the first frame is also the still image
  } else {
    Bytes fdat;
    put_u32(fdat, sequence_++);
    fdat.insert(fdat.end(), data.begin(), data.end());
    put_chunk(out, "fdAT", fdat);
  }
  write_bytes(file_, out, staging_);
  ++frames_;
}

void AnimatedPngWriter::finish() {
  if (frames_ == 0) throw std::runtime_error(fmt::format("{}: an animation without frames", path_.string()));
  Bytes end;
  put_chunk(end, "IEND", {});
  write_bytes(file_, end, staging_);
  // acTL again with the true frame count (its CRC changes with it).
  Bytes actl_chunk;
  Bytes actl;
  put_u32(actl, frames_);
  put_u32(actl, 0);
  put_chunk(actl_chunk, "acTL", actl);
  file_.seekp(frame_count_at_);
  write_bytes(file_, actl_chunk, staging_);
  file_.close();
  if (!file_) throw std::runtime_error(fmt::format("{}: cannot write", staging_.string()));
  std::error_code ec;
  std::filesystem::rename(staging_, path_, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot rename into place", path_.string()));
  finished_ = true;
}

}  // namespace pedilab
