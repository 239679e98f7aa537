// The bad-input battery for OpenEXR, TIFF and video files: truncated files, absurd or
// empty sizes, sample formats that are not read, a missing --channel, a video without
// frames or whose frames change size. Every case once through the library and once
// through the `tutrace` executable: exit 1, the message names the file, the frame and
// the problem, nothing is written, no signal.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "mask_test_support.h"
#include "matte_writers.h"
#include "tutrace/error.h"
#include "tutrace/mask_sequence.h"

namespace tutrace {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

constexpr int kW = 40, kH = 30;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string le16(std::uint32_t v) { return {static_cast<char>(v & 0xff), static_cast<char>((v >> 8) & 0xff)}; }
std::string le32(std::uint32_t v) { return le16(v & 0xffff) + le16(v >> 16); }

void edit(const std::string& path, const std::function<void(std::string&)>& change) {
  std::string bytes = testing::readFile(path);
  change(bytes);
  testing::writeFile(path, bytes);
}

// --- OpenEXR ---------------------------------------------------------------------

std::string exrName(int k) { return "m.000" + std::to_string(k) + ".exr"; }

// Frame k's matte, 1 inside a square moving right, row by row.
std::vector<float> squareMatte(int k) {
  std::vector<float> v;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) v.push_back(y >= 5 && y < 20 && x >= 5 + k && x < 25 + k ? 1.0f : 0.0f);
  return v;
}

void writeExrFrames(const std::string& dir, int count = 3) {
  for (int k = 0; k < count; ++k) {
    const testing::ExrSpec s{kW, kH, 0, 0, 0, 0, true, false, true, {{"A", squareMatte(k)}}};
    ASSERT_TRUE(testing::writeExr(dir + "/" + exrName(k), s));
  }
}

// The offset of the value of the OpenEXR header attribute `name`.
std::size_t exrAttribute(const std::string& bytes, const std::string& name) {
  const std::size_t at = bytes.find(name + '\0');
  EXPECT_NE(at, std::string::npos) << name;
  const std::size_t type_end = bytes.find('\0', at + name.size() + 1);
  return type_end + 1 + 4;  // past the type name and the value's size
}

void setLe32(std::string& bytes, std::size_t at, std::int32_t v) { bytes.replace(at, 4, le32(static_cast<std::uint32_t>(v))); }

// --- TIFF --------------------------------------------------------------------------

std::string tiffName(int k) { return "m.000" + std::to_string(k) + ".tif"; }

void writeTiffFrames(const std::string& dir, int count = 3) {
  for (int k = 0; k < count; ++k) {
    testing::TiffPage p{kW, kH, 1, 8, {}};
    for (const float v : squareMatte(k)) p.samples.push_back(255.0 * v);
    ASSERT_TRUE(testing::writeTiff(dir + "/" + tiffName(k), {p}));
  }
}

// A little-endian TIFF of one uncompressed strip, byte by byte, so any size, sample
// format or photometric interpretation can be declared; `data_bytes` of 0x80 follow
// (then a grey colour map for a palette image).
std::string tiffFile(std::uint32_t width, std::uint32_t height, int bits, int format, int photometric,
                     std::size_t data_bytes) {
  struct Entry { std::uint16_t tag, type; std::uint32_t count, value; };
  constexpr std::uint16_t kShort = 3, kLong = 4;
  const bool palette = photometric == 3;
  const std::uint32_t colours = palette ? 3u << bits : 0;
  std::vector<Entry> entries = {{256, kLong, 1, width},
                                {257, kLong, 1, height},
                                {258, kShort, 1, static_cast<std::uint32_t>(bits)},
                                {259, kShort, 1, 1},
                                {262, kShort, 1, static_cast<std::uint32_t>(photometric)},
                                {273, kLong, 1, 0},
                                {277, kShort, 1, 1},
                                {278, kLong, 1, height},
                                {279, kLong, 1, static_cast<std::uint32_t>(data_bytes)}};
  if (palette) entries.push_back({320, kShort, colours, 0});
  entries.push_back({339, kShort, 1, static_cast<std::uint32_t>(format)});
  const auto data_offset = static_cast<std::uint32_t>(8 + 2 + entries.size() * 12 + 4);
  const auto map_offset = static_cast<std::uint32_t>(data_offset + data_bytes);
  std::string t = std::string("II*\0", 4) + le32(8) + le16(static_cast<std::uint32_t>(entries.size()));
  for (const Entry& e : entries) {
    const std::uint32_t value = e.tag == 273 ? data_offset : e.tag == 320 ? map_offset : e.value;
    t += le16(e.tag) + le16(e.type) + le32(e.count) + (e.type == kShort && e.count == 1 ? le16(value) + le16(0) : le32(value));
  }
  t += le32(0) + std::string(data_bytes, '\x80');
  for (std::uint32_t i = 0; i < colours; ++i) t += le16((i % (colours / 3)) * 257);
  return t;
}

