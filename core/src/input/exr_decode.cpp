#include "input/exr_decode.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include "input/image_header.h"
#include "input/row_binarize.h"
#include "tutrace/error.h"

namespace tutrace::detail {
namespace {

constexpr unsigned char kMagic[4] = {0x76, 0x2f, 0x31, 0x01};
constexpr std::uint32_t kTiledFlag = 0x200, kLongNamesFlag = 0x400, kDeepFlag = 0x800, kMultiPartFlag = 0x1000;
// The most bytes one decoded chunk (lines or a row of tiles over the data window's
// width) may take: a hostile header cannot make OpenEXR allocate more.
constexpr std::int64_t kMaxChunkBytes = std::int64_t{512} << 20;

struct ExrChannel {
  std::string name;
  int bytes = 4;  // per sample: 2 for half
  int x_sampling = 1, y_sampling = 1;
};

struct Box {
  std::int64_t x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  std::int64_t width() const { return x1 - x0 + 1; }
  std::int64_t height() const { return y1 - y0 + 1; }
};

// What the header declares, read without OpenEXR.
struct ExrHeader {
  Box data, display;
  std::vector<ExrChannel> channels;
  int compression = 0;
  bool tiled = false;
  std::int64_t tile_width = 0, tile_height = 0;
};

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24;
}
std::int32_t sle32(const unsigned char* p) { return static_cast<std::int32_t>(le32(p)); }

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
  return {sle32(&v[0]), sle32(&v[4]), sle32(&v[8]), sle32(&v[12])};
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
    const std::int32_t type = sle32(&v[i]);
    if (type < 0 || type > 2) source.fail("corrupt OpenEXR channel list (pixel type " + std::to_string(type) + ")");
    c.bytes = type == 1 ? 2 : 4;
    c.x_sampling = sle32(&v[i + 8]);
    c.y_sampling = sle32(&v[i + 12]);
    i += 16;
    channels.push_back(std::move(c));
  }
  if (channels.empty()) source.fail("OpenEXR file without channels");
  return channels;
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
  const std::uint32_t version = le32(start + 4);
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
    if (name.empty()) break;
    const std::string type = readName(reader, name_limit, source);
    unsigned char size_bytes[4];
    if (reader.read(size_bytes, 4) != 4) source.fail("truncated OpenEXR header");
    const std::int32_t size = sle32(size_bytes);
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
    if (name == "tiles" && value.size() >= 8) h.tile_width = le32(&value[0]), h.tile_height = le32(&value[4]);
  }
  if (!seen_data || !seen_display || !seen_channels)
    source.fail("corrupt OpenEXR header (no dataWindow, displayWindow or channels attribute)");
  if (h.data.width() <= 0 || h.data.height() <= 0 || h.display.width() <= 0 || h.display.height() <= 0)
    source.fail("corrupt OpenEXR header (an empty data or display window)");
  if (h.tiled && (h.tile_width <= 0 || h.tile_height <= 0)) source.fail("corrupt OpenEXR header (no tile size)");
  return h;
}

int clampSide(std::int64_t side) { return static_cast<int>(std::min<std::int64_t>(side, 1 << 30)); }

// The windows, tiles, chunk table and chunk buffers fit the limits and the file.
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

// OpenEXR reads the ByteSource through this stream, in many small reads (attributes,
// offsets, chunk headers): a window of the file is kept.
class SourceStream : public Imf::IStream {
 public:
  explicit SourceStream(const ByteSource& source) : Imf::IStream(source.path().c_str()), source_(source) {}
  bool read(char c[], int n) override {
    if (n < 0 || static_cast<std::int64_t>(n) > source_.size() - position_)
      throw std::runtime_error("unexpected end of file");
    const auto count = static_cast<std::size_t>(n);
    if (count > kWindowBytes / 4) {
      source_.read(position_, c, count);
    } else {
      if (position_ < window_start_ || position_ + n > window_start_ + static_cast<std::int64_t>(window_.size())) {
        window_.resize(kWindowBytes);
        window_.resize(source_.read(position_, window_.data(), kWindowBytes));
        window_start_ = position_;
      }
      std::memcpy(c, window_.data() + (position_ - window_start_), count);
    }
    position_ += n;
    return position_ < source_.size();
  }
  std::uint64_t tellg() override { return static_cast<std::uint64_t>(position_); }
  void seekg(std::uint64_t pos) override {
    position_ = static_cast<std::int64_t>(std::min<std::uint64_t>(pos, static_cast<std::uint64_t>(source_.size())));
  }

 private:
  static constexpr std::size_t kWindowBytes = 256 * 1024;
  const ByteSource& source_;
  std::int64_t position_ = 0;
  std::vector<char> window_;
  std::int64_t window_start_ = 0;
};

bool hasChannel(const ExrHeader& h, const std::string& name) {
  return std::any_of(h.channels.begin(), h.channels.end(), [&](const ExrChannel& c) { return c.name == name; });
}

std::string channelList(const ExrHeader& h) {
  std::string list;
  for (const ExrChannel& c : h.channels) list += (list.empty() ? "" : ", ") + c.name;
  return list;
}

// `prefix` + A, else Y, else R; empty when the file has none of them.
std::string pickMatte(const ExrHeader& h, const std::string& prefix) {
  for (const char* name : {"A", "Y", "R"})
    if (hasChannel(h, prefix + name)) return prefix + name;
  return {};
}

// Which channels fill the decoded rows (1 or 3), and the mode that binarizes them.
struct ChannelChoice {
  std::vector<std::string> names;
  ChannelMode mode = ChannelMode::Any;
  std::string test;  // DecodedFrame::test
  bool has_alpha = false;
};

