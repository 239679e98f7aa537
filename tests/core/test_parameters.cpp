// The parameter table: well formed, the presets it gives, what a change of each row
// re-runs, the values it refuses, and the README's option table generated from it.
#include "tutrace/parameters.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cfloat>
#include <cmath>
#include <set>
#include <string>

#include "mask_test_support.h"
#include "parameter_test_support.h"
#include "tutrace/error.h"

namespace tutrace {
namespace {

const int kSizes[][2] = {{0, 0}, {64, 48}, {854, 480}, {1000, 721}, {1280, 720}, {1920, 1080}, {3840, 2160},
                         {4096, 2160}, {7680, 4320}, {16384, 333}};

TEST(Parameters, EveryRowIsWellFormed) {
  std::set<std::string> keys, flags;
  for (const Parameter& p : parameterTable()) {
    SCOPED_TRACE(p.key);
    EXPECT_TRUE(keys.insert(p.key).second) << "key twice";
    EXPECT_TRUE(flags.insert(p.flag).second) << "flag twice";
    EXPECT_EQ(findParameter(p.key), &p);
    EXPECT_EQ(std::string(p.flag).rfind("--", 0), 0u);
    EXPECT_NE(std::string(p.help), "");
    ASSERT_TRUE(p.field.get && p.field.set);
    const bool numeric = p.type == ParameterType::Real || p.type == ParameterType::Integer;
    if (numeric) {
      EXPECT_TRUE(std::isfinite(p.min) && std::isfinite(p.max) && p.min <= p.max);
      EXPECT_EQ(valueProblem(valueRange(p), p.paper), "");
      for (const auto& size : kSizes) EXPECT_EQ(valueProblem(valueRange(p), productDefault(p, size[0], size[1])), "");
    }
    if (p.type == ParameterType::Choice) {
      EXPECT_GE(p.choices.size(), 2u);
      EXPECT_LT(p.paper, static_cast<double>(p.choices.size()));
      EXPECT_LT(p.product, static_cast<double>(p.choices.size()));
    }
    if (p.slider.shown) {
      EXPECT_TRUE(numeric) << "sliders are for numbers";
      if (p.slider.min != 0.0 || p.slider.max != 0.0) {
        EXPECT_LT(p.slider.min, p.slider.max);
        EXPECT_GE(p.slider.min, p.min) << "the slider may be narrower than the accepted range, not wider";
        EXPECT_LE(p.slider.max, p.max);
      }
    }
    if (p.scaling == PresetScaling::FrameLength) {
      EXPECT_EQ(std::string(p.unit), "px");
    }
    // The field holds what is set, and the other value differs.
    PipelineParams params;
    const double other = testing::otherValue(p, p.field.get(params));
    EXPECT_NE(other, p.field.get(params));
    p.field.set(params, other);
    EXPECT_EQ(p.field.get(params), other);
  }
}

// The editor names every row for what it does and explains it in a tooltip that
// gives the paper's symbol (or says it is not the paper's) and the key.
TEST(Parameters, EveryRowHasAnArtistLabelAndATooltip) {
  std::set<std::string> labels;
  for (const Parameter& p : parameterTable()) {
    SCOPED_TRACE(p.key);
    const std::string label = p.label;
    ASSERT_FALSE(label.empty());
    EXPECT_TRUE(labels.insert(label).second) << "label twice";
    EXPECT_NE(label, p.key) << "the label is the artist's word, not the key";
    EXPECT_TRUE(std::isupper(static_cast<unsigned char>(label[0])));
    const std::string with_unit = parameterLabel(p);
    const bool numeric = p.type == ParameterType::Real || p.type == ParameterType::Integer;
    if (numeric && *p.unit) EXPECT_EQ(with_unit, label + " (" + p.unit + ")");
    else EXPECT_EQ(with_unit, label);
    const std::string tooltip = parameterTooltip(p);
    EXPECT_EQ(tooltip.rfind(p.help, 0), 0u) << "starts with the help";
    EXPECT_NE(tooltip.find(p.key), std::string::npos);
    EXPECT_NE(tooltip.find(*p.symbol ? "Paper: " + std::string(p.symbol) : std::string("Not in the paper")),
              std::string::npos);
  }
  EXPECT_EQ(parameterLabel(*findParameter("theta_kf")), "Key tolerance (px)");
  EXPECT_EQ(parameterLabel(*findParameter("corner_angle")), "Corner angle (deg)");
}

TEST(Parameters, PaperDefaultsAreTheDefaultConstructedParameters) {
  EXPECT_TRUE(paperDefaults() == PipelineParams{});
  for (const Parameter& p : parameterTable()) EXPECT_EQ(p.field.get(PipelineParams{}), p.paper) << p.key;
}

// The product's tuned values, with the same arithmetic, compared bit for bit.
TEST(Parameters, ProductDefaultsAreTheTunedValuesBitForBit) {
  for (const auto& size : kSizes) {
    SCOPED_TRACE(std::to_string(size[0]) + "x" + std::to_string(size[1]));
    PipelineParams expected;
    const double scale = std::max(1.0, std::min(size[0], size[1]) / 480.0);
    expected.contour.d_max = 20.0 * scale;
    expected.contour.err_max = 2.0 * scale;
    expected.spatial.w_base = 0.5 * scale;
    expected.temporal.theta_kf = 1.5 * scale;
    expected.untangle.skip_tolerance = 0.5 * scale;
    expected.refit.enabled = true;
    expected.refit.max_shift = 2.0 * expected.contour.err_max;
    expected.track.transform = TransformKind::Similarity;
    expected.track.follow_material = true;
    expected.track.slide_window = 20.0 * scale;
    expected.curve.tolerance = 1.0 * scale;
    expected.curve.kind = CurveKind::Bezier;
    expected.shapes.mode = ShapesMode::All;
    const double side = std::min(size[0], size[1]) / 480.0;
    expected.shapes.min_area = 16.0 * side * side;
    const PipelineParams product = productDefaults(size[0], size[1]);
    EXPECT_TRUE(product == expected);
    EXPECT_EQ(product.refit.max_shift, expected.refit.max_shift);
    EXPECT_EQ(product.contour.d_max, expected.contour.d_max);
    for (const Parameter& p : parameterTable())
      EXPECT_EQ(p.field.get(product), productDefault(p, size[0], size[1])) << p.key;
  }
}

std::shared_ptr<const MaskSequence> shortSample() {
  SequenceParams sequence;
  sequence.frames = FrameRange{0, 5};
  return std::make_shared<MaskSequence>(loadMaskSequence(std::string(TUTRACE_SOURCE_DIR) + "/assets/sample", sequence));
}

// Loops over the table: a new row is covered without a new test.
TEST(Parameters, ChangingAnyRowReRunsItsStageAndTheLaterOnesOnly) {
  const auto masks = shortSample();
  for (const PipelineParams& base : {paperDefaults(), productDefaults(masks->width, masks->height)}) {
    Pipeline pipeline(masks);
    pipeline.run(base);
    for (const Parameter& p : parameterTable()) {
      SCOPED_TRACE(p.key);
      PipelineParams changed = base;
      p.field.set(changed, testing::otherValue(p, p.field.get(base)));
      ASSERT_FALSE(changed == base);
      int before[kStageCount];
      for (int s = 0; s < kStageCount; ++s) before[s] = pipeline.runCount(static_cast<Stage>(s));
      const PipelineResult result = pipeline.run(changed);
      for (int s = 0; s < kStageCount; ++s) {
        const bool reruns = s >= static_cast<int>(p.stage);
        EXPECT_EQ(pipeline.runCount(static_cast<Stage>(s)), before[s] + (reruns ? 1 : 0)) << stageName(static_cast<Stage>(s));
        EXPECT_EQ(result.stage_cached[s], !reruns) << stageName(static_cast<Stage>(s));
      }
      if (p.type == ParameterType::Real || p.type == ParameterType::Integer) {
        EXPECT_EQ(result.shape.params.at(p.key), p.field.get(changed)) << "the shape records the value used";
      }
      pipeline.run(base);
    }
  }
}

TEST(Parameters, ShapeParamsKeepTheirKeysAndAddTheOtherNumericRows) {
  const auto masks = shortSample();
  const PipelineParams params = productDefaults(masks->width, masks->height);
  const AnimatedShape shape = Pipeline(masks).run(params).shape;
  EXPECT_EQ(shape.params.at("d_max"), params.contour.d_max);
  EXPECT_EQ(shape.params.at("err_max"), params.contour.err_max);
  EXPECT_EQ(shape.params.at("n_iter"), params.match.n_iter);
  EXPECT_EQ(shape.params.at("l_max"), params.spatial.l_max);
  EXPECT_EQ(shape.params.at("w_base"), params.spatial.w_base);
  EXPECT_EQ(shape.params.at("theta_kf"), params.temporal.theta_kf);
  for (const Parameter& p : parameterTable())
    EXPECT_EQ(shape.params.count(p.key), p.type == ParameterType::Real || p.type == ParameterType::Integer ? 1u : 0u)
        << p.key;
}

TEST(Parameters, NanInfinityAndOutOfRangeValuesAreRefusedWithAReadableRange) {
  for (const Parameter& p : parameterTable()) {
    if (p.type == ParameterType::Switch) continue;
    for (const std::string& text : testing::refusedTexts(p)) {
      const ParsedValue parsed = parseParameterValue(p, text);
      EXPECT_NE(parsed.problem, "") << p.key << " accepted \"" << text << "\"";
      EXPECT_LT(parsed.problem.size(), 400u) << parsed.problem;
      EXPECT_EQ(parsed.problem.find("00000000000000000000"), std::string::npos) << parsed.problem;
    }
    EXPECT_EQ(parseParameterValue(p, formatParameterValue(p, p.paper)).problem, "") << p.key;
    EXPECT_EQ(parseParameterValue(p, formatParameterValue(p, p.paper)).value, p.paper) << p.key;
  }
  const ValueRange range{.min = 0.0, .max = 1e5, .unit = "px"};
  for (double refused : {double{NAN}, double{INFINITY}, -double{INFINITY}, DBL_MAX, -DBL_MAX, -1e-300, 100000.5})
    EXPECT_EQ(valueProblem(range, refused).rfind("must be a number from 0 to 100000 px (got ", 0), 0u)
        << valueProblem(range, refused);
  EXPECT_EQ(valueProblem(range, DBL_MAX), "must be a number from 0 to 100000 px (got 1.79769313486232e+308)");
  EXPECT_EQ(valueProblem(range, 0.0), "");
  EXPECT_EQ(valueProblem(range, 1e5), "");
  EXPECT_EQ(valueProblem({.min = 1, .max = 9, .integer = true}, 2.5), "must be an integer from 1 to 9 (got 2.5)");
  EXPECT_EQ(parseValue("2.5e1", range).value, 25.0);
  EXPECT_NE(parseValue("9223372036854775808", {.min = 0, .max = 1e18, .integer = true}).problem, "");
}

TEST(Parameters, ReadmeOptionTableIsGeneratedFromTheTable) {
  const std::string readme = testing::readFile(std::string(TUTRACE_SOURCE_DIR) + "/README.md");
  // To regenerate: build/core/tutrace params --update-readme README.md
  EXPECT_EQ(withParametersMarkdown(readme), readme)
      << "README.md's parameter table is out of date: run `tutrace params --update-readme README.md`";
  const std::string markdown = parametersMarkdown();
  for (const Parameter& p : parameterTable()) EXPECT_NE(markdown.find(std::string("`") + p.flag + "`"), std::string::npos);
  EXPECT_THROW(withParametersMarkdown("no markers"), Error);
  EXPECT_THROW(withParametersMarkdown("<!-- parameters:end -->\n<!-- parameters:begin -->\n"), Error);
  EXPECT_EQ(withParametersMarkdown("a\n<!-- parameters:begin -->\nold\n<!-- parameters:end -->\nb\n"),
            "a\n<!-- parameters:begin -->\n" + markdown + "<!-- parameters:end -->\nb\n");
}

}  // namespace
}  // namespace tutrace
