// The figures of tutrace-bench-compare about what an artist sees (tutrace/motion_metrics.h):
// for the Tutrace rows, for another tutrace CLI build's shapes on the same sequences
// (--reference-cli: measured with the same metrics, the same masks and the same rigid
// motions), and on the generated shots with known material points (swim against the
// truth); their markdown tables.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "compare_table.h"
#include "truth_shots.h"
#include "tutrace/motion_metrics.h"

namespace tutrace::bench {

// Runs `cli run input -o work_dir/shape.json -q` `repeats` times, keeping the minimum
// wall and CPU time in row.cli_wall_seconds / cli_cpu_seconds; the shape it wrote, or
// none with row.note saying why.
std::optional<AnimatedShape> runCli(const std::string& cli, const std::string& input, const std::string& work_dir,
                                    int repeats, MethodResult& row);

// r.reference: the reference CLI's shape on `input` measured like ours (error, N, K and
// the motion metrics); r.product gets our CLI's timings on the same files.
void addReference(SequenceResult& r, const std::string& input, const MaskSequence& masks,
                  const MaskBoundaries& boundaries, const MotionOptions& motion, const CompareOptions& options);

// A generated shot with known material points: the product defaults, and the reference
// CLI on its raw masks written as PNGs into options.work_dir, each measured with the truth.
SequenceResult evaluateTruthShot(const synthetic::TruthShot& shot, const CompareOptions& options);

// One row per sequence and Tutrace method (product, paper, reference): edge distance,
// keys, slide and swim (and swim vs truth on the generated shots), jumps, half frames.
std::string artistTable(const std::vector<SequenceResult>& results);
// Ours against the reference CLI's, one row per sequence, each cell "ours / reference
// (ratio)", with both CLIs' wall and CPU times.
std::string referenceTable(const std::vector<SequenceResult>& results);

}  // namespace tutrace::bench
