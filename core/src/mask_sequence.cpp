// Mask sequence loading: listing (folder or printf pattern), parallel decoding,
// one binarization decision for the whole sequence, validation and cleaning.
//
// Decisions (see also mask_sequence.h):
// - Folder input lists regular files with a png/jpg/jpeg/bmp/tga/pgm/ppm extension
//   (case-insensitive); names starting with '.' are skipped (editor and macOS
//   "._" side files would otherwise break the numbering).
// - The number of a file is the LAST run of digits in its stem (pattern input: the
//   digits matched by the pattern's %d field). A run longer than 18 digits counts as
//   no number. If any file has no number, ALL files are numbered by their position
//   (0, 1, ...) in natural name order (digit runs compared as numbers), with
//   has_number false; nothing else is reported for that case.
// - Two files with the same number (shot.1.png, shot.01.png) are an error naming both.
// - --frames A:B must lie inside the listing's frames; gaps only matter inside it.
//   With GapPolicy::Hold, missing frames at the very start of the range (no previous
//   frame to hold) are trimmed with a warning.
// - A frame held for a gap or for emptiness repeats the previous frame's raw mask and
//   path.
#include "tutrace/mask_sequence.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include "mask_decode.h"
#include "tutrace/mask_cleaning.h"

namespace tutrace {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void badInput(const std::string& message, const std::string& path = {}, int frame = -1) {
  throw Error(ErrorKind::BadInput, message, path, frame);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isImageExtension(const fs::path& p) {
  static const char* const kExtensions[] = {".png", ".jpg", ".jpeg", ".bmp", ".tga", ".pgm", ".ppm"};
  const std::string ext = lower(p.extension().string());
  return std::any_of(std::begin(kExtensions), std::end(kExtensions), [&](const char* e) { return ext == e; });
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

// Natural order: digit runs compare as numbers, so "a9" < "a10"; ties fall back to
// plain comparison so the order is total.
bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (isDigit(a[i]) && isDigit(b[j])) {
      std::size_t ie = i, je = j;
      while (ie < a.size() && isDigit(a[ie])) ++ie;
      while (je < b.size() && isDigit(b[je])) ++je;
      std::size_t is = i, js = j;
      while (is + 1 < ie && a[is] == '0') ++is;
      while (js + 1 < je && b[js] == '0') ++js;
      if (ie - is != je - js) return ie - is < je - js;
      int c = a.compare(is, ie - is, b, js, je - js);
      if (c != 0) return c < 0;
      i = ie;
      j = je;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  if ((i < a.size()) != (j < b.size())) return j < b.size();
  return a < b;
}

// One listed file plus where its number sits in the file name (to name missing files).
struct Entry {
  SequenceFile file;
  std::string name;           // file name without folder
  std::size_t digit_pos = 0;  // in `name`
  std::size_t digit_len = 0;  // 0: no number
};

struct Listing {
  SequenceListing pub;
  std::vector<Entry> entries;  // same order as pub.files
  fs::path dir;
};

std::optional<long long> parseNumber(const std::string& digits) {
  if (digits.empty() || digits.size() > 18) return std::nullopt;
  return std::stoll(digits);
}

// Last digit run of the stem of `name`.
void findNumber(Entry& e) {
  const std::string stem = fs::path(e.name).stem().string();
  std::size_t end = stem.size();
  while (end > 0 && !isDigit(stem[end - 1])) --end;
  std::size_t begin = end;
  while (begin > 0 && isDigit(stem[begin - 1])) --begin;
  if (auto n = parseNumber(stem.substr(begin, end - begin))) {
    e.file.number = *n;
    e.file.has_number = true;
    e.digit_pos = begin;
    e.digit_len = end - begin;
  }
}

struct Pattern {
  std::string prefix, suffix;
  std::size_t width = 1;
};

// Parses the file-name part of a printf pattern: exactly one %d, %Nd or %0Nd; "%%" is a
// literal percent sign.
Pattern parsePattern(const std::string& name, const std::string& input) {
  Pattern p;
  std::string* out = &p.prefix;
  bool seen = false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] != '%') {
      *out += name[i];
      continue;
    }
    if (i + 1 < name.size() && name[i + 1] == '%') {
      *out += '%';
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < name.size() && isDigit(name[j])) ++j;
    if (j >= name.size() || name[j] != 'd' || seen)
      badInput("invalid sequence pattern " + input + ": expected exactly one %d, %Nd or %0Nd field", input);
    std::string digits = name.substr(i + 1, j - i - 1);
    p.width = digits.empty() ? 1 : std::max<std::size_t>(1, std::stoul(digits.substr(0, 6)));
    seen = true;
    out = &p.suffix;
    i = j;
  }
  if (!seen) badInput("invalid sequence pattern " + input + ": no %d field", input);
  return p;
}