// --- Video -------------------------------------------------------------------------

std::vector<testing::VideoFrame> squares(int w, int h, int count) {
  std::vector<testing::VideoFrame> frames;
  for (int k = 0; k < count; ++k) {
    testing::VideoFrame f;
    f.luma.assign(static_cast<std::size_t>(w * h), 0);
    for (int y = h / 5; y < h * 3 / 5; ++y)
      for (int x = w / 5 + k; x < w * 3 / 5 + k; ++x) f.luma[static_cast<std::size_t>(y * w + x)] = 255;
    frames.push_back(f);
  }
  return frames;
}

// This libavcodec cannot write the video the case needs: the case is left out.
void noVideo(const std::string& why) { std::fprintf(stderr, "case left out: %s\n", why.c_str()); }

// --- The battery -------------------------------------------------------------------

struct HeaderCase {
  const char* name;
  std::function<void(const std::string& dir)> make;  // writes nothing when FFmpeg cannot
  std::string input;    // the input, in the folder ("": the folder itself)
  std::string file;     // named in the message
  int frame;            // named in the message; -1: whichever the decoder reaches first
  std::string problem;  // in the message
  std::string channel = "";  // --channel
};

std::vector<HeaderCase> headerCases() {
  return {
      {"OpenEXR cut inside its last chunk",
       [](const std::string& d) {
         writeExrFrames(d);
         edit(d + "/" + exrName(1), [](std::string& b) { b.resize(b.size() - 10); });
       },
       "", exrName(1), 1, "OpenEXR"},
      {"OpenEXR chunk of garbage",
       [](const std::string& d) {
         writeExrFrames(d);
         edit(d + "/" + exrName(1), [](std::string& b) { std::fill(b.end() - 12, b.end(), '\x55'); });
       },
       "", exrName(1), 1, "corrupt or truncated OpenEXR"},
      {"OpenEXR cut inside its header",
       [](const std::string& d) {
         writeExrFrames(d);
         edit(d + "/" + exrName(2), [](std::string& b) { b.resize(40); });
       },
       "", exrName(2), 2, "truncated OpenEXR header"},
      {"OpenEXR of 100000x100000",
       [](const std::string& d) {
         writeExrFrames(d, 1);
         edit(d + "/" + exrName(0), [](std::string& b) {
           for (const char* window : {"dataWindow", "displayWindow"}) {
             const std::size_t at = exrAttribute(b, window);
             setLe32(b, at + 8, 99999), setLe32(b, at + 12, 99999);
           }
         });
       },
       "", exrName(0), 0, "too large"},
      {"OpenEXR of 0x30",
       [](const std::string& d) {
         writeExrFrames(d, 1);
         edit(d + "/" + exrName(0), [](std::string& b) { setLe32(b, exrAttribute(b, "displayWindow") + 8, -1); });
       },
       "", exrName(0), 0, "empty data or display window"},
      {"OpenEXR subsampled channel",
       [](const std::string& d) {
         writeExrFrames(d, 2);
         edit(d + "/" + exrName(1), [](std::string& b) {
           const std::size_t a = exrAttribute(b, "channels");  // "A\0", type, pLinear + 3 reserved, x sampling
           setLe32(b, a + 2 + 8, 2);
         });
       },
       "", exrName(1), 1, "subsampled OpenEXR channel A"},
      {"multi-part OpenEXR",
       [](const std::string& d) {
         writeExrFrames(d, 2);
         edit(d + "/" + exrName(0), [](std::string& b) { b[5] = static_cast<char>(b[5] | 0x10); });
       },
       "", exrName(0), 0, "multi-part OpenEXR"},
      {"--channel names no OpenEXR channel", [](const std::string& d) { writeExrFrames(d); }, "", exrName(0), 0,
       "no OpenEXR channel or layer matte", "matte"},
      {"truncated TIFF",
       [](const std::string& d) {
         writeTiffFrames(d);
         edit(d + "/" + tiffName(1), [](std::string& b) { b.resize(b.size() / 2); });
       },
       "", tiffName(1), 1, "TIFF"},
      {"TIFF strip cut short",
       [](const std::string& d) {
         writeTiffFrames(d, 1);
         testing::writeFile(d + "/" + tiffName(1), tiffFile(kW, kH, 8, 1, 1, kW * kH).substr(0, 200));
       },
       "", tiffName(1), 1, "TIFF"},
      {"TIFF of 100000x100000",
       [](const std::string& d) { testing::writeFile(d + "/" + tiffName(0), tiffFile(100000, 100000, 8, 1, 1, 64)); },
       "", tiffName(0), 0, "too large"},
      {"TIFF of 0x30", [](const std::string& d) { testing::writeFile(d + "/" + tiffName(0), tiffFile(0, kH, 8, 1, 1, 64)); },
       "", tiffName(0), 0, "TIFF"},
      {"TIFF of signed 16-bit samples",
       [](const std::string& d) {
         writeTiffFrames(d, 1);
         testing::writeFile(d + "/" + tiffName(1), tiffFile(kW, kH, 16, 2, 1, kW * kH * 2));
       },
       "", tiffName(1), 1, "unsupported TIFF samples (16-bit, format 2)"},
      {"bilevel TIFF", [](const std::string& d) { testing::writeFile(d + "/" + tiffName(0), tiffFile(kW, kH, 1, 1, 1, 200)); },
       "", tiffName(0), 0, "unsupported TIFF samples (1-bit"},
      {"palette TIFF", [](const std::string& d) { testing::writeFile(d + "/" + tiffName(0), tiffFile(kW, kH, 8, 1, 3, kW * kH)); },
       "", tiffName(0), 0, "unsupported TIFF layout (photometric 3"},
      {"--channel on a TIFF", [](const std::string& d) { writeTiffFrames(d); }, "", tiffName(0), 0,
       "names an OpenEXR channel", "matte"},
      {"AVI without frames",
       [](const std::string& d) {
         std::string error;
         if (!testing::writeVideo(d + "/empty.avi", "ffv1", "gray", kW, kH, 25, 1, {}, &error)) return noVideo(error);
       },
       "empty.avi", "empty.avi", 0, "the video has no frames"},
      {"Matroska without frames",
       [](const std::string& d) {
         std::string error;
         if (!testing::writeVideo(d + "/empty.mkv", "ffv1", "gray", kW, kH, 25, 1, {}, &error)) return noVideo(error);
       },
       "empty.mkv", "empty.mkv", 0, "it ends before its first frame"},
      {"truncated video",
       [](const std::string& d) {
         std::string error;
         if (!testing::writeVideo(d + "/cut.mkv", "ffv1", "gray", kW, kH, 25, 1, squares(kW, kH, 8), &error))
           return noVideo(error);
         edit(d + "/cut.mkv", [](std::string& b) { b.resize(b.size() * 2 / 3); });
       },
       "cut.mkv", "cut.mkv", 0, "video"},
      {"video whose frames change size",
       [](const std::string& d) {
         // Two MPEG transport streams back to back: the second one's frames are larger.
         std::string error;
         const std::vector<std::pair<int, int>> sizes = {{kW, kH}, {kW * 2, kH * 2}};
         std::string joined;
         for (const auto& [w, h] : sizes) {
           if (!testing::writeVideo(d + "/part.ts", "mpeg2video", "yuv420p", w, h, 25, 1, squares(w, h, 3), &error))
             return noVideo(error);
           joined += testing::readFile(d + "/part.ts");
         }
         fs::remove(d + "/part.ts");
         testing::writeFile(d + "/resized.mkv", joined);
       },
       "resized.mkv", "resized.mkv", -1, "frame of 80x60 in a video of 40x30"},
  };
}

