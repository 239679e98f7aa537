// tutrace-bench-rerun [--rounds N] [--shot NAME]... [--slider KEY]...: what moving a pruning slider costs
// in the editor, that is one cached re-run of the pipeline with the product defaults:
// theta_kf re-runs temporal pruning only, l_max and w_base spatial pruning, tracking and
// temporal pruning. Each re-run moves the value off its default and back, so every one
// recomputes; the median of N (default 7) is printed as wall and CPU milliseconds (CPU
// of every thread of the process), in total and per stage, against the interactive
// targets: 16 ms for 100 frames of 480p, 50 ms for 50 frames of 1080p.
//
// The shots: the real sequences cows (its first 100 frames) and parkour (100), a
// generated 100-frame 854x480 swimming worm, a generated 50-frame 1920x1080 walking
// pair of legs, and cows' first 50 frames upscaled 2.25x (nearest neighbour, 1922x1080).
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "real_data.h"
#include "synthetic_shots.h"
#include "truth_shots.h"
#include "tutrace/parameters.h"
#include "tutrace/pipeline.h"

namespace {

using namespace tutrace;
using Clock = std::chrono::steady_clock;

double cpuSeconds() {
  timespec t{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Shot {
  std::string name;
  std::function<MaskSequence()> make;  // null when its input is missing
  double target_ms = 0.0;
};

MaskSequence realFrames(const std::string& sequence, int frames) {
  SequenceParams params;
  params.frames = FrameRange{0, frames - 1};
  return loadMaskSequence((realDataFolder() / sequence).string(), params);
}

// Each raw mask scaled by `scale` (nearest neighbour), cleaned again like real input.
MaskSequence upscaled(const MaskSequence& masks, double scale) {
  const int width = static_cast<int>(std::lround(masks.width * scale));
  const int height = static_cast<int>(std::lround(masks.height * scale));
  std::vector<BitMask> raw;
  for (const BitMask& source : masks.raw) {
    BitMask big(width, height);
    for (int y = 0; y < height; ++y) {
      const int sy = std::min(static_cast<int>(y / scale), masks.height - 1);
      for (int x = 0; x < width; ++x)
        if (source.get(std::min(static_cast<int>(x / scale), masks.width - 1), sy)) big.set(x, y);
    }
    raw.push_back(std::move(big));
  }
  return synthetic::assembleShot(std::move(raw));
}

std::vector<Shot> allShots() {
  const bool real = std::filesystem::exists(realDataFolder() / "cows");
  std::vector<Shot> shots;
  auto add = [&](std::string name, std::function<MaskSequence()> make, double target_ms, bool available = true) {
    shots.push_back({std::move(name), available ? std::move(make) : nullptr, target_ms});
  };
  add("cows", [] { return realFrames("cows", 100); }, 16.0, real);
  add("parkour", [] { return realFrames("parkour", 100); }, 16.0, real);
  add("swimming_worm", [] { return synthetic::swimmingWorm(100, 854, 480).masks; }, 16.0);
  add("walking_legs_1080p", [] { return synthetic::walkingLegs(50, 1920, 1080).masks; }, 50.0);
  add("cows_1080p", [] { return upscaled(realFrames("cows", 50), 2.25); }, 50.0, real);
  return shots;
}

// One re-run's cost: wall and CPU seconds, in total and per stage.
struct RunCost {
  double wall = 0.0, cpu = 0.0;
  double stage_wall[kStageCount] = {}, stage_cpu[kStageCount] = {};
};

RunCost timedRun(Pipeline& pipeline, const PipelineParams& params) {
  // The pipeline reports each stage's name as it starts (and "done" at the end): the
  // process's CPU clock read there splits the run's CPU time by stage.
  RunCost cost;
  int current = -1;
  double mark = 0.0;
  Progress progress;
  progress.callback = [&](const std::string& stage, double) {
    int s = 0;
    while (s < kStageCount && stage != stageName(static_cast<Stage>(s))) ++s;
    if (s == kStageCount && stage != "done") return;  // a stage's inner part
    if (s == current) return;
    const double now = cpuSeconds();
    if (current >= 0) cost.stage_cpu[current] += now - mark;
    current = s < kStageCount ? s : -1;
    mark = now;
  };
  const double cpu_start = cpuSeconds();
  const auto start = Clock::now();
  const PipelineResult result = pipeline.run(params, progress);
  cost.wall = std::chrono::duration<double>(Clock::now() - start).count();
  cost.cpu = cpuSeconds() - cpu_start;
  for (int s = 0; s < kStageCount; ++s) cost.stage_wall[s] = result.stage_seconds[s];
  return cost;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

struct Slider {
  const char* key;
  Stage first;  // the first stage its change re-runs
};

// Median costs of `rounds` re-runs, each moving the slider off its default or back.
RunCost sliderCost(Pipeline& pipeline, const PipelineParams& defaults, const Slider& slider, int rounds) {
  const Parameter& row = *findParameter(slider.key);
  PipelineParams moved = defaults;
  const double value = row.field.get(defaults);
  row.field.set(moved, row.type == ParameterType::Integer ? value + 1.0 : value * 1.25);
  std::vector<RunCost> runs;
  for (int r = 0; r < rounds; ++r) runs.push_back(timedRun(pipeline, r % 2 == 0 ? moved : defaults));
  auto medianOf = [&](auto field) {
    std::vector<double> values;
    for (const RunCost& run : runs) values.push_back(field(run));
    return median(values);
  };
  RunCost out;
  out.wall = medianOf([](const RunCost& c) { return c.wall; });
  out.cpu = medianOf([](const RunCost& c) { return c.cpu; });
  for (int s = 0; s < kStageCount; ++s) {
    out.stage_wall[s] = medianOf([s](const RunCost& c) { return c.stage_wall[s]; });
    out.stage_cpu[s] = medianOf([s](const RunCost& c) { return c.stage_cpu[s]; });
  }
  return out;
}

std::string verdict(double ms, double target_ms) {
  if (ms <= target_ms) return "met";
  char text[32];
  std::snprintf(text, sizeof text, "x%.1f", ms / target_ms);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7;
  std::vector<std::string> only, only_sliders;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--shot") && i + 1 < argc) only.emplace_back(argv[++i]);
    else if (!std::strcmp(argv[i], "--slider") && i + 1 < argc) only_sliders.emplace_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--rounds N] [--shot NAME]... [--slider theta_kf|l_max|w_base]...\n", argv[0]);
      return 2;
    }
  }
  const Slider sliders[] = {{"theta_kf", Stage::PruneTemporal}, {"l_max", Stage::PruneSpatial},
                            {"w_base", Stage::PruneSpatial}};
  std::printf("median of %d re-runs, ms (wall / CPU of all threads); stages: spatial pruning, tracking, "
              "temporal pruning\n\n",
              rounds);
  std::printf("| shot | frames | size | slider | wall | CPU | target | spatial | tracking | temporal |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Shot& shot : allShots()) {
    if (!only.empty() && std::find(only.begin(), only.end(), shot.name) == only.end()) continue;
    if (!shot.make) {
      std::printf("| %s | (no data in %s) |\n", shot.name.c_str(), realDataFolder().string().c_str());
      continue;
    }
    auto masks = std::make_shared<const MaskSequence>(shot.make());
    const PipelineParams defaults = productDefaults(masks->width, masks->height);
    Pipeline pipeline(masks);
    pipeline.run(defaults);
    for (const Slider& slider : sliders) {
      if (!only_sliders.empty() && std::find(only_sliders.begin(), only_sliders.end(), slider.key) == only_sliders.end())
        continue;
      const RunCost cost = sliderCost(pipeline, defaults, slider, rounds);
      auto stage = [&](Stage s) {
        char text[48];
        const int i = static_cast<int>(s);
        if (s < slider.first) std::snprintf(text, sizeof text, "-");
        else std::snprintf(text, sizeof text, "%.1f / %.1f", 1e3 * cost.stage_wall[i], 1e3 * cost.stage_cpu[i]);
        return std::string(text);
      };
      const double wall_ms = 1e3 * cost.wall;
      std::printf("| %s | %d | %dx%d | %s | %.1f | %.1f | %.0f: %s | %s | %s | %s |\n", shot.name.c_str(),
                  masks->frameCount(), masks->width, masks->height, slider.key, wall_ms, 1e3 * cost.cpu,
                  shot.target_ms, verdict(wall_ms, shot.target_ms).c_str(), stage(Stage::PruneSpatial).c_str(),
                  stage(Stage::Track).c_str(), stage(Stage::PruneTemporal).c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
