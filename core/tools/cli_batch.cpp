#include "cli_batch.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "batch_manifest.h"
#include "cli_run.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/parameters.h"
#include "tutrace/sequence_listing.h"

namespace tutrace::cli {

namespace {

using nlohmann::json;

constexpr int kSomeShotFailed = 5;

class Fnv1a64 {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 0x100000001b3ULL;
  }
  unsigned long long value() const { return hash_; }

 private:
  unsigned long long hash_ = 0xcbf29ce484222325ULL;
};

// What the shot's shape JSON records of the run that wrote it: the input's digest, the
// options as the manifest wrote them and every parameter as resolved for the plate, so
// a new default is a change too.
json shotRecord(const Options& o, const ManifestShot& shot, const std::string& digest, int width, int height) {
  const PipelineParams params = pipelineParams(o, width, height);
  json parameters = json::object();
  for (const Parameter& p : parameterTable()) parameters[p.key] = formatParameterValue(p, p.field.get(params));
  parameters["threshold"] = formatNumber(o.threshold);
  return {{"input_digest", digest}, {"arguments", shot.arguments}, {"parameters", std::move(parameters)}};
}

// Whether the shot's outputs are there and its shape JSON records this very run.
bool alreadyDone(const Options& o, const ManifestShot& shot, const std::string& digest, const std::string& record_path) {
  for (const std::string& path : outputPaths(o))
    if (!std::filesystem::exists(path)) return false;
  std::ifstream in(record_path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const json j = json::parse(text.str(), nullptr, false);
  if (!j.is_object() || !j.contains("batch") || !j["width"].is_number_integer() || !j["height"].is_number_integer())
    return false;
  return j["batch"] == shotRecord(o, shot, digest, j["width"].get<int>(), j["height"].get<int>());
}

// One line per shot: on a terminal redrawn in place while it runs, in a log (or a host
// plug-in reading it) a line per tenth of the shot; quiet, only failures.
class BatchProgress {
 public:
  enum class Mode { Bar, Lines, Quiet };
  BatchProgress(Mode mode, std::size_t shots) : mode_(mode), shots_(shots) {}

  void start(std::size_t done, const std::string& label) {
    done_ = done;
    label_ = label;
    last_step_ = -1;
  }
  void update(const std::string& stage, double fraction) {
    const int percent = static_cast<int>(fraction * 100.0);
    const int overall = static_cast<int>((static_cast<double>(done_) + fraction) * 100.0 / static_cast<double>(shots_));
    if (mode_ == Mode::Bar) {
      if (percent == last_step_) return;
      const int width = 24, filled = percent * width / 100;
      std::fprintf(stderr, "\r\033[K%s [%-*s] %3d%% %-16s all %3d%%", label_.c_str(), width,
                   std::string(static_cast<std::size_t>(filled), '#').c_str(), percent, stage.c_str(), overall);
      last_step_ = percent;
    } else if (mode_ == Mode::Lines) {
      if (percent / 10 == last_step_) return;
      std::fprintf(stderr, "%s: %d%% %s (all %d%%)\n", label_.c_str(), percent / 10 * 10, stage.c_str(), overall);
      last_step_ = percent / 10;
    }
    std::fflush(stderr);
  }
  void finish(const std::string& outcome, bool failed) {
    if (mode_ == Mode::Quiet && !failed) return;
    std::fprintf(stderr, "%s%s: %s\n", mode_ == Mode::Bar ? "\r\033[K" : "", label_.c_str(), outcome.c_str());
    std::fflush(stderr);
  }

 private:
  Mode mode_;
  std::size_t shots_;
  std::size_t done_ = 0;
  std::string label_;
  int last_step_ = -1;
};

enum class Outcome { Traced, Skipped, Failed };

struct ShotRun {
  Outcome outcome = Outcome::Failed;
  std::string message;
};

// The first line of what the command line parser said.
std::string firstLine(const std::string& text) { return text.substr(0, text.find('\n')); }

ShotRun runShot(const ManifestShot& shot, BatchProgress& progress) {
  if (!shot.problem.empty()) return {Outcome::Failed, "bad manifest entry: " + shot.problem};
  ParsedCommand parsed = parseCommandLine(shot.run_arguments);
  if (parsed.command != Command::Run) return {Outcome::Failed, "bad options: " + firstLine(parsed.standard_error)};
  Options& o = parsed.options;
  o.quiet = true;
  try {
    const std::string record_path = shapeJsonOutput(o);
    const std::string digest = inputDigest(o.input);
    if (!record_path.empty() && alreadyDone(o, shot, digest, record_path))
      return {Outcome::Skipped, "skipped, done with this input and these parameters"};
    // A farm's output tree need not exist yet.
    for (const std::string& path : outputPaths(o)) {
      const std::filesystem::path folder = std::filesystem::path(path).parent_path();
      if (!folder.empty()) std::filesystem::create_directories(folder);
    }
    RunHooks hooks;
    hooks.progress = [&progress](const std::string& stage, double fraction) { progress.update(stage, fraction); };
    hooks.write_shape_json = [&](const std::string& path, const std::string& text) {
      json j = json::parse(text);
      j["batch"] = shotRecord(o, shot, digest, j["width"].get<int>(), j["height"].get<int>());
      writeFileAtomically(path, j.dump(1) + "\n");
    };
    const auto t0 = std::chrono::steady_clock::now();
    const int code = runCommand(o, false, &hooks);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char line[64];
    std::snprintf(line, sizeof line, "traced in %.1fs", seconds);
    if (code != 0) return {Outcome::Failed, "exit " + std::to_string(code)};
    return {Outcome::Traced, line + std::string(record_path.empty() ? " (no shape JSON: traced on every run)" : "")};
  } catch (const Error& e) {
    return {Outcome::Failed, e.what()};
  } catch (const std::exception& e) {
    return {Outcome::Failed, std::string("internal error: ") + e.what()};
  }
}

}  // namespace

std::string inputDigest(const std::string& input) {
  Fnv1a64 hash;
  std::vector<char> buffer(1 << 20);
  for (const SequenceFile& file : listSequence(input).files) {
    const std::string name = std::filesystem::path(file.path).filename().string();
    hash.add(name.data(), name.size() + 1);  // with its terminating zero, so names cannot run into sizes
    std::ifstream in(file.path, std::ios::binary);
    if (!in) throw Error(ErrorKind::BadInput, "cannot read " + file.path, file.path);
    unsigned long long size = 0;
    while (in.read(buffer.data(), static_cast<std::streamsize>(buffer.size())) || in.gcount() > 0) {
      hash.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
      size += static_cast<unsigned long long>(in.gcount());
    }
    hash.add(&size, sizeof size);
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", hash.value());
  return text;
}

int batchCommand(const BatchOptions& options) {
  const std::vector<ManifestShot> shots = readManifest(options.manifest);
  std::vector<std::size_t> selected;
  for (std::size_t i = 0; i < shots.size(); ++i)
    if ((!options.shot || static_cast<std::size_t>(*options.shot) == i + 1) &&
        (options.only.empty() || shots[i].name == options.only))
      selected.push_back(i);
  if (selected.empty()) {
    std::string what = options.shot ? "--shot " + std::to_string(*options.shot) : "";
    if (!options.only.empty()) what += (what.empty() ? "--only " : " and --only ") + options.only;
    throw Error(ErrorKind::BadUsage, what.empty() ? options.manifest + " holds no shot"
                                                  : what + " selects no shot of the " + std::to_string(shots.size()) +
                                                        " in " + options.manifest);
  }
  using Mode = BatchProgress::Mode;
  const Mode mode = options.quiet                ? Mode::Quiet
                    : options.progress == "bar"  ? Mode::Bar
                    : options.progress == "lines" ? Mode::Lines
                    : ::isatty(STDERR_FILENO)    ? Mode::Bar
                                                 : Mode::Lines;
  BatchProgress progress(mode, selected.size());
  int traced = 0, skipped = 0, failed = 0;
  double tracing_seconds = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < selected.size(); ++k) {
    const ManifestShot& shot = shots[selected[k]];
    progress.start(k, "[" + std::to_string(selected[k] + 1) + "/" + std::to_string(shots.size()) + "] " + shot.name);
    const auto shot_start = std::chrono::steady_clock::now();
    const ShotRun run = runShot(shot, progress);
    traced += run.outcome == Outcome::Traced;
    skipped += run.outcome == Outcome::Skipped;
    failed += run.outcome == Outcome::Failed;
    if (run.outcome == Outcome::Traced)
      tracing_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - shot_start).count();
    progress.finish(run.outcome == Outcome::Failed ? "failed: " + run.message : run.message,
                    run.outcome == Outcome::Failed);
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("batch       %zu shots: %d traced, %d skipped, %d failed in %.1fs\n", selected.size(), traced, skipped,
              failed, seconds);
  if (traced > 0)
    std::printf("throughput  %.0f shots per hour (%d traced in %.1fs)\n", 3600.0 * traced / tracing_seconds, traced,
                tracing_seconds);
  return failed > 0 ? kSomeShotFailed : 0;
}

}  // namespace tutrace::cli
