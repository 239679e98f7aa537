// Even-odd rasterization of path sets through the core rasterizer.
#include "paths.h"

#include <bit>
#include <cstdint>

#include "tutrace/raster.h"

namespace tutrace::baselines {

long long vertexCount(const PathSet& paths) {
  long long count = 0;
  for (const Polygon& p : paths) count += static_cast<long long>(p.size());
  return count;
}

long long evenOddDifference(const PathSet& paths, const BitMask& mask) {
  if (paths.size() == 1)
    return static_cast<long long>(mask.countDifferent(rasterizePolygon(paths[0], mask.width(), mask.height())));
  // Rows share the same word layout, so XOR-ing whole word vectors is exact (bits past the
  // width are zero in every mask).
  std::vector<std::uint64_t> parity = mask.words();
  for (const Polygon& p : paths) {
    const BitMask raster = rasterizePolygon(p, mask.width(), mask.height());
    for (std::size_t i = 0; i < parity.size(); ++i) parity[i] ^= raster.words()[i];
  }
  long long count = 0;
  for (std::uint64_t w : parity) count += std::popcount(w);
  return count;
}

}  // namespace tutrace::baselines
