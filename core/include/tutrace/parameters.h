// The user-facing pipeline parameters as data: one row per parameter with its key,
// command-line flag, stage, unit, help, accepted range, preset defaults and the field
// it sets. The command line, the editor's sliders, the project file, the shape JSON's
// `params`, the presets and the README's option table are all generated from it, so
// a new parameter is a new row (plus the stage that reads it).
//
// The README block between <!-- parameters:begin --> and <!-- parameters:end --> is
// parametersMarkdown(); `tutrace params --update-readme README.md` rewrites it and a
// unit test fails while it is out of date.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "tutrace/pipeline.h"

namespace tutrace {

enum class ParameterType {
  Real,
  Integer,
  Choice,  // one of named values, stored as the value's index
  Switch,  // on or off, stored as 1 or 0 (a flag on the command line)
};

// How the product preset's default grows with the frame.
enum class PresetScaling {
  None,
  FrameLength,  // x presetLengthScale(width, height): a length in pixels
  FrameArea,    // x (min(width, height) / 480)^2, below 480p too: an area in pixels
};

struct ParameterChoice {
  const char* name;  // as typed and stored, e.g. "boundary"
  const char* help;  // one line
};

// The editor's slider; by default over the accepted range. A typed value (Ctrl+click)
// may still be anywhere in the accepted range.
struct ParameterSlider {
  bool shown = false;  // a slider in the editor's parameter panel
  double min = 0.0, max = 0.0;  // both 0: the accepted range
  const char* format = "%.2f";  // printf format of the value shown
};

// The field of PipelineParams a row reads and writes, as a double (an Integer's value,
// a Choice's index, a Switch's 0 or 1).
struct ParameterField {
  double (*get)(const PipelineParams&) = nullptr;
  void (*set)(PipelineParams&, double) = nullptr;
};

struct Parameter {
  const char* key;   // project file, shape JSON and editor label, e.g. "theta_kf"
  const char* flag;  // command line, e.g. "--theta-kf"
  Stage stage;       // the first stage that re-runs when it changes
  ParameterType type = ParameterType::Real;
  const char* label = "";  // the editor's name for what it does, e.g. "Key tolerance"
  const char* unit = "";  // "px", "edges", ... ("" = a plain number)
  const char* help = "";  // one line, starting with a capital, no final period
  const char* symbol = "";  // the paper's symbol and section, e.g. "θ_kf, §7.2" ("" = not in the paper)
  double min = 0.0, max = 0.0;  // accepted range, inclusive (Real and Integer)
  std::vector<ParameterChoice> choices = {};  // Choice: the names of the values 0, 1, ...
  double paper = 0.0;    // the paper preset (paperDefaults())
  double product = 0.0;  // the product preset at 480p and below
  PresetScaling scaling = PresetScaling::None;  // of the product preset
  ParameterSlider slider = {};
  bool advanced = false;  // rarely needed: marked so in the help and the README, folded away in the editor
  ParameterField field = {};
};

// Every user-facing parameter, in stage order.
const std::vector<Parameter>& parameterTable();
// The row of `key` (e.g. "theta_kf"), or nullptr.
const Parameter* findParameter(std::string_view key);

// The product preset's length scale for a frame: max(1, min(width, height) / 480).
double presetLengthScale(int width, int height);
// The default of `parameter` in the product preset for a frame of this size.
double productDefault(const Parameter& parameter, int width, int height);

// A numeric range to check values against (also for options outside the table).
struct ValueRange {
  double min = 0.0, max = 0.0;
  bool integer = false;
  const char* unit = "";
};
ValueRange valueRange(const Parameter& parameter);  // Real and Integer rows

// Readable number: %.15g (integers in full below 1e15, never 300 digits).
std::string formatNumber(double value);
// "0 to 100000 px", "an integer from 1 to 1000 edges" style, for messages.
std::string describeRange(const ValueRange& range);
// Why `value` is refused ("" when it is accepted): not finite, not an integer, or
// outside the range; the text says the range and the value, e.g.
// "must be a number from 0 to 100000 px (got nan)".
std::string valueProblem(const ValueRange& range, double value);

struct ParsedValue {
  double value = 0.0;
  std::string problem;  // "" when the text was accepted
};
// Reads all of `text` as a value in `range` (NaN and infinities are refused).
ParsedValue parseValue(std::string_view text, const ValueRange& range);
// Reads `text` as typed for `parameter`: a number in its range, or a choice's name.
// A Switch takes "on"/"off", "true"/"false" or "1"/"0".
ParsedValue parseParameterValue(const Parameter& parameter, std::string_view text);

// The value as text: a number, a choice's name, "on" / "off".
std::string formatParameterValue(const Parameter& parameter, double value);
// The editor's label with its unit, e.g. "Key tolerance (px)".
std::string parameterLabel(const Parameter& parameter);
// The editor's tooltip: the help, the paper's symbol and section (or that it is not
// the paper's), the key and flag, and the accepted range.
std::string parameterTooltip(const Parameter& parameter);
// Help for the command line: stage, help, unit, range, defaults.
std::string parameterCommandLineHelp(const Parameter& parameter);

// The README's option table (the block between the markers, markers excluded).
std::string parametersMarkdown();
// `readme` with its parameter block replaced by parametersMarkdown(); throws
// Error(BadInput) when the markers are missing or out of order.
std::string withParametersMarkdown(const std::string& readme);

}  // namespace tutrace
