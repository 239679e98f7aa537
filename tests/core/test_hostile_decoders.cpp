// Hostile mask files: cut-short frames, headers declaring far more than the file holds,
// a PNG stream that inflates to 1 GiB, a 1.5 GB file, rare but valid variants (top-down
// BMP, PGM maxval 1) and unsupported ones. Each case through the library and through
// the `tutrace` executable: valid files load the same mask in every format; refused
// ones exit 1 naming the file and the frame, write nothing, end by no signal, and
// peak at most 64 MiB above the idle process.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "hostile_test_support.h"
#include "tutrace/mask_sequence.h"

namespace tutrace {
namespace {

namespace fs = std::filesystem;
using testing::contains;
using testing::Image;
using testing::MeasuredRun;
using testing::runCli;
using testing::runCliMeasured;
using testing::shellQuote;
using testing::TempDir;

constexpr int kW = 64, kH = 48;
constexpr double kMemoryAllowanceMiB = 64.0;

Image frameMask(int n) { return testing::squareMask(kW, kH, 10 + n, 10, 40 + n, 36); }

// Valid PNG frames 0 and 2 around frame 1, `bytes` named m.0001.<ext>.
void writeSequenceAround(const TempDir& dir, const std::string& ext, const std::string& bytes) {
  for (int n : {0, 2}) ASSERT_TRUE(testing::writePng(dir.file("m.000" + std::to_string(n) + ".png"), frameMask(n)));
  testing::writeFile(dir.file("m.0001." + ext), bytes);
}

double idlePeakMiB() {
  static const double peak = runCliMeasured({"--version"}).peak_mib;
  return peak;
}

// The library refuses frame 1 with `message`; so does the CLI, exit 1, nothing written,
// within the memory allowance.
void expectRefused(const TempDir& dir, const std::string& file, const std::string& message, std::int64_t max_pixels = 0) {
  const std::string args = max_pixels > 0 ? "--max-frame-pixels " + std::to_string(max_pixels) : "";
  try {
    SequenceParams params;
    if (max_pixels > 0) params.max_frame_pixels = max_pixels;
    loadMaskSequence(dir.str(), params);
    ADD_FAILURE() << "loaded without error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::BadInput) << e.what();
    EXPECT_EQ(e.frame(), 1) << e.what();
    EXPECT_TRUE(contains(e.path(), file)) << e.path();
    EXPECT_TRUE(contains(e.what(), message)) << e.what();
  }
  TempDir out;
  const testing::CliResult r = runCli(shellQuote(dir.str()) + " -q " + args + " -o " + shellQuote(out.file("s.json")));
  EXPECT_FALSE(r.signalled) << r.output;
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_TRUE(contains(r.output, file) && contains(r.output, "frame 1") && contains(r.output, message)) << r.output;
  EXPECT_FALSE(fs::exists(out.file("s.json")));
  std::vector<std::string> argv{dir.str(), "-q", "-o", out.file("m.json")};
  if (max_pixels > 0) argv.insert(argv.end(), {"--max-frame-pixels", std::to_string(max_pixels)});
  const MeasuredRun m = runCliMeasured(argv);
  EXPECT_EQ(m.exit_code, 1);
  EXPECT_LE(m.peak_mib, idlePeakMiB() + kMemoryAllowanceMiB) << "idle " << idlePeakMiB() << " MiB";
}

std::string cut(std::string bytes, std::size_t drop) { return bytes.substr(0, bytes.size() - drop); }

// One refused frame: its bytes become m.0001.<ext> between two valid frames.
struct RefusedFrame {
  const char* name;
  const char* ext;
  std::string bytes;
  const char* message;
  std::int64_t max_pixels = 0;  // 0: the default limit
};

void expectAllRefused(const std::vector<RefusedFrame>& cases) {
  for (const RefusedFrame& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    writeSequenceAround(dir, c.ext, c.bytes);
    expectRefused(dir, std::string("m.0001.") + c.ext, c.message, c.max_pixels);
  }
}

// --- Every format reads the same mask ----------------------------------------------

TEST(HostileDecoders, EveryFormatAndVariantReadsTheSameMask) {
  const Image img = frameMask(1);
  struct Variant { const char* name; const char* ext; std::string bytes; };
  const std::vector<Variant> variants = {
      {"PNG 1-bit", "png", testing::grayPng(img, 1, false)},
      {"PNG 2-bit interlaced", "png", testing::grayPng(img, 2, true)},
      {"PNG 4-bit", "png", testing::grayPng(img, 4, false)},
      {"PNG 8-bit interlaced", "png", testing::grayPng(img, 8, true)},
      {"PNG 16-bit interlaced", "png", testing::grayPng(img, 16, true)},
      {"PNG + trailing bytes", "png", testing::grayPng(img, 8, false) + std::string(1000, '\x55')},
      {"BMP bottom-up", "bmp", testing::bmpFile(img)},
      {"BMP top-down (negative height)", "bmp", testing::bmpFile(img, true)},
      {"TGA", "tga", testing::tgaFile(img, false)},
      {"TGA RLE", "tga", testing::tgaFile(img, true)},
      {"PGM maxval 255", "pgm", testing::pnmFile(img, 255)},
      {"PGM maxval 1 (a binary mask)", "pgm", testing::pnmFile(img, 1)},
      {"PGM maxval 15", "pgm", testing::pnmFile(img, 15)},
      {"PGM maxval 1000 (16-bit)", "pgm", testing::pnmFile(img, 1000)},
      {"PPM maxval 3", "ppm", testing::pnmFile(img, 3, 3)},
      {"BMP + trailing bytes", "bmp", testing::bmpFile(img) + std::string(1000, '\x55')},
      {"TGA + trailing bytes", "tga", testing::tgaFile(img, false) + std::string(1000, '\x55')},
      {"TGA RLE + trailing bytes", "tga", testing::tgaFile(img, true) + std::string(1000, '\x55')},
      {"PGM + trailing bytes", "pgm", testing::pnmFile(img, 255) + std::string(1000, '\x55')},
  };
  TempDir reference;
  ASSERT_TRUE(testing::writePng(reference.file("m.0001.png"), img));
  const BitMask expected = loadMaskSequence(reference.str(), {}).raw[0];
  ASSERT_EQ(expected.countSet(), 30u * 26u);
  for (const Variant& v : variants) {
    SCOPED_TRACE(v.name);
    TempDir dir, out;
    testing::writeFile(dir.file(std::string("m.0001.") + v.ext), v.bytes);
    const MaskSequence seq = loadMaskSequence(dir.str(), {});
    ASSERT_EQ(seq.frameCount(), 1);
    EXPECT_EQ(seq.raw[0], expected);
    const testing::CliResult r = runCli(shellQuote(dir.str()) + " -q -o " + shellQuote(out.file("s.json")));
    EXPECT_EQ(r.exit_code, 0) << r.output;
  }
}

// Adam7 passes are empty for images narrower or shorter than 8: the declared data size
// must count them as the decoder does.
TEST(HostileDecoders, SmallInterlacedPngsDecodeLikeTheirPlainForm) {
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{1, 1}, {2, 3}, {3, 2}, {5, 9}, {9, 5}, {13, 17}})
    for (int depth : {1, 8}) {
      SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h) + " depth " + std::to_string(depth));
      Image img(w, h);
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if ((x + 2 * y) % 3 == 0) img.setPixel(x, y, {255});
      TempDir plain, interlaced;
      testing::writeFile(plain.file("m.0001.png"), testing::grayPng(img, depth, false));
      testing::writeFile(interlaced.file("m.0001.png"), testing::grayPng(img, depth, true));
      EXPECT_EQ(loadMaskSequence(interlaced.str(), {}).raw[0], loadMaskSequence(plain.str(), {}).raw[0]);
    }
}

