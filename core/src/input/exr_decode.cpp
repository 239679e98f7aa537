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

#include "input/exr_chunks.h"
#include "input/exr_header.h"
#include "input/image_header.h"
#include "input/row_binarize.h"
#include "tutrace/error.h"

namespace tutrace::detail {
namespace {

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

// The decoded frame's description, before its masks.
DecodedFrame frameFor(const ExrHeader& h, const ChannelChoice& choice) {
  DecodedFrame out;
  out.width = static_cast<int>(h.display.width());
  out.height = static_cast<int>(h.display.height());
  out.channels = static_cast<int>(choice.names.size());
  out.bits = std::all_of(h.channels.begin(), h.channels.end(), [](const ExrChannel& c) { return c.bytes == 2; }) ? 16 : 32;
  out.has_alpha = choice.has_alpha;
  out.test = choice.test;
  return out;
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
  DecodedFrame out = frameFor(h, choice);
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

// One half or float channel through OpenEXR (the other compressions, or chunks the
// direct path does not read): its samples read as stored and tested where they lie, no
// float image.
DecodedFrame decodeSamplesWithOpenExr(const ExrHeader& h, const ChannelChoice& choice, std::size_t channel,
                                      const ByteSource& source, const DecodeOptions& options) {
  SourceStream stream(source);
  Imf::InputFile file(stream, 0);
  const Imath::Box2i dw = file.header().dataWindow();
  if (dw.min.x != h.data.x0 || dw.min.y != h.data.y0 || dw.max.x != h.data.x1 || dw.max.y != h.data.y1)
    source.fail("inconsistent OpenEXR header");
  const bool half = h.channels[channel].type == 1;
  const std::size_t sample_bytes = half ? 2 : 4;
  const std::int64_t data_width = h.data.width();
  const std::int64_t chunk_rows = h.tiled ? h.tile_height : linesPerChunk(h.compression);
  const std::int64_t block = std::max<std::int64_t>(1, 128 / chunk_rows) * chunk_rows;
  std::vector<unsigned char> chunk(static_cast<std::size_t>(data_width * block) * sample_bytes);
  DecodedFrame out = frameFor(h, choice);
  out.color = BitMask(out.width, out.height);
  const ExrSampleTest test = exrSampleTest(half, options.threshold);
  const std::int64_t x_lo = std::max(h.data.x0, h.display.x0), x_hi = std::min(h.data.x1, h.display.x1);
  const std::int64_t y_lo = std::max(h.data.y0, h.display.y0), y_hi = std::min(h.data.y1, h.display.y1);
  if (x_lo > x_hi) return out;
  for (std::int64_t first = h.data.y0; first <= y_hi; first += block) {
    const std::int64_t last = std::min(first + block - 1, h.data.y1);
    if (last < y_lo) continue;
    Imf::FrameBuffer buffer;
    const Imath::Box2i window(Imath::V2i(dw.min.x, static_cast<int>(first)), Imath::V2i(dw.max.x, static_cast<int>(last)));
    buffer.insert(choice.names.front(), Imf::Slice::Make(half ? Imf::HALF : Imf::FLOAT, chunk.data(), window, sample_bytes,
                                                         sample_bytes * static_cast<std::size_t>(data_width)));
    file.setFrameBuffer(buffer);
    file.readPixels(static_cast<int>(first), static_cast<int>(last));
    for (std::int64_t y = std::max(first, y_lo); y <= std::min(last, y_hi); ++y)
      testExrSamples(test, chunk.data() + static_cast<std::size_t>((y - first) * data_width + (x_lo - h.data.x0)) * sample_bytes,
                     x_hi - x_lo + 1, out.color.row(static_cast<int>(y - h.display.y0)), x_lo - h.display.x0);
  }
  return out;
}

}  // namespace

DecodedFrame decodeExr(const ByteSource& source, const DecodeOptions& options) {
  const ExrHeader h = readExrHeader(source);
  checkExrSizes(h, source, options.max_pixels);
  const ChannelChoice choice = chooseChannels(h, options, source);
  // One channel tested as it is: straight from the chunks when they are plain, ZIP or PIZ.
  std::size_t channel = h.channels.size();
  if (choice.names.size() == 1 && choice.mode == ChannelMode::Any)
    channel = static_cast<std::size_t>(
        std::find_if(h.channels.begin(), h.channels.end(), [&](const ExrChannel& c) { return c.name == choice.names[0]; }) -
        h.channels.begin());
  const bool testable = exrSamplesTestable(h, channel, options.threshold);
  if (testable && exrChunksFit(h, channel, options.threshold)) {
    DecodedFrame out = frameFor(h, choice);
    out.color = BitMask(out.width, out.height);
    if (decodeExrChunks(h, channel, options.threshold, source, out.color)) return out;
  }
  try {
    if (testable) return decodeSamplesWithOpenExr(h, choice, channel, source, options);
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
