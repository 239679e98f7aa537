// Private to tutrace_core: the Huffman stage of OpenEXR's PIZ chunks, 16-bit values with
// a canonical code whose lengths are sent with the data, and a run-length symbol.
//
// The stream: five little-endian 32-bit words (the first and the last symbol of the
// code, im and iM; the bytes of the code table; the bits of the data; reserved), the
// table (6-bit code lengths for the symbols im..iM, most significant bit first; 59..62
// stand for runs of 2..5 unused symbols, 63 for a run of 6 + the next 8 bits), then the
// data from the next byte on. Canonical codes run from the longest length up: the codes
// of one length count up with the symbols, and each shorter length starts where the
// longer ones leave off, halved. Symbol iM repeats the previous value as often as the
// next 8 bits say.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tutrace::detail {

class PizHuffmanDecoder {
 public:
  // Decodes exactly `count` values into `out`. false on anything but a stream as
  // OpenEXR writes it: a short or inconsistent header or table, a code that is not
  // complete, an unknown code, a run outside the output, data left over or missing.
  bool decode(const unsigned char* in, std::size_t bytes, std::uint16_t* out, std::size_t count);

 private:
  bool readTable(const unsigned char* table, std::size_t table_bytes, std::uint32_t first, std::uint32_t last);
  bool buildCode();
  bool decodeData(const unsigned char* data, std::size_t data_bytes, std::uint64_t bits, std::uint16_t* out,
                  std::size_t count) const;

  static constexpr int kMaxLength = 58;
  struct Code {
    std::uint32_t symbol;
    int length;
  };
  std::vector<Code> codes_;             // the table's symbols with a code, in symbol order
  std::vector<std::uint32_t> symbols_;  // by length, then symbol: the canonical order
  std::vector<std::uint32_t> lookup_;   // the first `lookup_bits_` bits -> symbol << 6 | length (0: longer)
  int lookup_bits_ = 0;
  int min_length_ = 0, max_length_ = 0;
  std::uint32_t run_symbol_ = 0;
  std::uint64_t count_[kMaxLength + 2] = {};
  std::uint64_t first_code_[kMaxLength + 2] = {};
  std::uint64_t first_index_[kMaxLength + 2] = {};
  std::uint64_t left_base_[kMaxLength + 2] = {};  // the smallest code of each length, left-aligned
};

}  // namespace tutrace::detail