std::string formatNumber(long long number, std::size_t width) {
  std::string s = std::to_string(number);
  if (s.size() < width) s.insert(0, width - s.size(), '0');
  return s;
}

// Everything listSequence does after reading the folder: filter, number, order, find
// the gaps. `names` are the regular files of `dir`, in any order. No disk access, so
// the sequence scanner fuzz target drives it directly (via listSequenceNames).
Listing orderNames(const std::string& input, const fs::path& dir, const std::optional<Pattern>& pattern,
                   const std::vector<std::string>& names) {
  Listing listing;
  listing.dir = dir;
  for (const std::string& name : names) {
    Entry e;
    e.name = name;
    if (e.name.empty() || e.name[0] == '.') continue;
    e.file.path = (listing.dir / e.name).string();
    if (pattern) {
      const Pattern& p = *pattern;
      if (e.name.size() < p.prefix.size() + p.suffix.size() + p.width) continue;
      if (e.name.compare(0, p.prefix.size(), p.prefix) != 0) continue;
      if (e.name.compare(e.name.size() - p.suffix.size(), p.suffix.size(), p.suffix) != 0) continue;
      std::string digits = e.name.substr(p.prefix.size(), e.name.size() - p.prefix.size() - p.suffix.size());
      if (!std::all_of(digits.begin(), digits.end(), isDigit)) continue;
      auto n = parseNumber(digits);
      if (!n) continue;
      e.file.number = *n;
      e.file.has_number = true;
      e.digit_pos = p.prefix.size();
      e.digit_len = digits.size();
    } else {
      if (!isImageExtension(fs::path(e.name))) continue;
      findNumber(e);
    }
    listing.entries.push_back(std::move(e));
  }
  if (listing.entries.empty()) {
    if (pattern) badInput("no file matches the sequence pattern " + input, input);
    badInput("no image (png, jpg, jpeg, bmp, tga, pgm, ppm) in folder " + input, input);
  }

  auto& entries = listing.entries;
  const bool all_numbered = std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return e.file.has_number; });
  if (all_numbered) {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      return a.file.number != b.file.number ? a.file.number < b.file.number : a.name < b.name;
    });
    for (std::size_t i = 1; i < entries.size(); ++i)
      if (entries[i].file.number == entries[i - 1].file.number)
        badInput("two files have the same frame number " + std::to_string(entries[i].file.number) + ": " +
                     entries[i - 1].file.path + " and " + entries[i].file.path,
                 entries[i].file.path);
    // Frames are ints and per-frame tables are allocated over the span, so a span
    // over a million frames (11 hours at 24 fps) is refused rather than allocated.
    if (entries.back().file.number - entries.front().file.number > 1000000LL)
      badInput("frame numbers span too wide a range (" + entries.front().file.path + " to " + entries.back().file.path + ")",
               entries.back().file.path);
  } else {
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return naturalLess(a.name, b.name); });
    for (std::size_t i = 0; i < entries.size(); ++i) {
      entries[i].file.number = static_cast<long long>(i);
      entries[i].file.has_number = false;
      entries[i].digit_len = 0;
    }
  }
  const long long first = entries.front().file.number;
  listing.pub.source_first_frame = first;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    entries[i].file.frame = static_cast<int>(entries[i].file.number - first);
    if (i > 0)
      for (int f = entries[i - 1].file.frame + 1; f < entries[i].file.frame; ++f) listing.pub.missing_frames.push_back(f);
    listing.pub.files.push_back(entries[i].file);
  }

  if (pattern) {
    listing.pub.pattern = input;
  } else {
    // Describe the folder as a pattern when every file shares the text around its number.
    const Entry& e0 = entries.front();
    bool uniform = all_numbered;
    bool same_width = true;
    for (const Entry& e : entries) {
      if (!uniform) break;
      uniform = e.name.compare(0, e.digit_pos, e0.name, 0, e0.digit_pos) == 0 &&
                e.name.substr(e.digit_pos + e.digit_len) == e0.name.substr(e0.digit_pos + e0.digit_len);
      same_width = same_width && e.digit_len == e0.digit_len;
    }
    if (uniform) {
      std::string field = same_width && e0.digit_len > 1 ? "%0" + std::to_string(e0.digit_len) + "d" : "%d";
      listing.pub.pattern = (listing.dir / (e0.name.substr(0, e0.digit_pos) + field + e0.name.substr(e0.digit_pos + e0.digit_len))).string();
    } else {
      listing.pub.pattern = (listing.dir / "*").string() + " (" + std::to_string(entries.size()) + " images)";
    }
  }
  return listing;
}

