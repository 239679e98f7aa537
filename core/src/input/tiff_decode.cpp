#include "input/tiff_decode.h"

#include <tiffio.h>

#include <algorithm>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "input/image_header.h"
#include "input/row_binarize.h"
#include "tutrace/error.h"

namespace tutrace::detail {
namespace {

// The most libtiff may allocate at once (a strip, a tag array), whatever a header says.
constexpr tmsize_t kMaxTiffAllocation = tmsize_t{256} << 20;

// libtiff is C: nothing may throw through it, so a read error and libtiff's first error
// message are kept for later.
struct TiffStream {
  const ByteSource* source = nullptr;
  std::int64_t position = 0;
  std::exception_ptr read_error;
  std::string message;
};

tmsize_t tiffRead(thandle_t handle, void* data, tmsize_t size) {
  auto* s = static_cast<TiffStream*>(handle);
  try {
    const std::size_t n = s->source->read(s->position, data, static_cast<std::size_t>(size));
    s->position += static_cast<std::int64_t>(n);
    return static_cast<tmsize_t>(n);
  } catch (...) {
    s->read_error = std::current_exception();
    return -1;
  }
}
tmsize_t tiffWrite(thandle_t, void*, tmsize_t) { return -1; }
toff_t tiffSeek(thandle_t handle, toff_t offset, int whence) {
  auto* s = static_cast<TiffStream*>(handle);
  const std::int64_t base = whence == SEEK_CUR ? s->position : whence == SEEK_END ? s->source->size() : 0;
  const std::int64_t target = base + static_cast<std::int64_t>(offset);
  if (offset > static_cast<toff_t>(INT64_MAX / 2) || target < 0) return static_cast<toff_t>(-1);
  s->position = target;
  return static_cast<toff_t>(target);
}
int tiffClose(thandle_t) { return 0; }
toff_t tiffSize(thandle_t handle) { return static_cast<toff_t>(static_cast<TiffStream*>(handle)->source->size()); }
int tiffMap(thandle_t, void**, toff_t*) { return 0; }
void tiffUnmap(thandle_t, void*, toff_t) {}

int tiffError(TIFF*, void* user, const char* module, const char* format, va_list args) {
  auto* s = static_cast<TiffStream*>(user);
  if (s->message.empty()) {
    char text[512];
    std::vsnprintf(text, sizeof text, format, args);
    s->message = (module ? std::string(module) + ": " : std::string()) + text;
  }
  return 1;  // handled: never printed
}
int tiffWarning(TIFF*, void*, const char*, const char*, va_list) { return 1; }

// An open TIFF over a ByteSource.
class TiffFile {
 public:
  explicit TiffFile(const ByteSource& source) {
    stream_.source = &source;
    struct FreeOptions { void operator()(TIFFOpenOptions* o) const { TIFFOpenOptionsFree(o); } };
    std::unique_ptr<TIFFOpenOptions, FreeOptions> options(TIFFOpenOptionsAlloc());
    TIFFOpenOptionsSetMaxSingleMemAlloc(options.get(), kMaxTiffAllocation);
    TIFFOpenOptionsSetErrorHandlerExtR(options.get(), tiffError, &stream_);
    TIFFOpenOptionsSetWarningHandlerExtR(options.get(), tiffWarning, &stream_);
    tiff_ = TIFFClientOpenExt(source.path().c_str(), "rm", &stream_, tiffRead, tiffWrite, tiffSeek, tiffClose, tiffSize,
                              tiffMap, tiffUnmap, options.get());
    if (!tiff_) fail("cannot open TIFF");
  }
  ~TiffFile() {
    if (tiff_) TIFFClose(tiff_);
  }
  TiffFile(const TiffFile&) = delete;
  TiffFile& operator=(const TiffFile&) = delete;

  TIFF* get() const { return tiff_; }
  // Throws for `what`, with the read error or libtiff's message.
  [[noreturn]] void fail(const std::string& what) const {
    if (stream_.read_error) std::rethrow_exception(stream_.read_error);
    stream_.source->fail("corrupt or truncated TIFF (" + what + (stream_.message.empty() ? "" : ": " + stream_.message) + ")");
  }
  const ByteSource& source() const { return *stream_.source; }