// --- Cut-short frames: exit 1, never a frame padded with black -----------------------

TEST(HostileDecoders, TruncatedFramesExitOne) {
  const Image img = frameMask(1);
  expectAllRefused({
      {"BMP missing its last rows", "bmp", cut(testing::bmpFile(img), 500), "truncated BMP"},
      {"BMP missing one byte", "bmp", cut(testing::bmpFile(img), 1), "truncated BMP"},
      {"TGA", "tga", cut(testing::tgaFile(img, false), 700), "truncated TGA"},
      {"TGA RLE", "tga", cut(testing::tgaFile(img, true), 10), "truncated TGA (the RLE data ends"},
      {"PGM", "pgm", cut(testing::pnmFile(img, 255), 64), "truncated PGM"},
      {"PPM 16-bit", "ppm", cut(testing::pnmFile(img, 65535, 3), 1), "truncated PPM"},
      {"BMP header cut short", "bmp", testing::bmpFile(img).substr(0, 30), "truncated BMP"},
  });
}

// --- Declared sizes checked against the limit and the file, before any allocation ---

std::string pngDeclaring(std::uint32_t w, std::uint32_t h) {
  std::string z = "\x78\x01";
  z += std::string("\x01\x01\x00\xfe\xff\x00", 6);  // one stored byte
  testing::putBE32(z, 0x00010001);
  return testing::pngFile(w, h, 8, 0, z);
}