Listing listDetailed(const std::string& input) {
  std::error_code ec;
  const fs::path in(input);
  const bool is_dir = fs::is_directory(in, ec);
  fs::path dir;
  std::optional<Pattern> pattern;
  if (is_dir) {
    dir = in;
  } else if (in.filename().string().find('%') != std::string::npos) {
    dir = in.has_parent_path() ? in.parent_path() : fs::path(".");
    pattern = parsePattern(in.filename().string(), input);
    if (!fs::is_directory(dir, ec))
      badInput("input folder not found: " + dir.string() + " (from pattern " + input + ")", input);
  } else if (fs::exists(in, ec)) {
    badInput("input " + input + " is a file; give its folder or a pattern such as dir/shot.%04d.png", input);
  } else {
    badInput("input folder not found: " + input, input);
  }

  fs::directory_iterator it(dir, ec);
  if (ec) badInput("cannot list folder " + dir.string() + ": " + ec.message(), dir.string());
  std::vector<std::string> names;
  for (const fs::directory_entry& de : it) {
    std::error_code fec;
    if (de.is_regular_file(fec)) names.push_back(de.path().filename().string());
  }
  return orderNames(input, dir, pattern, names);
}

// "3-5, 9" for {3, 4, 5, 9}.
std::string formatFrames(const std::vector<int>& frames) {
  std::string s;
  for (std::size_t i = 0; i < frames.size();) {
    std::size_t j = i;
    while (j + 1 < frames.size() && frames[j + 1] == frames[j] + 1) ++j;
    if (!s.empty()) s += ", ";
    s += std::to_string(frames[i]);
    if (j > i) s += "-" + std::to_string(frames[j]);
    i = j + 1;
  }
  return s;
}

std::string plural(const std::vector<int>& frames) { return frames.size() == 1 ? "frame " : "frames "; }

// The file name a missing frame would have, modelled on the previous listed file.
std::string expectedPath(const Listing& listing, int frame) {
  const Entry* model = &listing.entries.front();
  for (const Entry& e : listing.entries)
    if (e.file.frame < frame) model = &e;
  const long long number = listing.pub.source_first_frame + frame;
  std::string name = model->name;
  name.replace(model->digit_pos, model->digit_len, formatNumber(number, model->digit_len));
  return (listing.dir / name).string();
}

std::string describeFile(const std::string& path, int frame) { return path + " (frame " + std::to_string(frame) + ")"; }

void warn(MaskSequence& seq, const std::string& message, std::vector<int> frames, std::string path = {}) {
  seq.report.push_back({Severity::Warning, message, std::move(path), std::move(frames)});
}

}  // namespace

const char* channelModeName(ChannelMode mode) {
  switch (mode) {
    case ChannelMode::Auto: return "auto";
    case ChannelMode::Alpha: return "alpha";
    case ChannelMode::Luma: return "luma";
    case ChannelMode::Any: return "any";
  }
  return "unknown";
}

SequenceListing listSequence(const std::string& input) { return listDetailed(input).pub; }

SequenceListing listSequenceNames(const std::string& input, const std::vector<std::string>& names) {
  const fs::path in(input);
  std::optional<Pattern> pattern;
  fs::path dir = in;
  if (in.filename().string().find('%') != std::string::npos) {
    dir = in.has_parent_path() ? in.parent_path() : fs::path(".");
    pattern = parsePattern(in.filename().string(), input);
  }
  return orderNames(input, dir, pattern, names).pub;
}

