// Decoding one label map. The header decides whether the file is a label map at all;
// then the PNG checks walk the file (CRCs, the exact amount of image data, palette
// indices) and hand over each unfiltered row, whose samples become ids and set the
// pixels of their object's mask. A run of equal ids is set a span at a time; rows of
// an Adam7 pass put their pixels dx apart. Only a row of ids and the masks are held.
#include "input/label_decode.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

#include "input/image_bytes.h"
#include "input/image_header.h"
#include "input/png_check.h"
#include "input/png_rows.h"
#include "input/tiff_decode.h"

namespace tutrace::detail {
namespace {

// "a 4-bit grey PNG", "an 8-bit RGB PNG", "a JPEG file".
std::string describeImage(const ImageHeader& h) {
  if (h.format != ImageFormat::Png) return std::string("a ") + imageFormatName(h) + " file";
  const int type = h.png_color_type;
  const char* kind = type == 0 ? "grey" : type == 2 ? "RGB" : type == 3 ? "palette" : type == 4 ? "grey+alpha" : "RGBA";
  return std::string(h.png_depth == 8 ? "an " : "a ") + std::to_string(h.png_depth) + "-bit " + kind + " PNG";
}

bool isLabelMap(const ImageHeader& h) {
  return h.format == ImageFormat::Png && (h.png_color_type == 3 || (h.png_color_type == 0 && h.png_depth >= 8));
}

// The mask of each id, built from the rows as they come.
class ObjectMasks {
 public:
  ObjectMasks(int width, int height, int depth, const ByteSource& source)
      : width_(width), height_(height), depth_(depth), source_(source),
        slot_(std::size_t{1} << depth_, -1), ids_(static_cast<std::size_t>(width)) {
    const std::int64_t mask_bytes = std::int64_t{(width + 63) / 64} * 8 * height;
    limit_ = static_cast<int>(std::clamp<std::int64_t>(kMaxObjectMaskBytes / mask_bytes, 1, kMaxObjectsPerFrame));
  }

  // A PNG row, packed as in the file.
  void row(const PngPass& pass, std::int64_t row_in_pass, const unsigned char* bytes) {
    unpack(bytes, static_cast<std::size_t>(pass.width));
    setIds(pass, static_cast<int>(pass.y0 + row_in_pass * pass.dy));
  }

  // A full row of ids.
  void row(int y, const std::uint16_t* ids) {
    std::copy(ids, ids + width_, ids_.begin());
    setIds(PngPass{0, 0, 1, 1, width_, height_}, y);
  }

  // `palette`: the PLTE bytes of a palette PNG, empty for a grey one.
  LabelFrame finish(bool indexed, const std::vector<unsigned char>& palette) {
    LabelFrame frame;
    frame.width = width_;
    frame.height = height_;
    frame.indexed = indexed;
    frame.objects = std::move(objects_);
    std::sort(frame.objects.begin(), frame.objects.end(), [](const LabelObject& a, const LabelObject& b) { return a.id < b.id; });
    if (indexed)
      for (LabelObject& object : frame.objects) {
        const std::size_t at = 3 * static_cast<std::size_t>(object.id);
        if (at + 3 <= palette.size()) object.colour = Rgb{palette[at], palette[at + 1], palette[at + 2]};
      }
    return frame;
  }

 private:
  // Sets the pixels of the ids in ids_ (pass.width of them) on row y.
  void setIds(const PngPass& pass, int y) {
    const std::size_t n = static_cast<std::size_t>(pass.width);
    for (std::size_t i = 0; i < n;) {
      const std::uint16_t id = ids_[i];
      std::size_t end = i + 1;
      while (end < n && ids_[end] == id) ++end;
      if (id != 0) {
        BitMask& mask = maskOf(id);
        if (pass.dx == 1)
          mask.setSpan(y, pass.x0 + static_cast<int>(i), pass.x0 + static_cast<int>(end));
        else
          for (std::size_t k = i; k < end; ++k) mask.set(pass.x0 + static_cast<int>(k) * pass.dx, y);
      }
      i = end;
    }
  }