// A PNG whose image data is a valid stream holding only half the rows: small enough that
// the decoder's own inflate is bounded (no counting pass), and still refused.
std::string pngWithHalfItsRows(const Image& img) {
  std::string raw;
  for (int y = 0; y < img.height / 2; ++y) {
    raw += '\0';
    for (int x = 0; x < img.width; ++x) raw += static_cast<char>(img.data[static_cast<std::size_t>(y * img.width + x)]);
  }
  std::string z(compressBound(static_cast<uLong>(raw.size())), '\0');
  uLongf size = static_cast<uLongf>(z.size());
  compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 6);
  z.resize(size);
  return testing::pngFile(static_cast<std::uint32_t>(img.width), static_cast<std::uint32_t>(img.height), 8, 0, z);
}

TEST(HostileDecoders, PngDataShortOfItsRowsIsRefused) {
  expectAllRefused({{"PNG with half its rows", "png", pngWithHalfItsRows(frameMask(1)), "not enough pixels", 0}});
}

TEST(HostileDecoders, DeclaredSizeIsCheckedBeforeAnyAllocation) {
  expectAllRefused({
      {"BMP 16000x16000 in 300 bytes", "bmp", testing::bmpHeader(16000, 16000, 300), "truncated BMP", 0},
      {"8-bit BMP 16000x16000 in 300 bytes", "bmp", testing::bmpHeader(16000, 16000, 300, 0, 8), "truncated BMP", 0},
      {"top-down BMP 16000x16000", "bmp", testing::bmpHeader(16000, -16000, 300), "truncated BMP", 0},
      {"BMP over --max-frame-pixels", "bmp", testing::bmpFile(testing::squareMask(100, 100, 10, 10, 50, 50)),
       "frame too large: 100x100 = 10000 pixels, the limit is 5000 pixels", 5000},
      {"PNG 100000x100000", "png", pngDeclaring(100000, 100000), "frame too large: 100000x100000", 0},
      {"PNG 20000x20000 with one byte of data", "png", pngDeclaring(20000, 20000), "frame too large: 20000x20000", 0},
      {"PNG 8000x8000 with one byte of data", "png", pngDeclaring(8000, 8000), "truncated PNG (the image data inflates to 1 of", 0},
      {"PGM 100000x100000", "pgm", "P5 100000 100000 255\n" + std::string(300, '\0'), "frame too large: 100000x100000", 0},
      {"PGM 10000x10000 in 300 bytes", "pgm", "P5 10000 10000 255\n" + std::string(300, '\0'), "truncated PGM", 0},
      {"TGA 16000x16000 in 300 bytes", "tga", std::string("\0\0\3", 3) + std::string(9, '\0') + testing::le16(16000) +
                                                 testing::le16(16000) + "\x08\x20" + std::string(300, '\0'),
       "truncated TGA", 0},
      {"TGA RLE 16000x16000 in a few packets", "tga", std::string("\0\0\x0b", 3) + std::string(9, '\0') + testing::le16(16000) +
                                                        testing::le16(16000) + "\x08\x20" + std::string(100, '\xff'),
       "truncated TGA (the RLE data ends after 6400 of", 0},
  });
}

