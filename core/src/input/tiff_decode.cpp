#include "input/tiff_decode.h"

#include <tiffio.h>

#include <cstdarg>
#include <cstdio>
#include <cstring>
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
  if (planar != PLANARCONFIG_CONTIG) source.fail("unsupported TIFF layout (separate planes): contiguous samples are read");
  if (TIFFIsTiled(t)) source.fail("unsupported TIFF layout (tiles): strips are read");
  return layout;
}

template <typename T>
DecodedFrame decodeRows(TiffFile& file, const TiffLayout& layout, const DecodeOptions& options) {
  DecodedFrame out;
  out.width = layout.width;
  out.height = layout.height;
  out.channels = layout.channels;
  out.bits = layout.bits;
  out.has_alpha = layout.channels == 2 || layout.channels == 4;
  const std::size_t samples = static_cast<std::size_t>(layout.width) * static_cast<std::size_t>(layout.channels);
  if (TIFFScanlineSize64(file.get()) != static_cast<std::uint64_t>(samples * sizeof(T))) file.fail("inconsistent row size");
  std::vector<T> row(samples);
  const int full = layout.bits == 16 ? 65535 : 255;
  binarizeRows<T>(out, options.mode, options.threshold, full, [&](int y) {
    if (TIFFReadScanline(file.get(), row.data(), static_cast<std::uint32_t>(y), 0) < 0)
      file.fail("row " + std::to_string(y) + " of page " + std::to_string(options.page));
    return row.data();
  });
  return out;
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

FrameSize readTiffSize(const ByteSource& source, int page) {
  TiffFile file(source);
  file.setPage(page);
  return pageSize(file);
}

}  // namespace tutrace::detail
