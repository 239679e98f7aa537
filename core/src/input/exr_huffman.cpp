#include "input/exr_huffman.h"

#include <algorithm>
#include <limits>

#include "input/image_bytes.h"

namespace tutrace::detail {
namespace {

constexpr std::uint32_t kSymbols = (1u << 16) + 1;  // every 16-bit value and the run symbol
constexpr int kShortRun = 59, kLongRun = 63;        // table lengths that stand for unused symbols
// Bits looked up at once: more for long chunks (scanlines), fewer for tiles, whose few
// hundred values do not pay for filling a big table. Codes longer than the table are
// searched length by length, which a noisy matte's many long codes make the bulk of
// the time.
constexpr int kLookupBitsLongest = 14, kLookupBitsLong = 11, kLookupBitsShort = 8;
constexpr std::size_t kLongestChunkValues = 16384, kLongChunkValues = 4096;
// With at most this long a code, one refill of the 64-bit buffer always holds a whole
// code; OpenEXR's encoder cannot make longer ones for any chunk size it writes.
constexpr int kMaxDecodedLength = 56;


}  // namespace

bool PizHuffmanDecoder::decode(const unsigned char* in, std::size_t bytes, std::uint16_t* out, std::size_t count) {
  if (bytes < 20 || count == 0) return false;
  const std::uint32_t first = littleEndian32(in), last = littleEndian32(in + 4);
  const std::uint32_t table_bytes = littleEndian32(in + 8), bits = littleEndian32(in + 12);
  if (first > last || last >= kSymbols || table_bytes > bytes - 20) return false;
  const std::size_t data_bytes = (std::uint64_t{bits} + 7) / 8;
  if (data_bytes != bytes - 20 - table_bytes) return false;
  run_symbol_ = last;
  if (!readTable(in + 20, table_bytes, first, last)) return false;
  lookup_bits_ = count >= kLongestChunkValues ? kLookupBitsLongest
                 : count >= kLongChunkValues  ? kLookupBitsLong
                                              : kLookupBitsShort;
  return buildCode() && decodeData(in + 20 + table_bytes, data_bytes, bits, out, count);
}

bool PizHuffmanDecoder::readTable(const unsigned char* table, std::size_t table_bytes, std::uint32_t first,
                                  std::uint32_t last) {
  codes_.clear();
  std::fill(std::begin(count_), std::end(count_), 0);
  std::uint64_t held = 0;
  int held_bits = 0;
  std::size_t at = 0;
  const auto next = [&](int n, std::uint32_t& value) {
    while (held_bits < n) {
      if (at >= table_bytes) return false;
      held = held << 8 | table[at++];
      held_bits += 8;
    }
    held_bits -= n;
    value = static_cast<std::uint32_t>(held >> held_bits) & ((1u << n) - 1);
    return true;
  };
  for (std::uint64_t symbol = first; symbol <= last;) {
    std::uint32_t length = 0, run = 0;
    if (!next(6, length)) return false;
    if (length >= kShortRun) {
      if (length == kLongRun && !next(8, run)) return false;
      run = length == kLongRun ? run + (kLongRun - kShortRun + 2) : length - kShortRun + 2;
      if (symbol + run > std::uint64_t{last} + 1) return false;
      symbol += run;
      continue;
    }
    if (length > 0) {
      codes_.push_back({static_cast<std::uint32_t>(symbol), static_cast<int>(length)});
      ++count_[length];
    }
    ++symbol;
  }
  // The header's table size is the bytes the lengths took; anything else is not
  // OpenEXR's writing, and OpenEXR decides what it means.
  return at == table_bytes;
}

bool PizHuffmanDecoder::buildCode() {
  min_length_ = kMaxLength + 1, max_length_ = 0;
  for (int l = 1; l <= kMaxLength; ++l)
    if (count_[l] > 0) min_length_ = std::min(min_length_, l), max_length_ = l;
  if (max_length_ == 0 || max_length_ > kMaxDecodedLength) return false;
  lookup_bits_ = std::min(lookup_bits_, max_length_);
  // Canonical first codes, from the longest length up. Only a complete code (every
  // pairing even, ending in one root) is decoded here.
  std::uint64_t code = 0;
  for (int l = kMaxLength; l >= 1; --l) {
    if ((code + count_[l]) % 2 != 0) return false;
    first_code_[l] = code;
    code = (code + count_[l]) / 2;
  }
  if (code != 1) return false;
  // Left-aligned smallest code of each length; an unused length takes the shorter
  // one's, so the search from short to long never stops on it.
  for (int l = 1; l <= kMaxLength; ++l)
    left_base_[l] = count_[l] > 0      ? first_code_[l] << (64 - l)
                    : l > min_length_  ? left_base_[l - 1]
                                       : std::numeric_limits<std::uint64_t>::max();
  left_base_[max_length_ + 1] = 0;
  first_index_[min_length_] = 0;
  for (int l = min_length_; l < max_length_; ++l) first_index_[l + 1] = first_index_[l] + count_[l];
  symbols_.resize(codes_.size());
  std::uint64_t place[kMaxLength + 2];
  std::copy(std::begin(first_index_), std::end(first_index_), std::begin(place));
  for (const Code& c : codes_) symbols_[place[c.length]++] = c.symbol;
  // The lookup table: the short codes fill its top, the longer ones share the rest.
  const int k = lookup_bits_;
  lookup_.resize(std::size_t{1} << k);
  std::size_t low = lookup_.size();
  for (int l = min_length_; l <= k; ++l) {
    const int spread = k - l;
    for (std::uint64_t j = 0; j < count_[l]; ++j) {
      const std::uint64_t c = first_code_[l] + j;
      const std::uint32_t entry = symbols_[first_index_[l] + j] << 6 | static_cast<std::uint32_t>(l);
      std::fill(lookup_.begin() + static_cast<std::ptrdiff_t>(c << spread),
                lookup_.begin() + static_cast<std::ptrdiff_t>((c + 1) << spread), entry);
      low = std::min<std::size_t>(low, c << spread);
    }
  }
  std::fill(lookup_.begin(), lookup_.begin() + static_cast<std::ptrdiff_t>(low), 0u);
  return true;
}

bool PizHuffmanDecoder::decodeData(const unsigned char* data, std::size_t data_bytes, std::uint64_t bits,
                                   std::uint16_t* out, std::size_t count) const {
  const unsigned char* at = data;
  const unsigned char* const end = data + data_bytes;
  std::uint64_t buffer = 0;  // the next bits of the stream, from the top
  int held = 0;              // how many of them are read
  std::uint64_t used = 0;
  // Tops the buffer up to at least 56 bits; past the end of the data come zeros.
  const auto refill = [&] {
    if (end - at >= 8) {
      std::uint64_t word = 0;
      for (int i = 0; i < 8; ++i) word = word << 8 | at[i];  // compiles to one load and a byte swap
      buffer |= word >> held;
      at += (63 - held) >> 3;
      held |= 56;
      return;
    }
    for (; held <= 56; held += 8, ++at) buffer |= std::uint64_t{at < end ? *at : 0u} << (56 - held);
  };
  const int k = lookup_bits_;
  const int search_from = std::max(k + 1, min_length_);
  std::size_t o = 0;
  while (o < count) {
    if (held < max_length_) refill();
    std::uint32_t symbol;
    int length;
    const std::uint32_t entry = lookup_[static_cast<std::size_t>(buffer >> (64 - k))];
    if (entry != 0) {
      symbol = entry >> 6;
      length = static_cast<int>(entry & 63);
    } else {
      length = search_from;
      while (buffer < left_base_[length]) ++length;
      if (length > max_length_) return false;
      const std::uint64_t index = (buffer >> (64 - length)) - first_code_[length];
      if (index >= count_[length]) return false;
      symbol = symbols_[first_index_[length] + index];
    }
    buffer <<= length;
    held -= length;
    used += static_cast<std::uint64_t>(length);
    if (symbol != run_symbol_) {
      out[o++] = static_cast<std::uint16_t>(symbol);
      continue;
    }
    if (held < 8) refill();
    const auto run = static_cast<std::size_t>(buffer >> 56);
    buffer <<= 8;
    held -= 8;
    used += 8;
    if (o == 0 || run == 0 || run > count - o) return false;
    std::fill(out + o, out + o + run, out[o - 1]);
    o += run;
  }
  return used == bits;
}

}  // namespace tutrace::detail