  void unpack(const unsigned char* bytes, std::size_t n) {
    if (depth_ == 16) {
      for (std::size_t i = 0; i < n; ++i) ids_[i] = static_cast<std::uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1]);
    } else if (depth_ == 8) {
      std::copy(bytes, bytes + n, ids_.begin());
    } else {
      const int mask = (1 << depth_) - 1;
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t bit = i * static_cast<std::size_t>(depth_);
        ids_[i] = static_cast<std::uint16_t>((bytes[bit / 8] >> (8 - depth_ - static_cast<int>(bit % 8))) & mask);
      }
    }
  }

  BitMask& maskOf(std::uint16_t id) {
    int& slot = slot_[id];
    if (slot < 0) {
      if (static_cast<int>(objects_.size()) == limit_)
        source_.fail("too many objects for a label map: more than " + std::to_string(limit_) + " ids on one " +
                     std::to_string(width_) + "x" + std::to_string(height_) + " frame");
      slot = static_cast<int>(objects_.size());
      objects_.push_back({id, std::nullopt, BitMask(width_, height_)});
    }
    return objects_[static_cast<std::size_t>(slot)].mask;
  }

  int width_, height_, depth_;
  const ByteSource& source_;
  int limit_ = 0;
  std::vector<int> slot_;  // by id: index in objects_, -1 before the id is seen
  std::vector<std::uint16_t> ids_;  // the current row's
  std::vector<LabelObject> objects_;
};

// Page `page` of a grey TIFF, its size read first for the masks.
LabelFrame decodeTiffLabels(const ByteSource& source, int page, std::int64_t max_pixels) {
  const FrameSize size = readTiffSize(source, page);
  checkFrameSize(size.width, size.height, max_pixels, source);
  ObjectMasks masks(size.width, size.height, 16, source);
  readTiffGreyRows(source, page, max_pixels, [&masks](int y, const std::uint16_t* ids) { masks.row(y, ids); });
  return masks.finish(false, {});
}

LabelFrame decodeSource(const ByteSource& source, int page, std::int64_t max_pixels) {
  if (isTiff(source)) return decodeTiffLabels(source, std::max(page, 0), max_pixels);
  const ImageHeader header = readImageHeader(source);
  if (!isLabelMap(header))
    source.fail("not a label map (" + describeImage(header) +
                "; a label map is a palette PNG, or an 8- or 16-bit grey PNG or TIFF)");
  checkFrameSize(header.width, header.height, max_pixels, source);
  ObjectMasks masks(header.width, header.height, header.png_depth, source);
  PngImageReader reader;
  reader.row = [&masks](const PngPass& pass, std::int64_t row, const unsigned char* bytes) { masks.row(pass, row, bytes); };
  checkPng(header, source, &reader);
  return masks.finish(header.png_color_type == 3, reader.palette);
}

}  // namespace

LabelFrame decodeLabelFrame(const std::string& path, int frame, std::int64_t max_pixels, int page) {
  const ImageFile file(path, frame);
  return decodeSource(file.source(), page, max_pixels);
}

LabelFrame decodeLabelFrameFromMemory(const std::vector<unsigned char>& data, const std::string& path, int frame,
                                      std::int64_t max_pixels) {
  const ByteSource source(data.data(), data.size(), path, frame);
  return decodeSource(source, 0, max_pixels);
}

bool isPalettePng(const std::string& path, int frame) {
  const ImageFile file(path, frame);
  // Only a PNG can be a palette label map; other formats are not parsed here.
  static constexpr unsigned char kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  unsigned char start[8] = {};
  if (file.source().read(0, start, 8) != 8 || std::memcmp(start, kPngSignature, 8) != 0) return false;
  const ImageHeader header = readImageHeader(file.source());
  return header.format == ImageFormat::Png && header.png_color_type == 3;
}

}  // namespace tutrace::detail
