// Mask cleaning: 8-connected labelling (two-pass union-find), hole filling (iterative
// 4-connected flood fill from the border) and the choice of one component per frame.
// Everything is linear in the pixel count and uses explicit stacks, never recursion,
// so a 16k x 16k frame cannot overflow the call stack.
#include "tutrace/mask_cleaning.h"

#include <cstdint>
#include <numeric>

namespace tutrace {
namespace {

// Unpacks a mask to one byte per pixel (0/1): the inner loops below then index a
// plain array instead of shifting bits.
std::vector<std::uint8_t> unpack(const BitMask& mask) {
  const int w = mask.width(), h = mask.height();
  std::vector<std::uint8_t> out(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  const auto& words = mask.words();
  const int wpr = mask.wordsPerRow();
  for (int y = 0; y < h; ++y) {
    const std::uint64_t* row = words.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(wpr);
    std::uint8_t* dst = out.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x) dst[x] = static_cast<std::uint8_t>((row[x >> 6] >> (x & 63)) & 1u);
  }
  return out;
}

int findRoot(std::vector<int>& parent, int i) {
  int root = i;
  while (parent[static_cast<std::size_t>(root)] != root) root = parent[static_cast<std::size_t>(root)];
  while (parent[static_cast<std::size_t>(i)] != root) {  // path compression
    int next = parent[static_cast<std::size_t>(i)];
    parent[static_cast<std::size_t>(i)] = root;
    i = next;
  }
  return root;
}

void unite(std::vector<int>& parent, int a, int b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  // The smaller provisional label stays root; provisional labels follow raster order.
  if (a < b) parent[static_cast<std::size_t>(b)] = a; else if (b < a) parent[static_cast<std::size_t>(a)] = b;
}

}  // namespace

ComponentLabels labelComponents8(const BitMask& mask) {
  const int w = mask.width(), h = mask.height();
  const std::vector<std::uint8_t> fg = unpack(mask);
  ComponentLabels result;
  result.label.assign(fg.size(), -1);
  std::vector<int> parent;
  auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x); };
  // Pass 1: provisional labels from the already visited neighbours W, NW, N, NE.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (!fg[at(x, y)]) continue;
      int current = -1;
      const int nx[4] = {x - 1, x - 1, x, x + 1};
      const int ny[4] = {y, y - 1, y - 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w) continue;
        int l = result.label[at(nx[k], ny[k])];
        if (l < 0) continue;
        if (current < 0) current = l; else unite(parent, current, l);
      }
      if (current < 0) {
        current = static_cast<int>(parent.size());
        parent.push_back(current);
      }
      result.label[at(x, y)] = current;
    }
  }
  // Pass 2: final ids in raster order of each component's first pixel.
  std::vector<int> final_id(parent.size(), -1);
  for (std::size_t i = 0; i < result.label.size(); ++i) {
    int l = result.label[i];
    if (l < 0) continue;
    int root = findRoot(parent, l);
    int& id = final_id[static_cast<std::size_t>(root)];
    if (id < 0) {
      id = result.count();
      result.area.push_back(0);
    }
    result.label[i] = id;
    ++result.area[static_cast<std::size_t>(id)];
  }
  return result;
}

BitMask fillHoles(const BitMask& mask, int* r_hole_count) {
  const int w = mask.width(), h = mask.height();
  // 0 = foreground, 1 = background not yet reached, 2 = background reached from outside.
  std::vector<std::uint8_t> state = unpack(mask);
  for (auto& s : state) s = s ? 0 : 1;
  auto at = [w](int x, int y) { return static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x); };
  struct Pixel { int x, y; };  // coordinates, not an index: no division in the hot loop
  std::vector<Pixel> stack;
  // 4-connected flood fill from (sx, sy) over pixels in state `from`, marking them `to`.
  auto flood = [&](int sx, int sy, std::uint8_t from, std::uint8_t to) {
    state[at(sx, sy)] = to;
    stack.push_back({sx, sy});
    while (!stack.empty()) {
      const Pixel p = stack.back();
      stack.pop_back();
      const Pixel next[4] = {{p.x - 1, p.y}, {p.x + 1, p.y}, {p.x, p.y - 1}, {p.x, p.y + 1}};
      for (const Pixel& q : next) {
        if (q.x < 0 || q.y < 0 || q.x >= w || q.y >= h) continue;
        std::uint8_t& s = state[at(q.x, q.y)];
        if (s != from) continue;
        s = to;
        stack.push_back(q);
      }
    }
  };
  for (int x = 0; x < w; ++x) {
    if (state[at(x, 0)] == 1) flood(x, 0, 1, 2);
    if (h > 1 && state[at(x, h - 1)] == 1) flood(x, h - 1, 1, 2);
  }
  for (int y = 0; y < h; ++y) {
    if (state[at(0, y)] == 1) flood(0, y, 1, 2);
    if (w > 1 && state[at(w - 1, y)] == 1) flood(w - 1, y, 1, 2);
  }
  // What is still 1 is enclosed: count its 4-connected components and fill them.
  BitMask out = mask;
  int holes = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::size_t i = at(x, y);
      if (state[i] == 1) {
        ++holes;
        flood(x, y, 1, 3);
      }
      if (state[i] == 3) out.set(x, y);
    }
  }
  if (r_hole_count) *r_hole_count = holes;
  return out;
}

CleanResult cleanMask(const BitMask& raw, const BitMask* previous) {
  const int w = raw.width(), h = raw.height();
  CleanResult result;
  ComponentLabels labels = labelComponents8(raw);
  result.component_count = labels.count();
  if (labels.count() == 0) {
    // No foreground: an all-background mask of the same size (not a 0x0 mask), so
    // callers can still compare sizes.
    result.cleaned = BitMask(w, h);
    return result;
  }
  int largest = 0;
  for (int c = 1; c < labels.count(); ++c)
    if (labels.area[static_cast<std::size_t>(c)] > labels.area[static_cast<std::size_t>(largest)]) largest = c;
  int chosen = largest;
  if (previous && previous->width() == w && previous->height() == h && labels.count() > 1) {
    std::vector<long long> overlap(labels.area.size(), 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        int l = labels.label[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
        if (l >= 0 && previous->get(x, y)) ++overlap[static_cast<std::size_t>(l)];
      }
    int best = -1;
    for (int c = 0; c < labels.count(); ++c) {
      auto cu = static_cast<std::size_t>(c);
      if (overlap[cu] == 0) continue;
      if (best < 0 || overlap[cu] > overlap[static_cast<std::size_t>(best)] ||
          (overlap[cu] == overlap[static_cast<std::size_t>(best)] && labels.area[cu] > labels.area[static_cast<std::size_t>(best)]))
        best = c;
    }
    if (best >= 0) chosen = best;  // none overlapping: fall back to the largest
  }
  // "Not the largest" means strictly smaller: an equal-area tie is not a flip.
  result.chose_non_largest = labels.area[static_cast<std::size_t>(chosen)] < labels.area[static_cast<std::size_t>(largest)];
  // The usual case, a single component, needs no copy-out.
  BitMask component = labels.count() == 1 ? raw : BitMask(w, h);
  if (labels.count() > 1)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (labels.label[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] == chosen)
          component.set(x, y);
  result.cleaned = fillHoles(component, &result.hole_count);
  return result;
}

}  // namespace tutrace