TEST(BadHeaders, ExitOneNamingFileFrameAndProblem) {
  for (const HeaderCase& c : headerCases()) {
    SCOPED_TRACE(c.name);
    TempDir dir, out;
    c.make(dir.str());
    const std::string input = c.input.empty() ? dir.str() : dir.file(c.input);
    if (!fs::exists(input)) continue;
    const std::string at_frame = c.file + " (frame " + (c.frame >= 0 ? std::to_string(c.frame) + ")" : "");
    SequenceParams params;
    params.channel_name = c.channel;
    try {
      loadMaskSequence(input, params);
      ADD_FAILURE() << "loaded without error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_TRUE(contains(e.what(), at_frame)) << e.what();
      EXPECT_TRUE(contains(e.what(), c.problem)) << e.what();
      if (c.frame >= 0) { EXPECT_EQ(e.frame(), c.frame) << e.what(); }
    }
    const std::string channel = c.channel.empty() ? "" : " --channel " + c.channel;
    const testing::CliResult r =
        testing::runCli(testing::shellQuote(input) + channel + " -o " + testing::shellQuote(out.file("s.json")));
    EXPECT_FALSE(r.signalled) << r.output;
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_TRUE(contains(r.output, at_frame)) << r.output;
    EXPECT_TRUE(contains(r.output, c.problem)) << r.output;
    EXPECT_TRUE(fs::is_empty(out.str())) << "something was written";
  }
}

}  // namespace
}  // namespace tutrace