  // Throws when libtiff reported an error since the file was opened.
  void checkNoError(const std::string& what) const {
    if (stream_.read_error || !stream_.message.empty()) fail(what);
  }

  void setPage(int page) {
    if (!TIFFSetDirectory(tiff_, static_cast<tdir_t>(page))) fail("cannot read page " + std::to_string(page));
  }

 private:
  TiffStream stream_;
  TIFF* tiff_ = nullptr;
};

struct TiffLayout {
  int width = 0, height = 0;
  int channels = 0;
  int bits = 8;
  bool is_float = false;
  bool planar = false;  // one plane per channel, else contiguous samples
  bool tiled = false;
  std::uint32_t block_width = 0, block_rows = 0;  // a tile, or a strip (its width: the page's)
};

FrameSize pageSize(const TiffFile& file) {
  std::uint32_t width = 0, height = 0;
  if (!TIFFGetField(file.get(), TIFFTAG_IMAGEWIDTH, &width) || !TIFFGetField(file.get(), TIFFTAG_IMAGELENGTH, &height))
    file.fail("no image size");
  const auto side = [](std::uint32_t v) { return static_cast<int>(std::min<std::uint32_t>(v, 1u << 30)); };
  return {side(width), side(height)};
}

// The page's layout, or an error naming what is not supported.
TiffLayout readLayout(const TiffFile& file) {
  TIFF* t = file.get();
  const ByteSource& source = file.source();
  const FrameSize size = pageSize(file);
  std::uint16_t bits = 1, samples = 1, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG, photometric = 0;
  TIFFGetFieldDefaulted(t, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(t, TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(t, TIFFTAG_PLANARCONFIG, &planar);
  if (!TIFFGetField(t, TIFFTAG_PHOTOMETRIC, &photometric)) file.fail("no photometric interpretation");
  TiffLayout layout{size.width, size.height, samples, bits, format == SAMPLEFORMAT_IEEEFP};
  const bool grey = photometric == PHOTOMETRIC_MINISBLACK && (samples == 1 || samples == 2);
  const bool rgb = photometric == PHOTOMETRIC_RGB && (samples == 3 || samples == 4);
  if (!grey && !rgb)
    source.fail("unsupported TIFF layout (photometric " + std::to_string(photometric) + ", " + std::to_string(samples) +
                " samples per pixel): grey, grey + alpha, RGB and RGBA are read");
  const bool sample_ok = (format == SAMPLEFORMAT_UINT && (bits == 8 || bits == 16)) ||
                         (format == SAMPLEFORMAT_IEEEFP && bits == 32);
  if (!sample_ok)
    source.fail("unsupported TIFF samples (" + std::to_string(bits) + "-bit, format " + std::to_string(format) +
                "): 8- and 16-bit unsigned and 32-bit float are read");
  if (planar != PLANARCONFIG_CONTIG && planar != PLANARCONFIG_SEPARATE)
    source.fail("unsupported TIFF layout (planar configuration " + std::to_string(planar) + ")");
  layout.planar = planar == PLANARCONFIG_SEPARATE && samples > 1;
  layout.tiled = TIFFIsTiled(t);
  if (layout.tiled) {
    if (!TIFFGetField(t, TIFFTAG_TILEWIDTH, &layout.block_width) || !TIFFGetField(t, TIFFTAG_TILELENGTH, &layout.block_rows) ||
        layout.block_width == 0 || layout.block_rows == 0)
      file.fail("no tile size");
    if (layout.block_width > (1u << 16) || layout.block_rows > (1u << 16))
      source.fail("unsupported TIFF tiles of " + std::to_string(layout.block_width) + "x" +
                  std::to_string(layout.block_rows) + " pixels (at most 65536 a side)");
  } else {
    layout.block_width = static_cast<std::uint32_t>(size.width);
    TIFFGetFieldDefaulted(t, TIFFTAG_ROWSPERSTRIP, &layout.block_rows);
    layout.block_rows = std::clamp<std::uint32_t>(layout.block_rows, 1, static_cast<std::uint32_t>(std::max(size.height, 1)));
  }
  return layout;
}

// The rows of a page in contiguous samples, in order. Contiguous strips are read a
// scanline at a time; tiles and separate planes a band of tiles or strips at a time,
// gathered, so every block is read once.
template <typename T>
class RowReader {
 public:
  RowReader(TiffFile& file, const TiffLayout& layout, int page) : file_(file), layout_(layout), page_(page) {
    if (!layout.tiled && !layout.planar) {
      const std::size_t samples = static_cast<std::size_t>(layout.width) * static_cast<std::size_t>(layout.channels);
      if (TIFFScanlineSize64(file.get()) != static_cast<std::uint64_t>(samples * sizeof(T))) file.fail("inconsistent row size");
      band_.resize(samples);
      return;
    }
    const std::int64_t block_samples = std::int64_t{layout.block_width} * layout.block_rows *
                                       (layout.planar ? 1 : layout.channels);
    const std::int64_t block_bytes = layout.tiled ? static_cast<std::int64_t>(TIFFTileSize64(file.get()))
                                                  : static_cast<std::int64_t>(TIFFStripSize64(file.get()));
    if (block_bytes != block_samples * static_cast<std::int64_t>(sizeof(T))) file.fail("inconsistent tile or strip size");
    const std::int64_t band_samples = std::int64_t{layout.width} * layout.channels * layout.block_rows;
    if (std::max(block_bytes, band_samples * static_cast<std::int64_t>(sizeof(T))) > kMaxTiffAllocation)
      file.source().fail("TIFF tiles or strips too large (" + std::to_string(layout.block_width) + "x" +
                         std::to_string(layout.block_rows) + " pixels)");
    block_.resize(static_cast<std::size_t>(block_samples));
    band_.resize(static_cast<std::size_t>(band_samples));
  }

  const T* row(int y) {
    if (!layout_.tiled && !layout_.planar) {
      if (TIFFReadScanline(file_.get(), band_.data(), static_cast<std::uint32_t>(y), 0) < 0)
        file_.fail("row " + std::to_string(y) + " of page " + std::to_string(page_));
      return band_.data();
    }
    const std::int64_t rows = layout_.block_rows;
    if (y < band_y0_ || y >= band_end_) readBand(static_cast<std::int64_t>(y) / rows * rows);
    return band_.data() + (y - band_y0_) * std::int64_t{layout_.width} * layout_.channels;
  }

 private:
  void readBand(std::int64_t y0) {
    const int planes = layout_.planar ? layout_.channels : 1;
    const int per_pixel = layout_.planar ? 1 : layout_.channels;
    const std::int64_t rows = std::min<std::int64_t>(layout_.block_rows, layout_.height - y0);
    band_y0_ = y0;
    band_end_ = y0 + rows;
    const auto bytes = static_cast<tmsize_t>(block_.size() * sizeof(T));
    for (int p = 0; p < planes; ++p)
      for (std::int64_t x0 = 0; x0 < layout_.width; x0 += layout_.block_width) {
        const auto x = static_cast<std::uint32_t>(x0), y = static_cast<std::uint32_t>(y0);
        const auto plane = static_cast<std::uint16_t>(p);
        const tmsize_t got = layout_.tiled ? TIFFReadTile(file_.get(), block_.data(), x, y, 0, plane)
                                           : TIFFReadEncodedStrip(file_.get(), TIFFComputeStrip(file_.get(), y, plane),
                                                                  block_.data(), bytes);
        // A strip at the bottom holds only the rows left.
        if (got < 0 || got < static_cast<tmsize_t>(rows * layout_.block_width * per_pixel * std::int64_t{sizeof(T)}))
          file_.fail("the block at row " + std::to_string(y0) + ", column " + std::to_string(x0) + " of page " +
                     std::to_string(page_));
        const std::int64_t columns = std::min<std::int64_t>(layout_.block_width, layout_.width - x0);
        for (std::int64_t r = 0; r < rows; ++r) {
          const T* from = block_.data() + r * layout_.block_width * per_pixel;
          T* to = band_.data() + (r * layout_.width + x0) * layout_.channels + p;
          if (!layout_.planar) {
            std::copy(from, from + columns * per_pixel, to);
            continue;
          }
          for (std::int64_t i = 0; i < columns; ++i) to[i * layout_.channels] = from[i];
        }
      }
    file_.checkNoError("the band at row " + std::to_string(y0) + " of page " + std::to_string(page_));
  }

  TiffFile& file_;
  const TiffLayout& layout_;
  int page_;
  std::vector<T> block_, band_;
  std::int64_t band_y0_ = 0, band_end_ = 0;  // the rows held in band_
};

template <typename T>
DecodedFrame decodeRows(TiffFile& file, const TiffLayout& layout, const DecodeOptions& options) {
  DecodedFrame out;
  out.width = layout.width;
  out.height = layout.height;
  out.channels = layout.channels;
  out.bits = layout.bits;
  out.has_alpha = layout.channels == 2 || layout.channels == 4;
  RowReader<T> reader(file, layout, options.page);
  binarizeRows<T>(out, options.mode, options.threshold, layout.bits == 16 ? 65535 : 255, [&](int y) { return reader.row(y); });
  return out;
}

template <typename T>
void readGreyRows(TiffFile& file, const TiffLayout& layout, int page,
                  const std::function<void(int y, const std::uint16_t* values)>& on_row) {
  RowReader<T> reader(file, layout, page);
  std::vector<std::uint16_t> values(static_cast<std::size_t>(layout.width));
  for (int y = 0; y < layout.height; ++y) {
    const T* row = reader.row(y);
    std::copy(row, row + layout.width, values.begin());
    on_row(y, values.data());
  }
}

}  // namespace

bool isTiff(const ByteSource& source) {
  unsigned char start[4] = {};
  if (source.read(0, start, 4) != 4) return false;
  const bool little = start[0] == 'I' && start[1] == 'I' && (start[2] == 42 || start[2] == 43) && start[3] == 0;
  const bool big = start[0] == 'M' && start[1] == 'M' && start[2] == 0 && (start[3] == 42 || start[3] == 43);
  return little || big;
}

DecodedFrame decodeTiff(const ByteSource& source, const DecodeOptions& options) {
  TiffFile file(source);
  file.setPage(options.page);
  const FrameSize size = pageSize(file);
  checkFrameSize(size.width, size.height, options.max_pixels, source);
  const TiffLayout layout = readLayout(file);
  if (layout.is_float) return decodeRows<float>(file, layout, options);
  if (layout.bits == 16) return decodeRows<std::uint16_t>(file, layout, options);
  return decodeRows<unsigned char>(file, layout, options);
}

int countTiffPages(const ByteSource& source, int limit) {
  TiffFile file(source);
  int pages = 1;
  while (TIFFReadDirectory(file.get())) {
    if (++pages > limit)
      source.fail("the TIFF has more than " + std::to_string(limit) + " pages, the limit of frames per sequence");
  }
  file.checkNoError("the directory of page " + std::to_string(pages));
  return pages;
}

FrameSize readTiffGreyRows(const ByteSource& source, int page, std::int64_t max_pixels,
                           const std::function<void(int y, const std::uint16_t* values)>& on_row) {
  TiffFile file(source);
  file.setPage(page);
  const FrameSize size = pageSize(file);
  checkFrameSize(size.width, size.height, max_pixels, source);
  const TiffLayout layout = readLayout(file);
  if (layout.channels != 1 || layout.is_float)
    source.fail("not a label map (" + std::string(layout.is_float ? "a float" : layout.bits == 8 ? "an 8-bit" : "a 16-bit") + " " +
                (layout.channels == 1 ? "grey" : layout.channels == 2 ? "grey+alpha" : layout.channels == 3 ? "RGB" : "RGBA") +
                " TIFF; a label map TIFF is 8- or 16-bit grey)");
  if (layout.bits == 16)
    readGreyRows<std::uint16_t>(file, layout, page, on_row);
  else
    readGreyRows<unsigned char>(file, layout, page, on_row);
  return size;
}

FrameSize readTiffSize(const ByteSource& source, int page) {
  TiffFile file(source);
  file.setPage(page);
  return pageSize(file);
}

}  // namespace tutrace::detail