MaskSequence loadMaskSequence(const std::string& input, const SequenceParams& params, const Progress& progress) {
  if (!(params.threshold >= 0.0 && params.threshold <= 1.0))
    throw Error(ErrorKind::BadUsage, "threshold must be in [0, 1], got " + std::to_string(params.threshold));
  if (params.max_frame_pixels <= 0) throw Error(ErrorKind::BadUsage, "max_frame_pixels must be positive");

  const Listing listing = listDetailed(input);
  const auto& entries = listing.entries;
  const int listing_last = entries.back().file.frame;
  int range_first = 0, range_last = listing_last;
  if (params.frames) {
    range_first = params.frames->first;
    range_last = params.frames->last;
    if (range_first > range_last || range_first < 0 || range_last > listing_last)
      badInput("frame range " + std::to_string(range_first) + ":" + std::to_string(range_last) +
                   " is outside the sequence " + listing.pub.pattern + " (frames 0:" + std::to_string(listing_last) +
                   ", file numbers " + std::to_string(listing.pub.source_first_frame) + " to " +
                   std::to_string(entries.back().file.number) + ")",
               input);
  }

  // Which listed file (if any) shows each frame of the range.
  const int range_count = range_last - range_first + 1;
  std::vector<int> entry_of(static_cast<std::size_t>(range_count), -1);
  std::vector<std::size_t> to_decode;  // entry indices in frame order
  for (std::size_t i = 0; i < entries.size(); ++i) {
    int f = entries[i].file.frame;
    if (f < range_first || f > range_last) continue;
    entry_of[static_cast<std::size_t>(f - range_first)] = static_cast<int>(i);
    to_decode.push_back(i);
  }
  std::vector<int> missing;
  for (int f = range_first; f <= range_last; ++f)
    if (entry_of[static_cast<std::size_t>(f - range_first)] < 0) missing.push_back(f);
  if (!missing.empty() && (params.on_gap == GapPolicy::Stop || to_decode.empty())) {
    std::string names;
    for (std::size_t k = 0; k < missing.size() && k < 8; ++k) names += (k ? ", " : "") + expectedPath(listing, missing[k]);
    if (missing.size() > 8) names += ", and " + std::to_string(missing.size() - 8) + " more";
    badInput(std::string("gap in the sequence ") + listing.pub.pattern + ": missing " + plural(missing) +
                 formatFrames(missing) + " (no file " + names + ")" +
                 (to_decode.empty() ? "; no file at all in the selected frames" : "; the gap policy 'hold' would repeat the previous frame"),
             expectedPath(listing, missing.front()), missing.front());
  }

  // Decode in parallel (2 threads). Workers take frames in increasing order, so when a
  // frame fails every earlier frame has been taken and the first error is deterministic.
  const Progress decode_progress = progress.sub("decode", 0.0, 0.8);
  const std::size_t n = to_decode.size();
  std::vector<std::optional<detail::DecodedFrame>> decoded(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0}, done{0};
  std::atomic<bool> stop{false}, cancelled{false};
  auto worker = [&](bool reporter) {
    while (!stop.load()) {
      if (progress.cancelled()) {
        cancelled = true;
        stop = true;
        break;
      }
      std::size_t k = next++;
      if (k >= n) break;
      const SequenceFile& file = entries[to_decode[k]].file;
      try {
        decoded[k] = detail::decodeFrame(file.path, file.frame, params.channel, params.threshold, params.max_frame_pixels);
      } catch (...) {
        errors[k] = std::current_exception();
        stop = true;
      }
      std::size_t d = ++done;
      // Only the calling thread reports, so the callback never runs concurrently.
      if (reporter) decode_progress.report(static_cast<double>(d) / static_cast<double>(n));
    }
  };
  {
    std::optional<std::thread> helper;
    if (n > 1) helper.emplace(worker, false);
    worker(true);
    if (helper) helper->join();
  }
  if (cancelled) throw Cancelled{};
  for (std::size_t k = 0; k < n; ++k) {
    if (errors[k]) std::rethrow_exception(errors[k]);
    if (!decoded[k]) break;  // unreachable: only an earlier error stops the workers
    const SequenceFile& file = entries[to_decode[k]].file;
    if (decoded[k]->width != decoded[0]->width || decoded[k]->height != decoded[0]->height)
      badInput(describeFile(file.path, file.frame) + ": frame size differs from the first frame (" +
                   entries[to_decode[0]].file.path + "): expected " + std::to_string(decoded[0]->width) + "x" +
                   std::to_string(decoded[0]->height) + ", found " + std::to_string(decoded[k]->width) + "x" +
                   std::to_string(decoded[k]->height),
               file.path, file.frame);
  }

  MaskSequence seq;
  seq.width = decoded[0]->width;
  seq.height = decoded[0]->height;
  seq.source_first_frame = listing.pub.source_first_frame;

  // One binarization decision for the whole sequence.
  ChannelMode used = params.channel;
  std::string auto_reason;
  if (used == ChannelMode::Auto) {
    used = ChannelMode::Any;
    auto_reason = " (auto: no frame has a non-opaque alpha channel)";
    for (std::size_t k = 0; k < n; ++k)
      if (decoded[k]->alpha_non_opaque) {
        used = ChannelMode::Alpha;
        auto_reason = " (auto: " + describeFile(entries[to_decode[k]].file.path, entries[to_decode[k]].file.frame) +
                      " has a non-opaque alpha channel)";
        break;
      }
  }
  seq.channel_used = used;
  const std::string t = [&] { std::string s = std::to_string(params.threshold); s.erase(s.find_last_not_of('0') + 1); if (s.back() == '.') s += '0'; return s; }();
  const char* test = used == ChannelMode::Alpha ? "alpha" : used == ChannelMode::Luma ? "Rec.709 luma" : "max(R,G,B)";
  seq.report.push_back({Severity::Info, std::string("binarization: channel ") + channelModeName(used) + " (" + test +
                                            " >= " + t + ")" + auto_reason, {}, {}});
  std::vector<BitMask> masks(n);
  std::vector<int> no_alpha;
  for (std::size_t k = 0; k < n; ++k) {
    detail::DecodedFrame& d = *decoded[k];
    if (used == ChannelMode::Alpha && !d.has_alpha) no_alpha.push_back(entries[to_decode[k]].file.frame);
    if (params.channel == ChannelMode::Auto && used == ChannelMode::Alpha) {
      if (d.has_alpha) {
        masks[k] = std::move(d.alpha);
      } else {
        masks[k] = BitMask(d.width, d.height);  // no alpha channel: fully opaque
        for (int y = 0; y < d.height; ++y) masks[k].setSpan(y, 0, d.width);
      }
    } else {
      masks[k] = std::move(d.color);
    }
    decoded[k].reset();
  }
  if (!no_alpha.empty())
    warn(seq, "channel alpha on images without an alpha channel: everything is opaque, so all foreground on " +
                  plural(no_alpha) + formatFrames(no_alpha), no_alpha);

  // Frames of the range, holding the previous frame over gaps.
  std::vector<BitMask> raw;
  std::vector<std::string> paths;
  std::vector<int> gap_held, head_missing;
  int start = range_first;
  for (std::size_t k = 0, f = 0; f < static_cast<std::size_t>(range_count); ++f) {
    int e = entry_of[f];
    if (e >= 0) {
      raw.push_back(std::move(masks[k++]));
      paths.push_back(entries[static_cast<std::size_t>(e)].file.path);
    } else if (raw.empty()) {
      head_missing.push_back(range_first + static_cast<int>(f));
      start = range_first + static_cast<int>(f) + 1;
    } else {
      gap_held.push_back(range_first + static_cast<int>(f));
      raw.push_back(raw.back());
      paths.push_back(paths.back());
    }
  }
  if (!head_missing.empty())
    warn(seq, "missing " + plural(head_missing) + formatFrames(head_missing) +
                  " at the start of the selected range: nothing to hold, trimmed", head_missing);
  if (!gap_held.empty())
    warn(seq, "gap in the sequence: missing " + plural(gap_held) + formatFrames(gap_held) + " (e.g. no file " +
                  expectedPath(listing, gap_held.front()) + "), held the previous frame", gap_held);

  // Empty frames: trim head and tail, stop or hold in mid-shot.
  // Full frames are legal but usually a wrong threshold or channel: say so.
  std::vector<char> empty(raw.size());
  std::vector<int> full;
  const std::size_t frame_pixels = static_cast<std::size_t>(seq.width) * static_cast<std::size_t>(seq.height);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::size_t set = raw[i].countSet();
    empty[i] = set == 0;
    if (set == frame_pixels) full.push_back(start + static_cast<int>(i));
  }
  if (!full.empty())
    warn(seq, "every pixel is foreground on " + plural(full) + formatFrames(full) +
                  ": the shape there is the frame border (check --channel and --threshold)", full);
  auto first_ne = std::find(empty.begin(), empty.end(), 0);
  if (first_ne == empty.end())
    badInput("every frame is empty (no pixel passes " + std::string(test) + " >= " + t + ") in " + listing.pub.pattern +
                 ", frames " + std::to_string(start) + " to " + std::to_string(range_last),
             input);
  const std::size_t lo = static_cast<std::size_t>(first_ne - empty.begin());
  std::size_t hi = raw.size() - 1;
  while (empty[hi]) --hi;
  std::vector<int> head, tail, empty_held;
  for (std::size_t i = 0; i < lo; ++i) head.push_back(start + static_cast<int>(i));
  for (std::size_t i = hi + 1; i < raw.size(); ++i) tail.push_back(start + static_cast<int>(i));
  if (!head.empty())
    warn(seq, "empty " + plural(head) + formatFrames(head) + " at the head trimmed: the shape starts at frame " +
                  std::to_string(start + static_cast<int>(lo)), head, paths.front());
  if (!tail.empty())
    warn(seq, "empty " + plural(tail) + formatFrames(tail) + " at the tail trimmed: the shape ends at frame " +
                  std::to_string(start + static_cast<int>(hi)), tail, paths.back());
  for (std::size_t i = lo; i <= hi; ++i) {
    if (!empty[i]) continue;
    const int frame = start + static_cast<int>(i);
    if (params.on_empty == EmptyPolicy::Stop)
      badInput(describeFile(paths[i], frame) + ": empty frame (no pixel passes " + test + " >= " + t +
                   ") in mid-shot, between non-empty frames " + std::to_string(start + static_cast<int>(lo)) + " and " +
                   std::to_string(start + static_cast<int>(hi)) + "; the empty policy 'hold' would repeat the previous frame",
               paths[i], frame);
    raw[i] = raw[i - 1];
    paths[i] = paths[i - 1];
    empty_held.push_back(frame);
  }
  if (!empty_held.empty())
    warn(seq, "empty " + plural(empty_held) + formatFrames(empty_held) + " in mid-shot: held the previous frame",
         empty_held);
  raw.erase(raw.begin() + static_cast<std::ptrdiff_t>(hi) + 1, raw.end());
  raw.erase(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(lo));
  paths.erase(paths.begin() + static_cast<std::ptrdiff_t>(hi) + 1, paths.end());
  paths.erase(paths.begin(), paths.begin() + static_cast<std::ptrdiff_t>(lo));
  seq.first_frame = start + static_cast<int>(lo);

  // Cleaning is sequential: each choice follows the previous frame's.
  const Progress clean_progress = progress.sub("clean", 0.8, 1.0);
  std::vector<int> multi, flips, holes;
  seq.cleaned.reserve(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    if (progress.cancelled()) throw Cancelled{};
    CleanResult r = cleanMask(raw[i], i > 0 ? &seq.cleaned.back() : nullptr);
    const int frame = seq.first_frame + static_cast<int>(i);
    if (r.component_count > 1) multi.push_back(frame);
    if (r.chose_non_largest) flips.push_back(frame);
    if (r.hole_count > 0) holes.push_back(frame);
    seq.cleaned.push_back(std::move(r.cleaned));
    clean_progress.report(static_cast<double>(i + 1) / static_cast<double>(raw.size()));
  }
  if (!multi.empty())
    warn(seq, "several separate foreground components on " + plural(multi) + formatFrames(multi) +
                  ": kept one (the largest on the first frame, then the one overlapping the previous choice)", multi,
         paths[static_cast<std::size_t>(multi.front() - seq.first_frame)]);
  if (!flips.empty())
    warn(seq, "the kept component is not the largest one on " + plural(flips) + formatFrames(flips) +
                  " (it follows the previous frame's choice)", flips,
         paths[static_cast<std::size_t>(flips.front() - seq.first_frame)]);
  if (!holes.empty())
    warn(seq, "holes filled on " + plural(holes) + formatFrames(holes), holes,
         paths[static_cast<std::size_t>(holes.front() - seq.first_frame)]);
  seq.raw = std::move(raw);
  seq.paths = std::move(paths);
  return seq;
}

}  // namespace tutrace

namespace tutrace {

FrameSize probeFrameSize(const std::string& input) {
  const SequenceListing listing = listSequence(input);
  const SequenceFile& first = listing.files.front();
  return detail::readFrameSize(first.path, first.frame);
}

}  // namespace tutrace