// A 64x64 grey PNG whose deflate stream inflates to 1 GiB of zeros (about 1 MB of
// file): refused as soon as it passes the 4160 bytes the header declares.
std::string pngBomb() {
  z_stream z{};
  deflateInit2(&z, 9, Z_DEFLATED, -15, 9, Z_DEFAULT_STRATEGY);
  const std::vector<unsigned char> zeros(1 << 20, 0);
  std::vector<unsigned char> buffer(1 << 16);
  std::string piece;
  z.next_in = const_cast<unsigned char*>(zeros.data());
  z.avail_in = static_cast<uInt>(zeros.size());
  do {
    z.next_out = buffer.data();
    z.avail_out = static_cast<uInt>(buffer.size());
    deflate(&z, Z_SYNC_FLUSH);
    piece.append(reinterpret_cast<char*>(buffer.data()), buffer.size() - z.avail_out);
  } while (z.avail_out == 0);
  deflateEnd(&z);
  std::string stream = "\x78\xda";
  for (int i = 0; i < 1024; ++i) stream += piece;  // each piece: non-final blocks of 1 MiB of zeros
  stream += std::string("\x03\x00", 2);            // an empty final block
  testing::putBE32(stream, 1);                     // never reached
  return testing::pngFile(64, 64, 8, 0, stream);
}

TEST(HostileDecoders, PngWhoseDataInflatesTo1GiBIsRefusedWithBoundedMemory) {
  TempDir dir;
  const std::string bomb = pngBomb();
  ASSERT_LT(bomb.size(), 2u << 20);
  writeSequenceAround(dir, "png", bomb);
  expectRefused(dir, "m.0001.png", "inflates past the 4160 bytes a 64x64 image holds");
}

// A 1.5 GB file (sparse: no disk used) is never read whole: refused on its first bytes,
// or, as a complete BMP followed by 1.5 GB, read as far as the image goes.
TEST(HostileDecoders, AHugeFileIsNotReadWhole) {
  constexpr std::uintmax_t kSize = 1536ull << 20;
  {
    TempDir dir;
    writeSequenceAround(dir, "png", "not an image at all");
    fs::resize_file(dir.file("m.0001.png"), kSize);
    expectRefused(dir, "m.0001.png", "not a readable image");
  }
  TempDir dir, out;
  for (int n : {0, 1, 2}) testing::writeFile(dir.file("m.000" + std::to_string(n) + ".bmp"), testing::bmpFile(frameMask(n)));
  fs::resize_file(dir.file("m.0001.bmp"), kSize);
  const MaskSequence seq = loadMaskSequence(dir.str(), {});
  EXPECT_EQ(seq.frameCount(), 3);
  const MeasuredRun m = runCliMeasured({dir.str(), "-q", "-o", out.file("s.json")});
  EXPECT_EQ(m.exit_code, 0);
  EXPECT_LE(m.peak_mib, idlePeakMiB() + kMemoryAllowanceMiB);
}

// --- Variants refused with the reason -----------------------------------------------

// A CMYK JPEG written by libjpeg (the seed fuzz/make_seeds.cpp writes, without its mode byte).
std::string cmykJpeg() { return testing::readFile(std::string(TUTRACE_SOURCE_DIR) + "/tests/data/cmyk.jpg"); }

