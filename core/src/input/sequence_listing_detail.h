// Private to tutrace_core: a sequence listing together with where each file's number
// sits in its name, which the loader needs to name the file a missing frame would have.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tutrace/sequence_listing.h"

namespace tutrace::detail {

struct ListedName {
  std::string name;           // file name without folder
  std::size_t digit_pos = 0;  // in `name`
  std::size_t digit_len = 0;  // 0: no number
};

struct DetailedListing {
  SequenceListing pub;
  std::vector<ListedName> names;  // same order as pub.files
  std::filesystem::path dir;
};

// listSequence with the names kept. Same errors.
DetailedListing listSequenceDetailed(const std::string& input);

// The path a file showing `frame` (missing from the listing) would have: the previous
// listed file's name with that frame's number in its number field.
std::string expectedPath(const DetailedListing& listing, int frame);

}  // namespace tutrace::detail
