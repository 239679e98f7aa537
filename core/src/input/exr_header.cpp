#include "input/exr_header.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "input/image_header.h"

namespace tutrace::detail {
namespace {

constexpr unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr std::uint32_t kTiledFlag = 0x200, kLongNamesFlag = 0x400, kDeepFlag = 0x800, kMultiPartFlag = 0x1000;
// The most bytes one decoded chunk (lines or a row of tiles over the data window's
// width) may take: a hostile header cannot make OpenEXR allocate more.
constexpr std::int64_t kMaxChunkBytes = std::int64_t{512} << 20;


// Reads a NUL-terminated name of at most `limit` characters at `pos` (advanced past it).
std::string readName(ByteReader& reader, std::size_t limit, const ByteSource& source) {
  std::string name;
  for (;;) {
    const int c = reader.byte();
    if (c < 0) source.fail("truncated OpenEXR header");
    if (c == 0) return name;
    if (name.size() >= limit) source.fail("corrupt OpenEXR header (a name over " + std::to_string(limit) + " characters)");
    name += static_cast<char>(c);
  }
}

Box readBox(const std::vector<unsigned char>& v, const ByteSource& source) {
  if (v.size() != 16) source.fail("corrupt OpenEXR header (a window attribute of " + std::to_string(v.size()) + " bytes)");
  return {littleEndianInt32(&v[0]), littleEndianInt32(&v[4]), littleEndianInt32(&v[8]), littleEndianInt32(&v[12])};
}

std::vector<ExrChannel> readChannels(const std::vector<unsigned char>& v, std::size_t name_limit, const ByteSource& source) {
  std::vector<ExrChannel> channels;
  std::size_t i = 0;
  while (i < v.size() && v[i] != 0) {
    const auto end = std::find(v.begin() + static_cast<std::ptrdiff_t>(i), v.end(), 0);
    ExrChannel c;
    c.name.assign(v.begin() + static_cast<std::ptrdiff_t>(i), end);
    i = static_cast<std::size_t>(end - v.begin()) + 1;
    if (c.name.size() > name_limit || i + 16 > v.size()) source.fail("corrupt OpenEXR channel list");
    const std::int32_t type = littleEndianInt32(&v[i]);
    if (type < 0 || type > 2) source.fail("corrupt OpenEXR channel list (pixel type " + std::to_string(type) + ")");
    c.type = type;
    c.bytes = type == 1 ? 2 : 4;
    c.x_sampling = littleEndianInt32(&v[i + 8]);
    c.y_sampling = littleEndianInt32(&v[i + 12]);
    i += 16;
    channels.push_back(std::move(c));
  }
  if (channels.empty()) source.fail("OpenEXR file without channels");
  return channels;
}

}  // namespace

bool isExr(const ByteSource& source) {
  unsigned char start[4] = {};
  return source.read(0, start, 4) == 4 && std::memcmp(start, kMagic, 4) == 0;
}

int linesPerChunk(int compression) {
  switch (compression) {
    case 3: case 5: return 16;                  // ZIP, PXR24
    case 4: case 6: case 7: case 8: return 32;  // PIZ, B44, B44A, DWAA
    case 9: return 256;                         // DWAB
    default: return 1;
  }
}

ExrHeader readExrHeader(const ByteSource& source) {
  unsigned char start[8] = {};
  if (source.read(0, start, 8) != 8 || std::memcmp(start, kMagic, 4) != 0) source.fail("not an OpenEXR file");
  const std::uint32_t version = littleEndian32(start + 4);
  if ((version & 0xff) != 2) source.fail("unsupported OpenEXR version " + std::to_string(version & 0xff));
  if (version & kDeepFlag) source.fail("deep OpenEXR files are not supported (flat images only)");
  if (version & kMultiPartFlag) source.fail("multi-part OpenEXR files are not supported (single-part only)");
  const std::size_t name_limit = version & kLongNamesFlag ? 255 : 31;
  ExrHeader h;
  h.tiled = version & kTiledFlag;
  bool seen_data = false, seen_display = false, seen_channels = false;
  ByteReader reader(source, 8);
  for (;;) {
    const std::string name = readName(reader, name_limit, source);
    if (name.empty()) {
      h.table_offset = reader.position();
      break;
    }
    const std::string type = readName(reader, name_limit, source);
    unsigned char size_bytes[4];
    if (reader.read(size_bytes, 4) != 4) source.fail("truncated OpenEXR header");
    const std::int32_t size = littleEndianInt32(size_bytes);
    if (size < 0 || size > source.size() - reader.position())
      source.fail("truncated OpenEXR header (attribute " + name + " of " + std::to_string(size) + " bytes)");
    const bool wanted = name == "dataWindow" || name == "displayWindow" || name == "channels" ||
                        name == "compression" || name == "tiles";
    if (!wanted) {
      reader.skip(size);
      continue;
    }
    std::vector<unsigned char> value(static_cast<std::size_t>(size));
    if (reader.read(value.data(), value.size()) != value.size()) source.fail("truncated OpenEXR header");
    if (name == "dataWindow") h.data = readBox(value, source), seen_data = true;
    if (name == "displayWindow") h.display = readBox(value, source), seen_display = true;
    if (name == "channels") h.channels = readChannels(value, name_limit, source), seen_channels = true;
    if (name == "compression" && !value.empty()) h.compression = value[0];
    if (name == "tiles" && value.size() >= 8)
      h.tile_width = littleEndian32(&value[0]), h.tile_height = littleEndian32(&value[4]);
    if (name == "tiles" && value.size() >= 9) h.level_mode = value[8] & 0xf;
  }
  if (!seen_data || !seen_display || !seen_channels)
    source.fail("corrupt OpenEXR header (no dataWindow, displayWindow or channels attribute)");
  if (h.data.width() <= 0 || h.data.height() <= 0 || h.display.width() <= 0 || h.display.height() <= 0)
    source.fail("corrupt OpenEXR header (an empty data or display window)");
  if (h.tiled && (h.tile_width <= 0 || h.tile_height <= 0)) source.fail("corrupt OpenEXR header (no tile size)");
  return h;
}

int clampSide(std::int64_t side) { return static_cast<int>(std::min<std::int64_t>(side, 1 << 30)); }

void checkExrSizes(const ExrHeader& h, const ByteSource& source, std::int64_t max_pixels) {
  checkFrameSize(clampSide(h.display.width()), clampSide(h.display.height()), max_pixels, source);
  if (h.data.width() > (1 << 30) || h.data.height() > (1 << 30) || h.data.width() * h.data.height() > max_pixels)
    source.fail("OpenEXR data window too large: " + std::to_string(h.data.width()) + "x" +
                std::to_string(h.data.height()) + ", the limit is " + std::to_string(max_pixels) + " pixels");
  std::int64_t pixel_bytes = 0;
  for (const ExrChannel& c : h.channels) {
    if (c.x_sampling != 1 || c.y_sampling != 1)
      source.fail("subsampled OpenEXR channel " + c.name + " is not supported");
    pixel_bytes += c.bytes;
  }
  // Each chunk costs at least its offset (8 bytes) and its header in the file.
  std::int64_t chunks = 0, chunk_rows = 0;
  if (h.tiled) {
    if (h.tile_width > h.data.width() * 2 + 64 || h.tile_height > h.data.height() * 2 + 64)
      source.fail("corrupt OpenEXR header (tiles of " + std::to_string(h.tile_width) + "x" +
                  std::to_string(h.tile_height) + " over a data window of " + std::to_string(h.data.width()) + "x" +
                  std::to_string(h.data.height()) + ")");
    chunks = ((h.data.width() + h.tile_width - 1) / h.tile_width) * ((h.data.height() + h.tile_height - 1) / h.tile_height);
    chunk_rows = h.tile_height;
  } else {
    chunk_rows = linesPerChunk(h.compression);
    chunks = (h.data.height() + chunk_rows - 1) / chunk_rows;
  }
  if (chunks * 16 > source.size())
    source.fail("truncated OpenEXR file (" + std::to_string(chunks) + " chunks declared in " +
                std::to_string(source.size()) + " bytes)");
  if (h.data.width() * pixel_bytes * chunk_rows > kMaxChunkBytes)
    source.fail("OpenEXR chunks too large (" + std::to_string(h.channels.size()) + " channels of " +
                std::to_string(h.data.width()) + " pixels x " + std::to_string(chunk_rows) + " rows)");
}

}  // namespace tutrace::detail
