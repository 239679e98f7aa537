// The editor and the parameters: which changes invalidate pinned vertex ids, and the
// editor's own command line refusing bad values.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "../core/cli_test_support.h"
#include "../core/mask_test_support.h"
#include "../core/parameter_test_support.h"
#include "editor/document.h"
#include "tutrace/parameters.h"
#include "tutrace/project_file.h"

namespace tutrace::test {
namespace {

// Every field of the stages up to untangling, listed by hand: a defaulted operator==
// compares them all, which is what this checks.
TEST(VertexIdSpace, NoticesEveryFieldOfUntanglingAndTheStagesBeforeIt) {
  const std::vector<std::pair<const char*, std::function<void(PipelineParams&)>>> changes = {
      {"d_max", [](PipelineParams& p) { p.contour.d_max += 1; }},
      {"err_max", [](PipelineParams& p) { p.contour.err_max += 1; }},
      {"n_iter", [](PipelineParams& p) { p.match.n_iter += 1; }},
      {"similarity", [](PipelineParams& p) { p.match.similarity = !p.match.similarity; }},
      {"trim_fraction", [](PipelineParams& p) { p.match.trim_fraction += 0.1; }},
      {"min_normal_dot", [](PipelineParams& p) { p.match.min_normal_dot += 0.1; }},
      {"length_factor", [](PipelineParams& p) { p.match.length_factor += 1; }},
      {"length_floor", [](PipelineParams& p) { p.match.length_floor += 1; }},
      {"candidates", [](PipelineParams& p) { p.match.candidates += 1; }},
      {"method", [](PipelineParams& p) { p.untangle.method = UntangleMethod::Paper; }},
      {"split_penalty", [](PipelineParams& p) { p.untangle.split_penalty += 1; }},
      {"tangential_weight", [](PipelineParams& p) { p.untangle.tangential_weight += 0.1; }},
      {"normal_penalty", [](PipelineParams& p) { p.untangle.normal_penalty += 1; }},
      {"spare_weight", [](PipelineParams& p) { p.untangle.spare_weight += 0.1; }},
      {"skip_tolerance", [](PipelineParams& p) { p.untangle.skip_tolerance += 1; }},
      {"max_skip", [](PipelineParams& p) { p.untangle.max_skip += 1; }},
      {"retire_tolerance", [](PipelineParams& p) { p.untangle.retire_tolerance += 1; }},
      {"path_cap", [](PipelineParams& p) { p.untangle.path_cap += 1; }},
      {"memory_budget_bytes", [](PipelineParams& p) { p.untangle.memory_budget_bytes += 1; }},
  };
  const PipelineParams base = productDefaults(854, 480);
  for (const auto& [name, change] : changes) {
    PipelineParams changed = base;
    change(changed);
    EXPECT_FALSE(app::idSpaceOf(changed) == app::idSpaceOf(base)) << name;
  }
}

TEST(VertexIdSpace, ChangesWithEveryRowUpToUntanglingAndNoLaterOne) {
  const PipelineParams base = productDefaults(854, 480);
  for (const Parameter& p : parameterTable()) {
    PipelineParams changed = base;
    p.field.set(changed, testing::otherValue(p, p.field.get(base)));
    EXPECT_EQ(app::idSpaceOf(changed) == app::idSpaceOf(base), p.stage > Stage::Untangle) << p.key;
  }
}

std::string gui() { return testing::shellQuote(TUTRACE_GUI_PATH); }

TEST(GuiCommandLine, BadOptionValuesExitTwoWithTheAcceptedRange) {
  const std::string sample = testing::shellQuote(std::string(TUTRACE_SOURCE_DIR) + "/assets/sample");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--zoom inf", "0.05 to 64"},   {"--zoom 1e38", "0.05 to 64"},  {"--zoom nan", "0.05 to 64"},
      {"--zoom 0", "0.05 to 64"},     {"--zoom -2", "0.05 to 64"},    {"--frame nan", "0 to"},
      {"--frame 1.5", "integer"},     {"--frame 99999999999", "0 to"}, {"--bench -1", "0 to 100000"},
      {"--bench 1e9", "0 to 100000"}, {"--exit-after inf", "0 to 86400"}, {"--exit-after nan", "0 to 86400"},
      {"--size 99999999999x800", "320 to 8192"}, {"--size 1280x800junk", "240 to 8192"},
      {"--size 1280", "WIDTHxHEIGHT"},
  };
  for (const auto& [option, says] : cases) {
    const testing::CommandResult r = testing::runCommand("DISPLAY= WAYLAND_DISPLAY= " + gui() + " --headless " + option +
                                                         " --screenshot /dev/null " + sample);
    EXPECT_EQ(r.exit_code, 2) << option << ": " << r.output;
    EXPECT_FALSE(r.signalled) << option;
    EXPECT_NE(r.output.find(says), std::string::npos) << option << ": " << r.output;
  }
}

TEST(GuiCommandLine, AProjectThatCannotBeOpenedSaysWhyNamingTheField) {
  testing::TempDir dir;
  const std::string project = dir.file("bad.tutrace");
  Project p;
  p.input = std::string(TUTRACE_SOURCE_DIR) + "/assets/sample";
  std::string text = projectToJson(p);
  const std::string key = "\"l_max\": ";
  const std::size_t at = text.find(key);
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at + key.size(), text.find_first_of(",\n}", at) - at - key.size(), "0");
  testing::writeFile(project, text);
  const testing::CommandResult r = testing::runCommand("DISPLAY= WAYLAND_DISPLAY= " + gui() +
                                                       " --headless --screenshot " +
                                                       testing::shellQuote(dir.file("out.png")) + " " +
                                                       testing::shellQuote(project));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("cannot open the project"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("params.l_max"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 to 1000"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace tutrace::test