// A palette PNG of one row of 8-bit indices, with a PLTE of `palette` entries.
std::string palettePng(const std::string& indices, int palette) {
  const std::string raw = std::string(1, '\0') + indices;
  std::string z(compressBound(static_cast<uLong>(raw.size())), '\0');
  uLongf size = static_cast<uLongf>(z.size());
  compress2(reinterpret_cast<Bytef*>(z.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()), 6);
  z.resize(size);
  std::string png = testing::pngFile(static_cast<std::uint32_t>(indices.size()), 1, 8, 3, z);
  std::string plte;
  testing::putChunk(plte, "PLTE", std::string(3 * static_cast<std::size_t>(palette), '\xff'));
  return png.insert(33, plte);  // after the signature and IHDR
}

TEST(HostileDecoders, PaletteIndicesPastThePaletteAreCorrupt) {
  // Valid first: every index names an entry.
  for (const auto& [ext, bytes] : std::vector<std::pair<std::string, std::string>>{
           {"png", palettePng(std::string("\x00\x01\x01", 3), 2)}, {"tga", testing::tgaIndexed(std::string("\x00\x01\x01", 3), 2)},
           {"bmp", testing::bmpHeader(3, 1, 4, 0, 8, 65)}}) {
    SCOPED_TRACE(ext);
    TempDir dir;
    testing::writeFile(dir.file("m.0001." + ext), bytes);
    EXPECT_NO_THROW(loadMaskSequence(dir.str(), {}));
  }
  expectAllRefused({
      {"PNG index 5 of 2", "png", palettePng(std::string("\x00\x05\x01", 3), 2), "corrupt PNG (a palette index of 5, the palette has 2 colours)"},
      {"TGA index 7 of 2", "tga", testing::tgaIndexed(std::string("\x00\x07\x01", 3), 2), "corrupt TGA (a palette index of 7"},
      {"BMP index 64 of 2", "bmp", testing::bmpHeader(3, 1, 4, 0, 8, 2), "corrupt BMP (a palette index of 64"},
      {"TGA palette from entry 1", "tga", testing::tgaIndexed(std::string("\x00\x01\x01", 3), 2, 1), "palette starts at entry 1"},
      {"OS/2 BMP with a palette", "bmp",
       "BM" + testing::le32(40) + testing::le32(0) + testing::le32(32) + testing::le32(12) + testing::le16(3) + testing::le16(1) +
           testing::le16(1) + testing::le16(1) + std::string("\0\0\0\xff\xff\xff", 6) + testing::le32(0x40),
       "OS/2 BMP with a colour palette is not supported"},
  });
}

TEST(HostileDecoders, UnsupportedVariantsSayWhy) {
  std::string over_maxval = testing::pnmFile(frameMask(1), 1);
  over_maxval[over_maxval.size() - 100] = 2;
  expectAllRefused({
      {"RLE8 BMP", "bmp", testing::bmpHeader(kW, kH, 3000, 1, 8), "RLE-compressed BMP is not supported"},
      {"ASCII PGM", "pgm", "P2\n2 2\n255\n0 255 255 0\n", "ASCII PGM (P2) is not supported"},
      {"ASCII PPM", "ppm", "P3\n1 1\n255\n0 255 0\n", "ASCII PPM (P3) is not supported"},
      {"PGM maxval 0", "pgm", "P5 2 2 0\n" + std::string(4, '\0'), "maxval 0"},
      {"PGM sample over maxval", "pgm", over_maxval, "is over maxval 1"},
      {"CMYK JPEG", "jpg", cmykJpeg(), "CMYK JPEG is not supported as a mask"},
      {"JPEG cut before its frame header", "jpg", cmykJpeg().substr(0, 10), "truncated JPEG"},
  });
}

// The size probe (the editor's first look at a sequence) reads headers only and sees
// a top-down BMP's real height.
TEST(HostileDecoders, SizeProbeReadsTheHeaderOnly) {
  TempDir dir;
  testing::writeFile(dir.file("m.0001.bmp"), testing::bmpFile(frameMask(1), true));
  const FrameSize size = probeFrameSize(dir.str());
  EXPECT_EQ(size.width, kW);
  EXPECT_EQ(size.height, kH);
}

}  // namespace
}  // namespace tutrace
