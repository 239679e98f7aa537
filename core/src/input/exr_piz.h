// Private to tutrace_core: one channel of an OpenEXR PIZ chunk, decoded without OpenEXR.
//
// A PIZ chunk holds every channel's samples as 16-bit words (a float is two, its low
// word first), channel after channel in the channel list's order, each channel's rows
// together. It stores: the range of a bitmap of the words that occur (little-endian
// first and last byte index, then those bytes; 0 always occurs), the length of the
// Huffman stream (exr_huffman.h) and the stream. The words were replaced by their rank
// among the words that occur, then Haar-wavelet transformed per channel and word (the
// cheaper 14-bit transform when every rank is below 1 << 14). Decoding reverses the
// three steps; only the wanted channel needs the last two.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "input/exr_huffman.h"

namespace tutrace::detail {

// Which channel of the chunk: its words per sample (1 half, 2 float) and the words of
// the channels before it and of the whole chunk, per pixel.
struct PizChannel {
  int words = 1;
  std::int64_t words_before = 0, pixel_words = 1;
};

class PizChunkDecoder {
 public:
  // The channel's samples of a chunk of `width` x `rows` pixels as OpenEXR stores them
  // uncompressed (little-endian, row after row, width samples a row), or nullptr when
  // the chunk is not exactly as OpenEXR writes one. Valid until the next call.
  const unsigned char* decode(const unsigned char* packed, std::size_t packed_bytes, std::int64_t width,
                              std::int64_t rows, const PizChannel& channel);

 private:
  // The ranks' values from the bitmap; false when it does not fit the chunk.
  bool readBitmap(const unsigned char* packed, std::size_t packed_bytes, std::size_t& at);

  PizHuffmanDecoder huffman_;
  std::vector<std::uint16_t> words_, values_;
  std::uint32_t max_rank_ = 0;
  std::uint32_t filled_ = 0;  // values_ past it are 0
};

}  // namespace tutrace::detail
