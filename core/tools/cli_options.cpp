#include "cli_options.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "tutrace/error.h"
#include "tutrace/export.h"

namespace tutrace::cli {

namespace {

// Refuses a value CLI11 would otherwise convert (NaN and infinities pass its ranges).
CLI::Validator checkValue(const ValueRange& range) {
  return CLI::Validator([range](std::string& text) { return parseValue(text, range).problem; }, "", "");
}
CLI::Validator checkValue(const Parameter& parameter) {
  return CLI::Validator([&parameter](std::string& text) { return parseParameterValue(parameter, text).problem; }, "",
                        "");
}

// The options of one subcommand with the CLI11 handles of its table parameters, which
// say after parsing whether each was typed.
struct OptionTargets {
  Options options;
  std::vector<std::string> parameter_text = std::vector<std::string>(parameterTable().size());
  std::vector<CLI::Option*> parameter_option;
};

void addExportOptions(CLI::App& app, Options& o) {
  app.add_option("--format", o.format,
                 "Format of -o when its extension does not decide it (.py: nuke or blender); one of " + exporterNames());
  app.add_option("--export", o.exports,
                 "Also write FORMAT=PATH (repeatable); FORMAT one of " + exporterNames() + "; svg-frames takes a folder");
  app.add_option("--fps", o.fps,
                 "Frame rate written to every export: 24, 25, 23.976 or 24000/1001 (default: a video input's own rate, "
                 "else 24)")->capture_default_str();
  // Exported frame numbers are this plus the frame, and Lottie keeps them as doubles.
  app.add_option("--first-frame", o.first_frame_number,
                 "Frame number of the first input file in the exports, -1e15 to 1e15 (default: the file's own "
                 "number, e.g. 1001)")
      ->check(checkValue(ValueRange{.min = -1e15, .max = 1e15, .integer = true}));
  app.add_flag("--nuke-set-project", o.nuke_set_project,
               "The Nuke script also sets the project's format, fps and frame range (the plate's); by default it "
               "leaves them as the artist set them");
  app.add_option("--fxs-session-start", o.fxs_session_start,
                 "Frame number at which the Silhouette session starts, which .fxs key frames count from (default: "
                 "the plate's first frame number)")
      ->check(checkValue(ValueRange{.min = -1e15, .max = 1e15, .integer = true}));
}

void addPipelineOptions(CLI::App& app, OptionTargets& targets) {
  Options& o = targets.options;
  app.add_option("INPUT", o.input, "Mask sequence: a folder of images or a printf pattern (shot.%04d.png)")->required();
  app.add_option("--preset", o.preset,
                 "Defaults for the parameters not typed: product (tuned at 480p, vertex re-placement on, "
                 "lengths x s = max(1, min(width, height) / 480)) or paper (as published, no re-placement)")
      ->capture_default_str()->check(CLI::IsMember({"product", "paper"}));
  for (const Parameter& p : parameterTable()) {
    const std::string help = parameterCommandLineHelp(p);
    if (p.type == ParameterType::Switch) {
      targets.parameter_option.push_back(app.add_flag(p.flag, help));
      continue;
    }
    std::string type = p.type == ParameterType::Real ? "FLOAT" : p.type == ParameterType::Integer ? "INT" : "TEXT:{";
    for (const ParameterChoice& c : p.choices) type += c.name + std::string(&c == &p.choices.back() ? "}" : ",");
    targets.parameter_option.push_back(
        app.add_option(p.flag, targets.parameter_text[targets.parameter_option.size()], help)
            ->type_name(type)
            ->check(checkValue(p)));
  }
  app.add_option("--frames", o.frames, "Inclusive frame range A:B (frame = file number - first file number)");
  app.add_option("--channel", o.channel,
                 "Binarization channel: auto (alpha if any frame has a non-opaque alpha, else any; OpenEXR: A, else Y, "
                 "else R; video: alpha, else luma), alpha, luma, any (max of R,G,B), or an OpenEXR channel (A, matte.R) "
                 "or layer (matte: its A, else Y, else R)")
      ->capture_default_str()->check(CLI::Validator(
          [](std::string& text) {
            const bool printable = std::all_of(text.begin(), text.end(), [](char c) { return c > ' ' && c < 127; });
            return !text.empty() && text.size() <= 255 && printable
                       ? std::string()
                       : "--channel expects auto, alpha, luma, any or an OpenEXR channel or layer name";
          },
          "", ""));
  app.add_option("--labels", o.labels,
                 "Label maps (each pixel's value the id of an object, 0 the background): auto (palette PNGs are), on "
                 "(8/16-bit grey ids too), off (binarize)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "on", "off"}));
  app.add_option("--object", o.object, "Trace only this object id of a label map")
      ->check(checkValue(ValueRange{.min = 0.0, .max = 65535.0, .integer = true}));
  app.add_option("--threshold", o.threshold, "Binarization threshold, fraction of full scale")
      ->capture_default_str()->check(checkValue(ValueRange{.min = 0.0, .max = 1.0}));
  app.add_option("--on-gap", o.on_gap, "A missing frame number: stop (error) or hold the previous frame")
      ->capture_default_str()->check(CLI::IsMember({"stop", "hold"}));
  app.add_option("--on-empty", o.on_empty, "An all-background frame mid-shot: stop (error) or hold the previous frame")
      ->capture_default_str()->check(CLI::IsMember({"stop", "hold"}));
  // Path ids are ints, and the paths take cap x frames ints of memory.
  app.add_option("--untangle-cap", o.untangle_cap,
                 "Most animated vertices the paper untangler may generate (count, up to 1e9; 0 = sized for about 512 MiB)")
      ->capture_default_str()->check(checkValue(ValueRange{.min = 0.0, .max = 1e9, .integer = true}));
  // Pixel counts stay within an int.
  app.add_option("--max-frame-pixels", o.max_frame_pixels,
                 "Largest frame accepted (width x height, pixels, up to 2^30); a larger frame is refused before it is "
                 "decoded")
      ->capture_default_str()
      ->check(checkValue(ValueRange{.min = 1.0, .max = static_cast<double>(1LL << 30), .integer = true}));
  app.add_flag("-q,--quiet", o.quiet, "No progress bar and no summary");
  addExportOptions(app, o);
}

// The options with the typed table parameters resolved to values.
Options resolvedOptions(const OptionTargets& targets) {
  Options o = targets.options;
  const std::vector<Parameter>& table = parameterTable();
  o.parameter_values.assign(table.size(), std::nullopt);
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (targets.parameter_option[i]->count() == 0) continue;
    const bool flag = table[i].type == ParameterType::Switch;
    o.parameter_values[i] = flag ? (targets.parameter_option[i]->as<bool>() ? 1.0 : 0.0)
                                 : parseParameterValue(table[i], targets.parameter_text[i]).value;
  }
  return o;
}

}  // namespace

std::string exporterNames() {
  std::string names;
  for (const Exporter& e : exporters()) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names + " (silhouette = fxs)";
}

ParsedCommand parseCommandLine(const std::vector<std::string>& arguments) {
  std::vector<std::string> args = arguments;
  if (!args.empty() && args[0] != "run" && args[0] != "eval" && args[0] != "params" && args[0] != "batch" &&
      args[0] != "--help" && args[0] != "-h" && args[0] != "--version")
    args.insert(args.begin(), "run");

  CLI::App app{"Tutrace: binary mask sequence -> one editable animated shape (N points keyed at K keyframes)."};
  app.set_version_flag("--version", "tutrace 0.1.0");
  app.require_subcommand(1);
  OptionTargets run_targets, eval_targets;
  CLI::App* run = app.add_subcommand("run", "Trace a mask sequence and write the shape JSON and/or exports");
  addPipelineOptions(*run, run_targets);
  run->add_option("-o,--output", run_targets.options.output,
                  "Output, format by extension (longest wins): .json shape, .lottie.json Lottie, .fxs Silhouette, "
                  ".svg animated SVG, .py with --format nuke|blender, anything else the shape JSON (atomic)");
  CLI::App* eval = app.add_subcommand("eval", "Run the pipeline and print metrics (error x1e4, N, K, crossings, time, memory)");
  addPipelineOptions(*eval, eval_targets);
  eval->add_option("-o,--output", eval_targets.options.output, "Also write the shape (format by extension, as in run)");
  eval->add_option("--json", eval_targets.options.report_json, "Write the metrics report as JSON");
  eval->add_option("--overlay", eval_targets.options.overlay_dir, "Write one overlay PNG per frame into this folder");
  ParsedCommand parsed;
  CLI::App* params = app.add_subcommand("params", "List the pipeline parameters: flag, meaning, unit, range, defaults");
  params->add_flag("--markdown", parsed.markdown, "Print them as the README's option table");
  params->add_option("--update-readme", parsed.readme,
                     "Rewrite the option table between the README's <!-- parameters:begin --> and "
                     "<!-- parameters:end --> lines");

  CLI::App* batch = app.add_subcommand("batch", "Run every shot of a manifest, skipping the shots already done");
  batch->add_option("MANIFEST", parsed.batch.manifest, "The shots: a .json or .csv file (below)")->required();
  batch->add_option("--shot", parsed.batch.shot, "Run only the Nth shot of the manifest, counted from 1 (one per farm task)")
      ->check(checkValue(ValueRange{.min = 1.0, .max = 1e9, .integer = true}));
  batch->add_option("--only", parsed.batch.only, "Run only the shot of this name");
  batch->add_option("--progress", parsed.batch.progress,
                    "bar (redrawn in place), lines (one line per 10% of a shot, for logs and host plug-ins) or auto "
                    "(bar on a terminal, else lines)")
      ->capture_default_str()->check(CLI::IsMember({"auto", "bar", "lines"}));
  batch->add_flag("-q,--quiet", parsed.batch.quiet, "No progress; only failures and the summary line");
  batch->footer(kManifestHelp);

  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector of arguments
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;
    const int code = app.exit(e, out, err);
    parsed.command = Command::Exit;
    parsed.exit_code = code == 0 ? 0 : static_cast<int>(ErrorKind::BadUsage);
    parsed.standard_output = out.str();
    parsed.standard_error = err.str();
    return parsed;
  }
  if (params->parsed()) {
    parsed.command = Command::Params;
  } else if (batch->parsed()) {
    parsed.command = Command::Batch;
  } else if (run->parsed()) {
    parsed.command = Command::Run;
    parsed.options = resolvedOptions(run_targets);
    parsed.options.fps_typed = run->get_option("--fps")->count() > 0;
  } else {
    parsed.command = Command::Eval;
    parsed.options = resolvedOptions(eval_targets);
    parsed.options.fps_typed = eval->get_option("--fps")->count() > 0;
  }
  return parsed;
}

