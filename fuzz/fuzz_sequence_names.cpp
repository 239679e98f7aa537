// Sequence scanner: a fuzzed folder listing (and input pattern) -> frame order and
// gaps. Input: lines; the first is the input (folder or printf pattern), the others
// are file names. The result must be ordered, numbered and gap-consistent, or be
// Error(BadInput).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_check.h"
#include "tutrace/sequence_listing.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tutrace;
  std::vector<std::string> lines(1);
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == '\n') lines.emplace_back(); else lines.back() += static_cast<char>(data[i]);
  }
  const std::string input = lines.front();
  lines.erase(lines.begin());
  try {
    const SequenceListing listing = listSequenceNames(input, lines);
    FUZZ_CHECK(!listing.files.empty() && listing.files.size() <= lines.size());
    FUZZ_CHECK(listing.files.front().frame == 0 && listing.source_first_frame == listing.files.front().number);
    const int last = listing.files.back().frame;
    std::vector<char> present(static_cast<std::size_t>(last) + 1, 0);
    for (std::size_t i = 0; i < listing.files.size(); ++i) {
      const SequenceFile& f = listing.files[i];
      FUZZ_CHECK(f.frame == f.number - listing.source_first_frame);
      if (i > 0) FUZZ_CHECK(f.frame > listing.files[i - 1].frame);  // strictly ordered, no duplicate
      present[static_cast<std::size_t>(f.frame)] = 1;
    }
    // The gaps are exactly the frames between the first and last with no file, in order.
    std::vector<int> expected;
    for (int f = 0; f <= last; ++f)
      if (!present[static_cast<std::size_t>(f)]) expected.push_back(f);
    FUZZ_CHECK(listing.missing_frames == expected);
    // The same names in another order give the same listing.
    std::vector<std::string> reversed(lines.rbegin(), lines.rend());
    const SequenceListing again = listSequenceNames(input, reversed);
    FUZZ_CHECK(again.files.size() == listing.files.size() && again.missing_frames == listing.missing_frames);
    for (std::size_t i = 0; i < listing.files.size(); ++i) FUZZ_CHECK(again.files[i].path == listing.files[i].path);
  } catch (const Error& e) {
    FUZZ_CHECK(e.kind() == ErrorKind::BadInput && *e.what() != 0);
  }
  return 0;
}
