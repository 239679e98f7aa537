// The command line's options from the parameter table: every row is an option, typed
// values reach the pipeline, and every refused value exits 2 naming the option and
// its range. Also the numeric options outside the table.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cli_test_support.h"
#include "mask_test_support.h"
#include "parameter_test_support.h"
#include "tutrace/shape_json.h"

namespace tutrace {
namespace {

using testing::runCli;
using testing::shellQuote;

std::string sample() { return shellQuote(std::string(TUTRACE_SOURCE_DIR) + "/assets/sample"); }

void expectRefused(const std::string& option, const std::string& text, const std::string& says = "") {
  const testing::CliResult r = runCli(sample() + " -q -o /dev/null " + option + " " + shellQuote(text));
  EXPECT_EQ(r.exit_code, 2) << option << " " << text << ": " << r.output;
  EXPECT_FALSE(r.signalled) << option << " " << text;
  EXPECT_NE(r.output.find(option), std::string::npos) << r.output;
  if (!says.empty()) {
    EXPECT_NE(r.output.find(says), std::string::npos) << r.output;
  }
  EXPECT_LT(r.output.size(), 400u) << "a short message: " << r.output;
}

TEST(CliParameters, EveryRowRefusesNanInfinityAndOutOfRangeValuesWithExitTwo) {
  for (const Parameter& p : parameterTable()) {
    if (p.type == ParameterType::Switch) continue;
    const std::string range = p.type == ParameterType::Choice
                                  ? std::string(p.choices.front().name)
                                  : formatNumber(p.min) + " to " + formatNumber(p.max);
    for (const std::string& text : testing::refusedTexts(p)) expectRefused(p.flag, text, range);
  }
}

TEST(CliParameters, NumericOptionsOutsideTheTableRefuseNanAndOutOfRangeValues) {
  for (const char* text : {"nan", "inf", "-0.1", "1.5", "0.5x"}) expectRefused("--threshold", text, "0 to 1");
  for (const char* text : {"nan", "-1", "1.5", "10000000000", "9223372036854775807", "99999999999999999999"})
    expectRefused("--untangle-cap", text, "1000000000");
  for (const char* text : {"nan", "0", "-5", "2147483648", "1e9"}) expectRefused("--max-frame-pixels", text);
  for (const char* text : {"nan", "9223372036854775807", "-9223372036854775808", "1.5", "1e15"})
    expectRefused("--first-frame", text, "1e+15");
}

TEST(CliParameters, ATypedValueOverridesThePresetOfEveryRow) {
  testing::TempDir out;
  for (const Parameter& p : parameterTable()) {
    if (p.type != ParameterType::Real && p.type != ParameterType::Integer) continue;
    for (const char* preset : {"product", "paper"}) {
      const double value = testing::otherValue(p, p.paper);
      const std::string path = out.file(std::string(p.key) + "." + preset + ".json");
      const testing::CliResult r = runCli(sample() + " -q --frames 0:5 --preset " + preset + " " + p.flag + " " +
                                          formatNumber(value) + " -o " + shellQuote(path));
      ASSERT_EQ(r.exit_code, 0) << p.key << ": " << r.output;
      EXPECT_EQ(loadShape(path).params.at(p.key), value) << p.key << " " << preset;
    }
  }
}

TEST(CliParameters, HelpAndTheParamsCommandListEveryRow) {
  const testing::CliResult help = runCli("run --help");
  const testing::CliResult params = runCli("params");
  ASSERT_EQ(help.exit_code, 0);
  ASSERT_EQ(params.exit_code, 0);
  for (const Parameter& p : parameterTable()) {
    EXPECT_NE(help.output.find(p.flag), std::string::npos) << p.flag;
    EXPECT_NE(params.output.find(parameterCommandLineHelp(p)), std::string::npos) << p.flag;
  }
  const testing::CliResult markdown = runCli("params --markdown");
  EXPECT_EQ(markdown.exit_code, 0);
  EXPECT_EQ(markdown.output, parametersMarkdown());
}

TEST(CliParameters, UpdateReadmeRewritesOnlyTheMarkedBlock) {
  testing::TempDir dir;
  const std::string readme = dir.file("README.md");
  testing::writeFile(readme, "# Title\n<!-- parameters:begin -->\nstale\n<!-- parameters:end -->\nrest\n");
  EXPECT_EQ(runCli("params --update-readme " + shellQuote(readme)).exit_code, 0);
  EXPECT_EQ(testing::readFile(readme),
            "# Title\n<!-- parameters:begin -->\n" + parametersMarkdown() + "<!-- parameters:end -->\nrest\n");
  testing::writeFile(readme, "no markers\n");
  EXPECT_EQ(runCli("params --update-readme " + shellQuote(readme)).exit_code, 1);
}

}  // namespace
}  // namespace tutrace
