// The parameter table (see parameters.h) and what is derived from it: the presets'
// values, value checks and the help and README texts.
#include "tutrace/parameters.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <type_traits>

#include "tutrace/error.h"

namespace tutrace {

namespace {

// Accessors of (params.*Group).*Member as a double.
template <auto Group, auto Member>
double getMember(const PipelineParams& params) {
  const auto& value = (params.*Group).*Member;
  if constexpr (std::is_enum_v<std::decay_t<decltype(value)>>) return static_cast<int>(value);
  else return static_cast<double>(value);
}
template <auto Group, auto Member>
void setMember(PipelineParams& params, double value) {
  auto& field = (params.*Group).*Member;
  using T = std::decay_t<decltype(field)>;
  if constexpr (std::is_enum_v<T>) field = static_cast<T>(static_cast<int>(value));
  else if constexpr (std::is_same_v<T, bool>) field = value != 0.0;
  else field = static_cast<T>(value);
}
template <auto Group, auto Member>
constexpr ParameterField member() {
  return {&getMember<Group, Member>, &setMember<Group, Member>};
}

// Re-placement is one number for the user: the largest shift, 0 for off.
double getRefitShift(const PipelineParams& params) { return params.refit.enabled ? params.refit.max_shift : 0.0; }
void setRefitShift(PipelineParams& params, double shift) {
  params.refit.enabled = shift > 0.0;
  params.refit.max_shift = shift > 0.0 ? shift : RefitParams{}.max_shift;
}

// Lengths are accepted up to 1e5 px, beyond the side of any frame worth tracing.
constexpr double kMaxLength = 1e5;

using P = PipelineParams;

std::vector<Parameter> makeTable() {
  return {
      {.key = "shapes", .flag = "--shapes", .stage = Stage::Contour, .type = ParameterType::Choice,
       .label = "Shapes", .help = "Which parts of the matte become shapes",
       .choices = {{"largest", "one shape, the largest component followed through the shot, its holes filled (the paper)"},
                   {"all", "a shape per component and a subtracting shape per hole, each with its own lifetime"}},
       .paper = 0, .product = 1, .field = member<&P::shapes, &ShapeSetParams::mode>()},
      {.key = "min_area", .flag = "--min-area", .stage = Stage::Contour, .label = "Smallest piece", .unit = "px",
       .help = "Smallest component or hole that becomes a shape (--shapes all); smaller pieces are left out",
       .min = 0.0, .max = 1e12, .paper = 16.0, .product = 16.0, .scaling = PresetScaling::FrameArea,
       .slider = {.shown = true, .min = 1.0, .max = 400.0, .format = "%.0f"},
       .field = member<&P::shapes, &ShapeSetParams::min_area>()},
      {.key = "d_max", .flag = "--d-max", .stage = Stage::Contour, .label = "Edge length", .unit = "px",
       .help = "Longest edge allowed (paper 4.2 d_max)", .symbol = "d_max, §4.2",
       .min = 0.5, .max = kMaxLength, .paper = 20.0, .product = 20.0, .scaling = PresetScaling::FrameLength,
       .slider = {.shown = true, .min = 2.0, .max = 100.0, .format = "%.1f"},
       .field = member<&P::contour, &ContourParams::d_max>()},
      {.key = "err_max", .flag = "--err-max", .stage = Stage::Contour, .label = "Trace tolerance", .unit = "px",
       .help = "Farthest a collapse may stray from the traced boundary (paper err_max)", .symbol = "err_max, §4",
       .min = 0.0, .max = kMaxLength, .paper = 2.0, .product = 2.0, .scaling = PresetScaling::FrameLength,
       .slider = {.shown = true, .min = 0.1, .max = 10.0},
       .field = member<&P::contour, &ContourParams::err_max>()},
      {.key = "n_iter", .flag = "--n-iter", .stage = Stage::Match, .type = ParameterType::Integer,
       .label = "Matching effort", .unit = "iterations",
       .help = "ICP iterations between consecutive contours (paper 5 n_iter)", .symbol = "n_iter, §5",
       .min = 1, .max = 1000, .paper = 20, .product = 20,
       .slider = {.shown = true, .min = 1, .max = 100, .format = "%d"},
       .field = member<&P::match, &MatchParams::n_iter>()},
      {.key = "similarity", .flag = "--similarity", .stage = Stage::Match, .type = ParameterType::Switch,
       .label = "Match scale", .help = "Let ICP also fit a uniform scale, for objects that change size",
       .field = member<&P::match, &MatchParams::similarity>()},
      {.key = "untangle", .flag = "--untangle", .stage = Stage::Untangle, .type = ParameterType::Choice,
       .label = "Untangle method", .help = "Method", .symbol = "§6",
       .choices = {{"sequential", "linear in frames"},
                   {"paper", "path enumeration (paper 6), exponential in frames, refused past --untangle-cap"}},
       .field = member<&P::untangle, &UntangleParams::method>()},
      {.key = "split_penalty", .flag = "--split-penalty", .stage = Stage::Untangle,
       .label = "Split cost", .unit = "px^2",
       .help = "Cost of a split, in squared pixels of placement error (sequential method)",
       .min = 0.0, .max = 1e9, .paper = 10000.0, .product = 10000.0, .advanced = true,
       .field = member<&P::untangle, &UntangleParams::split_penalty>()},
      {.key = "tangential_weight", .flag = "--tangential-weight", .stage = Stage::Untangle,
       .label = "Slide weight",
       .help = "Weight of sliding along the contour relative to moving off it (sequential method)",
       .min = 0.0, .max = 1.0, .paper = 0.25, .product = 0.25, .advanced = true,
       .field = member<&P::untangle, &UntangleParams::tangential_weight>()},
      {.key = "skip_tolerance", .flag = "--skip-tolerance", .stage = Stage::Untangle,
       .label = "Skip tolerance", .unit = "px",
       .help = "Farthest a skipped key vertex may lie from the chord (sequential method)",
       .min = 0.0, .max = kMaxLength, .paper = 1.0, .product = 0.5, .scaling = PresetScaling::FrameLength,
       .advanced = true, .field = member<&P::untangle, &UntangleParams::skip_tolerance>()},
      {.key = "l_max", .flag = "--l-max", .stage = Stage::PruneSpatial, .type = ParameterType::Integer,
       .label = "Shortcut span", .unit = "edges",
       .help = "Most original edges one shortcut may replace (paper 7.1 l_max)", .symbol = "l_max, §7.1",
       .min = 1, .max = 1000, .paper = 5, .product = 5,
       .slider = {.shown = true, .min = 1, .max = 20, .format = "%d"},
       .field = member<&P::spatial, &SpatialPruneParams::l_max>()},
      {.key = "w_base", .flag = "--w-base", .stage = Stage::PruneSpatial, .label = "Simplify", .unit = "px",
       .help = "Weight per kept edge, against a shortcut's error: higher = fewer points (paper w_base)",
       .symbol = "w_base, §7.1",
       .min = 0.0, .max = kMaxLength, .paper = 0.5, .product = 0.5, .scaling = PresetScaling::FrameLength,
       .slider = {.shown = true, .min = 0.0, .max = 5.0},
       .field = member<&P::spatial, &SpatialPruneParams::w_base>()},
      // Not in the paper. The product preset's 4 is 2 x err_max.
      {.key = "refit_shift", .flag = "--refit-shift", .stage = Stage::PruneSpatial,
       .label = "Re-placement", .unit = "px",
       .help = "Farthest a kept vertex may move when re-placed onto the fitted edges (0 = no re-placement)",
       .min = 0.0, .max = kMaxLength, .paper = 0.0, .product = 4.0, .scaling = PresetScaling::FrameLength,
       .field = {&getRefitShift, &setRefitShift}},
      {.key = "transform", .flag = "--transform", .stage = Stage::Track, .type = ParameterType::Choice,
       .label = "Transform",
       .help = "The shape's transform track, fitted to the carried vertices and keyed apart from the points",
       .choices = {{"none", "no transform: the points carry all the motion"},
                   {"similarity", "translate, rotate and uniform scale about the shape's centre"},
                   {"affine", "any 2x3 affine map (adds skew and non-uniform scale)"}},
       .paper = 0, .product = 1, .field = member<&P::track, &TrackParams::transform>()},
      {.key = "points", .flag = "--points", .stage = Stage::Track, .type = ParameterType::Choice,
       .label = "Point motion", .help = "How the vertices move from frame to frame",
       .choices = {{"untangled", "where untangling put them, on the dense contour's vertices (the paper)"},
                   {"material", "carried with the object's motion onto each frame's traced boundary"}},
       .paper = 0, .product = 1, .field = member<&P::track, &TrackParams::follow_material>()},
      {.key = "slide_window", .flag = "--slide-window", .stage = Stage::Track, .label = "Slide window", .unit = "px",
       .help = "Farthest along the boundary a carried vertex may stand from where the motion carried it, "
               "or from its untangled position",
       .min = 0.0, .max = kMaxLength, .paper = 20.0, .product = 20.0, .scaling = PresetScaling::FrameLength,
       .advanced = true, .field = member<&P::track, &TrackParams::slide_window>()},
      {.key = "transform_tolerance", .flag = "--transform-tolerance", .stage = Stage::Track,
       .label = "Transform tolerance", .unit = "px",
       .help = "Farthest the keyed transform may move a point from the transform fitted on each frame",
       .min = 0.001, .max = kMaxLength, .paper = 0.05, .product = 0.05, .advanced = true,
       .field = member<&P::track, &TrackParams::transform_tolerance>()},
      {.key = "curve", .flag = "--curve", .stage = Stage::Curve, .type = ParameterType::Choice,
       .label = "Outline",
       .help = "The shape's outline: straight edges between the vertices, or a smooth spline through a few of them",
       .choices = {{"polygon", "every kept vertex, joined by straight edges (the paper)"},
                   {"bezier", "a cubic Bezier spline: the fewest vertices as anchors, with handles"}},
       .paper = 0, .product = 1, .field = member<&P::curve, &CurveParams::kind>()},
      {.key = "curve_tolerance", .flag = "--curve-tolerance", .stage = Stage::Curve,
       .label = "Curve tolerance", .unit = "px",
       .help = "Farthest the traced boundary may lie from the spline on 9 frames in 10 (twice that on the rest): higher = fewer anchors",
       .min = 0.05, .max = kMaxLength, .paper = 1.0, .product = 1.0, .scaling = PresetScaling::FrameLength,
       .slider = {.shown = true, .min = 0.1, .max = 5.0},
       .field = member<&P::curve, &CurveParams::tolerance>()},
      {.key = "corner_angle", .flag = "--corner-angle", .stage = Stage::Curve, .label = "Corner angle", .unit = "deg",
       .help = "How sharply the boundary must turn at an anchor to make it a corner (free handles) rather than smooth",
       .min = 0.0, .max = 180.0, .paper = 60.0, .product = 60.0, .slider = {.shown = true, .min = 10.0, .max = 170.0, .format = "%.0f"},
       .field = member<&P::curve, &CurveParams::corner_angle>()},
      {.key = "theta_kf", .flag = "--theta-kf", .stage = Stage::PruneTemporal, .label = "Key tolerance", .unit = "px",
       .help = "Farthest any frame between keys may stray (see --temporal-error): higher = fewer keyframes "
               "(paper 7.2 theta_kf)", .symbol = "θ_kf, §7.2",
       .min = 0.0, .max = kMaxLength, .paper = 3.0, .product = 1.5, .scaling = PresetScaling::FrameLength,
       .slider = {.shown = true, .min = 0.1, .max = 20.0},
       .field = member<&P::temporal, &TemporalPruneParams::theta_kf>()},
      {.key = "temporal_error", .flag = "--temporal-error", .stage = Stage::PruneTemporal,
       .type = ParameterType::Choice,
       .label = "Key error measure",
       .help = "What theta_kf bounds when nothing is tracked (--transform none, --points untangled); "
               "a tracked shape's fitted keys always use boundary",
       .choices = {{"boundary", "distance of each interpolated vertex and edge midpoint to that frame's traced boundary"},
                   {"position", "distance of each interpolated vertex to its own position"},
                   {"paper", "perpendicular distance in R^2N (the paper's reading)"}},
       .field = member<&P::temporal, &TemporalPruneParams::error>()},
  };
}

bool isNumeric(const Parameter& p) { return p.type == ParameterType::Real || p.type == ParameterType::Integer; }

std::string capitalised(std::string text) {
  if (!text.empty()) text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
  return text;
}
// "Longest edge" -> "longest edge", but "ICP iterations" stays.
std::string lowercaseFirst(std::string text) {
  if (text.size() > 1 && !std::isupper(static_cast<unsigned char>(text[1])))
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

std::string withUnit(const std::string& number, const char* unit) {
  return *unit ? number + " " + unit : number;
}

}  // namespace

const std::vector<Parameter>& parameterTable() {
  static const std::vector<Parameter> table = makeTable();
  return table;
}

const Parameter* findParameter(std::string_view key) {
  for (const Parameter& p : parameterTable())
    if (key == p.key) return &p;
  return nullptr;
}

PipelineParams paperDefaults() {
  PipelineParams params;
  for (const Parameter& p : parameterTable()) p.field.set(params, p.paper);
  return params;
}

double presetLengthScale(int width, int height) { return std::max(1.0, std::min(width, height) / 480.0); }

double productDefault(const Parameter& parameter, int width, int height) {
  const double s = presetLengthScale(width, height);
  switch (parameter.scaling) {
    case PresetScaling::None: break;
    case PresetScaling::FrameLength: return parameter.product * s;
    case PresetScaling::FrameArea: {  // unlike lengths, areas shrink on frames below 480p too
      const double side = std::min(width, height) / 480.0;
      return parameter.product * side * side;
    }
  }
  return parameter.product;
}

// The product preset was tuned once on the seven 854x480 DAVIS sequences
// (docs/pipeline.md, Presets): the paper's d_max / err_max / l_max / w_base with vertex re-placement,
// and theta_kf halved since re-placed keys leave the interpolation as the main error.
// Lengths grow with the frame (relative tolerances keep the raster error, a fraction
// of the image), but never shrink below their 480p values: finer than that traces
// pixel noise.
PipelineParams productDefaults(int width, int height) {
  PipelineParams params = paperDefaults();
  for (const Parameter& p : parameterTable()) p.field.set(params, productDefault(p, width, height));
  return params;
}

ValueRange valueRange(const Parameter& parameter) {
  return {parameter.min, parameter.max, parameter.type == ParameterType::Integer, parameter.unit};
}

std::string formatNumber(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.15g", value);
  return text;
}

std::string describeRange(const ValueRange& range) {
  return std::string(range.integer ? "an integer" : "a number") + " from " + formatNumber(range.min) + " to " +
         withUnit(formatNumber(range.max), range.unit);
}

std::string valueProblem(const ValueRange& range, double value) {
  const bool fits = std::isfinite(value) && value >= range.min && value <= range.max &&
                    (!range.integer || value == std::floor(value));
  return fits ? "" : "must be " + describeRange(range) + " (got " + formatNumber(value) + ")";
}

ParsedValue parseValue(std::string_view text, const ValueRange& range) {
  const std::string s(text);
  const std::string shown = s.size() > 40 ? s.substr(0, 40) + "..." : s;
  const std::string refused = "must be " + describeRange(range) + " (got \"" + shown + "\")";
  // Plain decimal notation only: no spaces, hex, "inf" or "nan".
  if (s.empty() || s.find_first_not_of("0123456789+-.eE") != std::string::npos) return {0.0, refused};
  char* end = nullptr;
  errno = 0;
  double value = 0.0;
  if (range.integer) {
    const long long n = std::strtoll(s.c_str(), &end, 10);
    if (errno == ERANGE) return {0.0, refused};
    value = static_cast<double>(n);
  } else {
    value = std::strtod(s.c_str(), &end);
  }
  if (end != s.c_str() + s.size()) return {0.0, refused};
  if (!valueProblem(range, value).empty()) return {0.0, refused};
  return {value, ""};
}

ParsedValue parseParameterValue(const Parameter& parameter, std::string_view text) {
  switch (parameter.type) {
    case ParameterType::Real:
    case ParameterType::Integer: return parseValue(text, valueRange(parameter));
    case ParameterType::Choice: {
      std::string names;
      for (std::size_t i = 0; i < parameter.choices.size(); ++i) {
        if (text == parameter.choices[i].name) return {static_cast<double>(i), ""};
        names += (i ? ", " : "") + std::string(parameter.choices[i].name);
      }
      return {0.0, "must be one of " + names + " (got \"" + std::string(text) + "\")"};
    }
    case ParameterType::Switch:
      if (text == "on" || text == "true" || text == "1") return {1.0, ""};
      if (text == "off" || text == "false" || text == "0") return {0.0, ""};
      return {0.0, "must be on or off (got \"" + std::string(text) + "\")"};
  }
  return {0.0, "has an unknown type"};
}

std::string formatParameterValue(const Parameter& parameter, double value) {
  switch (parameter.type) {
    case ParameterType::Real:
    case ParameterType::Integer: return formatNumber(value);
    case ParameterType::Choice: {
      const auto i = static_cast<std::size_t>(value);
      return value >= 0.0 && i < parameter.choices.size() ? parameter.choices[i].name : "?";
    }
    case ParameterType::Switch: return value != 0.0 ? "on" : "off";
  }
  return "?";
}

namespace {

// "20 x s" style: the product preset's value at 480p, marked when it grows with the frame.
// `times` is the multiplication sign with its spaces; s scales lengths, a areas.
std::string productText(const Parameter& p, const char* times) {
  const std::string value = formatParameterValue(p, p.product);
  switch (p.scaling) {
    case PresetScaling::None: break;
    case PresetScaling::FrameLength: return value + times + "s";
    case PresetScaling::FrameArea: return value + times + "a";
  }
  return value;
}

// The choices' names, each followed by `between` and its help unless `between` is null.
std::string choicesText(const Parameter& p, const char* quote, const char* between) {
  std::string text;
  for (const ParameterChoice& c : p.choices)
    text += (text.empty() ? "" : between ? "; " : ", ") + std::string(quote) + c.name + quote +
            (between ? between + std::string(c.help) : "");
  return text;
}

}  // namespace

std::string parameterLabel(const Parameter& p) {
  return *p.unit && isNumeric(p) ? std::string(p.label) + " (" + p.unit + ")" : std::string(p.label);
}

std::string parameterTooltip(const Parameter& p) {
  std::string tip = std::string(p.help) + "\n";
  if (p.type == ParameterType::Choice) tip += choicesText(p, "", ": ") + "\n";
  tip += *p.symbol ? std::string("Paper: ") + p.symbol : std::string("Not in the paper");
  tip += std::string("   |   ") + p.key + ", " + p.flag;
  if (isNumeric(p)) tip += "\nCtrl+click to type a value: " + describeRange(valueRange(p));
  return tip;
}

std::string parameterCommandLineHelp(const Parameter& p) {
  std::string help = capitalised(stageName(p.stage)) + ": " + lowercaseFirst(p.help);
  std::string facts;
  if (isNumeric(p)) facts = withUnit(formatNumber(p.min) + " to " + formatNumber(p.max), p.unit) + "; ";
  if (p.type == ParameterType::Choice) help += ": " + choicesText(p, "", " = ");
  const bool same = p.product == p.paper && p.scaling == PresetScaling::None;
  facts += same ? "default " + formatParameterValue(p, p.paper)
                : "default " + productText(p, " x ") + ", " + formatParameterValue(p, p.paper) + " with --preset paper";
  if (p.advanced) facts += "; advanced";
  return help + " [" + facts + "]";
}

std::string parametersMarkdown() {
  std::string md =
      "<!-- Generated from core/src/parameters.cpp: `tutrace params --update-readme README.md` rewrites it. -->\n\n"
      "| option | key | product (≤ 480p) | paper | accepted | meaning |\n|---|---|---|---|---|---|\n";
  for (const Parameter& p : parameterTable()) {
    std::string accepted, product = productText(p, " × "), paper = formatParameterValue(p, p.paper);
    if (isNumeric(p)) accepted = withUnit(formatNumber(p.min) + " to " + formatNumber(p.max), p.unit);
    else if (p.type == ParameterType::Switch) accepted = "flag";
    else accepted = choicesText(p, "`", nullptr);
    if (p.type == ParameterType::Choice) product = "`" + product + "`", paper = "`" + paper + "`";
    std::string meaning = capitalised(stageName(p.stage)) + ": " + lowercaseFirst(p.help);
    if (p.type == ParameterType::Choice) meaning += ": " + choicesText(p, "`", ": ");
    if (p.advanced) meaning += " *(advanced)*";
    md += "| `" + std::string(p.flag) + "` | `" + p.key + "` | " + product + " | " + paper + " | " + accepted + " | " +
          meaning + " |\n";
  }
  md += "\nWith *s* = max(1, min(W, H) / 480), the product preset's lengths grow with frames above 480p; with *a* = (min(W, H) / 480)², its areas follow the frame's size either way. A value "
        "outside the accepted range is refused (exit 2), on the command line as in a project file.\n\n";
  return md;
}

std::string withParametersMarkdown(const std::string& readme) {
  static const std::string begin = "<!-- parameters:begin -->\n", end = "<!-- parameters:end -->";
  const std::size_t from = readme.find(begin);
  const std::size_t to = from == std::string::npos ? std::string::npos : readme.find(end, from + begin.size());
  if (to == std::string::npos)
    throw Error(ErrorKind::BadInput, "no \"<!-- parameters:begin -->\" line followed by \"<!-- parameters:end -->\"");
  return readme.substr(0, from + begin.size()) + parametersMarkdown() + readme.substr(to);
}

}  // namespace tutrace
