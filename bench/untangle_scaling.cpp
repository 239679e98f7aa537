// tutrace-bench-untangle: how untangling time and memory grow with the shot length.
// A generated band that bends non-rigidly and grows a bump every 25 frames, at
// F = 25, 50, 100, 200, 400 frames (480x264, product defaults); contours and matches
// are computed once, then each untangling method runs 3 times and the minimum time
// and the heap peak above the starting level are kept. Prints a markdown table and
// the log-log slopes of time and memory against F (1 = linear).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "alloc_tracker.h"
#include "synthetic_shots.h"
#include "tutrace/complex.h"
#include "tutrace/contour.h"
#include "tutrace/error.h"
#include "tutrace/matching.h"
#include "tutrace/pipeline.h"
#include "tutrace/untangle.h"

namespace {

using namespace tutrace;

struct Row {
  int frames = 0;
  double seconds = 0.0;
  double mib = 0.0;
  int vertices = 0;
  int dense_max = 0;
  bool refused = false;
};

double slope(const std::vector<Row>& rows, double Row::*field) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (const Row& r : rows) {
    if (r.refused || r.*field <= 0) continue;
    const double x = std::log(r.frames), y = std::log(r.*field);
    sx += x; sy += y; sxx += x * x; sxy += x * y; ++n;
  }
  return n >= 2 ? (n * sxy - sx * sy) / (n * sxx - sx * sx) : NAN;
}

Row measure(const TutraceComplex& complex, const UntangleParams& params, int frames, int dense_max) {
  Row row;
  row.frames = frames;
  row.dense_max = dense_max;
  row.seconds = 1e30;
  for (int run = 0; run < 3; ++run) {
    bench::resetHeapPeak();
    const std::size_t base = bench::heapBytesNow();
    const auto start = std::chrono::steady_clock::now();
    try {
      const UntangleResult r = untangle(complex, params);
      row.vertices = r.cycle.vertexCount();
    } catch (const Error&) {
      row.refused = true;
      return row;
    }
    row.seconds = std::min(row.seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    row.mib = static_cast<double>(bench::heapBytesPeak() - base) / (1 << 20);
  }
  return row;
}

}  // namespace

int main() {
  const int lengths[] = {25, 50, 100, 200, 400};
  std::vector<Row> sequential, paper;
  for (int frames : lengths) {
    const MaskSequence shot = synthetic::bendingBump(frames);
    const PipelineParams params = productDefaults(shot.width, shot.height);
    std::vector<Polygon> cycles;
    int dense_max = 0;
    for (const BitMask& mask : shot.cleaned) {
      cycles.push_back(extractDenseContour(mask, params.contour).vertices);
      dense_max = std::max(dense_max, static_cast<int>(cycles.back().size()));
    }
    std::vector<FrameMatch> matches;
    for (int f = 0; f + 1 < frames; ++f) matches.push_back(matchContours(cycles[f], cycles[f + 1], params.match));
    const TutraceComplex complex = buildComplex(cycles, matches);
    UntangleParams u = params.untangle;
    u.method = UntangleMethod::Sequential;
    sequential.push_back(measure(complex, u, frames, dense_max));
    u.method = UntangleMethod::Paper;
    paper.push_back(measure(complex, u, frames, dense_max));
  }
  std::printf("| F | sequential time (s) | sequential heap peak (MiB) | N | dense max | paper time (s) | paper heap (MiB) | paper N |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (std::size_t i = 0; i < sequential.size(); ++i) {
    const Row& s = sequential[i];
    const Row& p = paper[i];
    char paper_cells[96];
    if (p.refused) std::snprintf(paper_cells, sizeof paper_cells, "refused (cap) | - | -");
    else std::snprintf(paper_cells, sizeof paper_cells, "%.4f | %.2f | %d", p.seconds, p.mib, p.vertices);
    std::printf("| %d | %.4f | %.2f | %d | %d | %s |\n", s.frames, s.seconds, s.mib, s.vertices, s.dense_max, paper_cells);
  }
  std::printf("\nsequential: log-log slope of time vs F = %.3f, of memory vs F = %.3f\n", slope(sequential, &Row::seconds),
              slope(sequential, &Row::mib));
  std::printf("paper:      log-log slope of time vs F = %.3f, of memory vs F = %.3f (over the lengths it accepted)\n",
              slope(paper, &Row::seconds), slope(paper, &Row::mib));
  return 0;
}