PipelineParams pipelineParams(const Options& o, int width, int height) {
  PipelineParams params = o.preset == "paper" ? paperDefaults() : productDefaults(width, height);
  const std::vector<Parameter>& table = parameterTable();
  for (std::size_t i = 0; i < table.size(); ++i)
    if (o.parameter_values[i]) table[i].field.set(params, *o.parameter_values[i]);
  params.untangle.path_cap = o.untangle_cap;
  return params;
}

SequenceParams sequenceParams(const Options& o) {
  SequenceParams p;
  p.channel = o.channel == "alpha" ? ChannelMode::Alpha
              : o.channel == "luma" ? ChannelMode::Luma
              : o.channel == "any"  ? ChannelMode::Any
                                    : ChannelMode::Auto;
  if (o.channel != "auto" && o.channel != "alpha" && o.channel != "luma" && o.channel != "any") p.channel_name = o.channel;
  p.threshold = o.threshold;
  p.on_gap = o.on_gap == "hold" ? GapPolicy::Hold : GapPolicy::Stop;
  p.on_empty = o.on_empty == "hold" ? EmptyPolicy::Hold : EmptyPolicy::Stop;
  p.max_frame_pixels = o.max_frame_pixels;
  if (!o.frames.empty()) {
    const auto colon = o.frames.find(':');
    try {
      if (colon == std::string::npos) throw std::invalid_argument("no colon");
      std::size_t used_a = 0, used_b = 0;
      const std::string a = o.frames.substr(0, colon), b = o.frames.substr(colon + 1);
      FrameRange range{std::stoi(a, &used_a), std::stoi(b, &used_b)};
      if (used_a != a.size() || used_b != b.size() || range.last < range.first) throw std::invalid_argument("order");
      p.frames = range;
    } catch (const std::exception&) {
      throw Error(ErrorKind::BadUsage, "--frames expects A:B with A <= B, e.g. 0:9 (got \"" + o.frames + "\")");
    }
  }
  return p;
}

}  // namespace tutrace::cli