ChannelChoice chooseChannels(const ExrHeader& h, const DecodeOptions& options, const ByteSource& source) {
  ChannelChoice choice;
  const std::string available = "; the file's channels: " + channelList(h);
  if (!options.channel_name.empty() || options.mode == ChannelMode::Auto) {
    const std::string& asked = options.channel_name;
    std::string name = asked.empty() ? pickMatte(h, "") : hasChannel(h, asked) ? asked : pickMatte(h, asked + ".");
    if (name.empty() && asked.empty()) source.fail("no channel A, Y or R to read the matte from" + available + " (pick one with --channel NAME)");
    if (name.empty()) source.fail("no OpenEXR channel or layer " + asked + available);
    choice.names = {name};
    choice.test = "OpenEXR channel " + name;
    return choice;
  }
  choice.mode = options.mode;
  const bool rgb = hasChannel(h, "R") || hasChannel(h, "G") || hasChannel(h, "B");
  if (options.mode == ChannelMode::Alpha) {
    choice.has_alpha = hasChannel(h, "A");
    // Without A everything is opaque; a channel is still read so the data is checked.
    choice.names = {choice.has_alpha ? "A" : h.channels.front().name};
    choice.mode = choice.has_alpha ? ChannelMode::Any : ChannelMode::Alpha;
    return choice;
  }
  if (rgb)
    choice.names = {"R", "G", "B"};  // a missing one reads as 0
  else if (hasChannel(h, "Y"))
    choice.names = {"Y"};
  else
    source.fail(std::string("no colour channel (R, G, B or Y) for --channel ") + channelModeName(options.mode) + available);
  return choice;
}

DecodedFrame decodeWithOpenExr(const ExrHeader& h, const ChannelChoice& choice, const ByteSource& source,
                               const DecodeOptions& options) {
  SourceStream stream(source);
  Imf::InputFile file(stream, 0);
  const Imath::Box2i dw = file.header().dataWindow();
  if (dw.min.x != h.data.x0 || dw.min.y != h.data.y0 || dw.max.x != h.data.x1 || dw.max.y != h.data.y1)
    source.fail("inconsistent OpenEXR header");
  const int n = static_cast<int>(choice.names.size());
  const std::int64_t data_width = h.data.width();
  // Rows read at once: whole chunks (lines or rows of tiles), so none decodes twice.
  const std::int64_t chunk_rows = h.tiled ? h.tile_height : linesPerChunk(h.compression);
  const std::int64_t block = std::max<std::int64_t>(1, 128 / chunk_rows) * chunk_rows;
  std::vector<float> chunk(static_cast<std::size_t>(data_width * block * n));
  DecodedFrame out;
  out.width = static_cast<int>(h.display.width());
  out.height = static_cast<int>(h.display.height());
  out.channels = n;
  out.bits = std::all_of(h.channels.begin(), h.channels.end(), [](const ExrChannel& c) { return c.bytes == 2; }) ? 16 : 32;
  out.has_alpha = choice.has_alpha;
  out.test = choice.test;
  std::vector<float> row(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(n));
  // The columns of the display window the data window covers.
  const std::int64_t x_lo = std::max(h.data.x0, h.display.x0), x_hi = std::min(h.data.x1, h.display.x1);
  std::int64_t chunk_first = 0, chunk_last = -1;  // rows held in `chunk`
  binarizeRows<float>(out, choice.mode, options.threshold, 1, [&](int y) {
    const std::int64_t fy = h.display.y0 + y;
    std::fill(row.begin(), row.end(), 0.0f);
    if (fy < h.data.y0 || fy > h.data.y1 || x_lo > x_hi) return row.data();
    if (fy > chunk_last) {
      chunk_first = h.data.y0 + (fy - h.data.y0) / block * block;
      chunk_last = std::min(fy + block - 1, h.data.y1);
      Imf::FrameBuffer buffer;
      const Imath::Box2i window(Imath::V2i(dw.min.x, static_cast<int>(chunk_first)),
                                Imath::V2i(dw.max.x, static_cast<int>(chunk_last)));
      for (int c = 0; c < n; ++c)
        buffer.insert(choice.names[static_cast<std::size_t>(c)],
                      Imf::Slice::Make(Imf::FLOAT, chunk.data() + c, window, sizeof(float) * static_cast<std::size_t>(n),
                                       sizeof(float) * static_cast<std::size_t>(n * data_width)));
      file.setFrameBuffer(buffer);
      file.readPixels(static_cast<int>(chunk_first), static_cast<int>(chunk_last));
    }
    const float* src = chunk.data() + ((fy - chunk_first) * data_width + (x_lo - h.data.x0)) * n;
    std::copy(src, src + (x_hi - x_lo + 1) * n, row.begin() + (x_lo - h.display.x0) * n);
    return row.data();
  });
  return out;
}

}  // namespace

bool isExr(const ByteSource& source) {
  unsigned char start[4] = {};
  return source.read(0, start, 4) == 4 && std::memcmp(start, kMagic, 4) == 0;
}

DecodedFrame decodeExr(const ByteSource& source, const DecodeOptions& options) {
  const ExrHeader h = readExrHeader(source);
  checkExrSizes(h, source, options.max_pixels);
  const ChannelChoice choice = chooseChannels(h, options, source);
  try {
    return decodeWithOpenExr(h, choice, source, options);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    source.fail(std::string("corrupt or truncated OpenEXR (") + e.what() + ")");
  }
}

FrameSize readExrSize(const ByteSource& source) {
  const ExrHeader h = readExrHeader(source);
  return {clampSide(h.display.width()), clampSide(h.display.height())};
}

std::vector<std::string> exrChannelNames(const ByteSource& source) {
  std::vector<std::string> names;
  for (const ExrChannel& c : readExrHeader(source).channels) names.push_back(c.name);
  return names;
}

}  // namespace tutrace::detail
