// Project file: round trip, and every malformed input gives an Error, never a crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "../core/parameter_test_support.h"
#include "gui_test_support.h"
#include "tutrace/error.h"
#include "tutrace/parameters.h"
#include "tutrace/project_file.h"

namespace tutrace::test {
namespace {

Project sampleProject() {
  Project p;
  p.input = "/shots/a/mask.%04d.png";
  p.plate = "/shots/a/plate";
  p.sequence.channel = ChannelMode::Luma;
  p.sequence.threshold = 0.25;
  p.sequence.on_gap = GapPolicy::Hold;
  p.params.contour.d_max = 12.5;
  p.params.spatial.l_max = 7;
  p.params.temporal.theta_kf = 1.75;
  p.params.temporal.error = TemporalError::Position;
  ShapeEdits& e = p.edits(0);
  e.pins = {{4, 10, {12.25, 40.5}, {11.0, 39.0}, false}, {9, 3, {1, 2}, {3, 4}, true},
            {6, 10, {20, 30}, {21, 31}, false, true, {-2.5, 0.75}, {3.0, -1.0}}};
  e.corners = {{6, true, 10, {21, 31}, false}, {8, false, 2, {5, 6}, true}};
  e.added_keyframes = {5, 7};
  e.deleted_keyframes = {12};
  p.current_frame = 10;
  return p;
}

TEST(ProjectFile, RoundTripsHeldKeysAndInsertedPoints) {
  Project p = sampleProject();
  ShapeEdits& e = p.edits(0);
  e.held_keyframes = {0, 4, 9, 15};
  e.inserted_points = {{3, 0.25, 10, {7, 8}, false, {}},
                       {5, 0.5, 4, {9, 1}, true, {{6, {1.5, 2}, false, {}, {}}, {9, {3, 4}, true, {-1, 0}, {1, 0.5}}}}};
  EXPECT_EQ(projectFromJson(projectToJson(p)).shapes, p.shapes);
  // Without them (files written before): none.
  EXPECT_EQ(projectToJson(sampleProject()).find("inserted_points"), std::string::npos);
  EXPECT_EQ(projectToJson(sampleProject()).find("held_keyframes"), std::string::npos);
}

TEST(ProjectFile, RoundTripsEveryField) {
  const Project p = sampleProject();
  const Project q = projectFromJson(projectToJson(p));
  EXPECT_EQ(q.input, p.input);
  EXPECT_EQ(q.plate, p.plate);
  EXPECT_EQ(q.sequence.channel, p.sequence.channel);
  EXPECT_EQ(q.sequence.threshold, p.sequence.threshold);
  EXPECT_EQ(q.sequence.on_gap, p.sequence.on_gap);
  EXPECT_EQ(q.params.contour.d_max, p.params.contour.d_max);
  EXPECT_EQ(q.params.spatial.l_max, p.params.spatial.l_max);
  EXPECT_EQ(q.params.temporal.theta_kf, p.params.temporal.theta_kf);
  EXPECT_EQ(q.params.temporal.error, p.params.temporal.error);
  EXPECT_EQ(q.shapes, p.shapes);
  EXPECT_EQ(q.current_frame, p.current_frame);
}

// Each shape's edits, name, visibility and lock, under its index; shapes without any
// are left out of the file.
TEST(ProjectFile, RoundTripsTheEditsOfEveryShape) {
  Project p = sampleProject();
  ShapeEdits& hole = p.edits(3);
  hole.name = "left eye";
  hole.hidden = true;
  hole.pins = {{2, 4, {5, 6}, {5.5, 6.5}, false}};
  p.edits(5).locked = true;
  ASSERT_EQ(p.shapes.size(), 6u);
  const std::string text = projectToJson(p);
  EXPECT_EQ(text.find("\"index\": 1"), std::string::npos) << "shape 1 has no edits";
  const Project q = projectFromJson(text);
  EXPECT_EQ(q.shapes, p.shapes);
  EXPECT_EQ(q.edits(3).name, "left eye");
  EXPECT_TRUE(q.edits(5).locked);
  EXPECT_TRUE(q.edits(7).empty());
}

// A version 1 file: one shape, its edits at the top level.
TEST(ProjectFile, ReadsAVersionOneFileAsTheEditsOfShapeZero) {
  const std::string text = R"({"format": "tutrace-project", "version": 1, "input": "/shots/a", "plate": "",
    "sequence": {"channel": "auto", "threshold": 0.5, "on_gap": "stop", "on_empty": "stop"},
    "params": {"d_max": 12.5},
    "pins": [{"vertex": 4, "frame": 10, "position": [12.25, 40.5], "anchor": [11, 39], "orphaned": false}],
    "corners": [{"vertex": 6, "corner": true, "frame": 10, "anchor": [21, 31], "orphaned": false}],
    "added_keyframes": [5, 7], "deleted_keyframes": [12], "current_frame": 3})";
  const Project q = projectFromJson(text);
  ASSERT_EQ(q.shapes.size(), 1u);
  const Pin pin{4, 10, {12.25, 40.5}, {11.0, 39.0}, false};
  EXPECT_EQ(q.edits(0).pins, std::vector<Pin>{pin});
  ASSERT_EQ(q.edits(0).corners.size(), 1u);
  EXPECT_TRUE(q.edits(0).corners.front().corner);
  EXPECT_EQ(q.edits(0).added_keyframes, (std::vector<int>{5, 7}));
  EXPECT_EQ(q.edits(0).deleted_keyframes, std::vector<int>{12});
  EXPECT_EQ(q.params.contour.d_max, 12.5);
  EXPECT_EQ(q.current_frame, 3);
  EXPECT_NE(projectToJson(q).find("\"version\": 2"), std::string::npos) << "written as version 2";
  EXPECT_EQ(projectFromJson(projectToJson(q)).shapes, q.shapes);
}

// Files written before corner edits existed have no "corners"; pins without
// tangents have no "in" / "out".
TEST(ProjectFile, CornersAndTangentsAreOptional) {
  Project p = sampleProject();
  p.edits(0).corners.clear();
  p.edits(0).pins.pop_back();
  std::string text = projectToJson(p);
  EXPECT_EQ(text.find("\"in\""), std::string::npos);
  const auto at = text.find("\"corners\"");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) + 1 - at);
  const Project q = projectFromJson(text);
  EXPECT_TRUE(q.edits(0).corners.empty());
  EXPECT_EQ(q.edits(0).pins, p.edits(0).pins);
}

TEST(ProjectFile, SaveAndLoadThroughAFile) {
  const std::string path = artifactPath("roundtrip.tutrace");
  saveProject(path, sampleProject());
  EXPECT_EQ(loadProject(path).shapes, sampleProject().shapes);
  EXPECT_THROW(loadProject(artifactPath("missing.tutrace")), Error);
}

TEST(ProjectFile, MalformedInputsAreErrorsNamingTheField) {
  const std::string good = projectToJson(sampleProject());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {"", "syntax"},
      {"[]", "object"},
      {"{\"format\": \"tutrace-shape\", \"version\": 1}", "format"},
      {replaced("\"version\": 2", "\"version\": 3"), "version"},
      {replaced("\"index\": 0", "\"index\": -1"), "shapes[0].index"},
      {replaced("\"index\": 0", "\"index\": \"a\""), "shapes[0].index"},
      {replaced("\"hidden\": false", "\"hidden\": 0"), "shapes[0].hidden"},
      {replaced("\"name\": \"\"", "\"name\": 7"), "shapes[0].name"},
      {replaced("\"shapes\": [", "\"shapes\": [{\"index\": 0, \"locked\": true},"), "shapes[1].index"},
      {replaced("\"d_max\": 12.5", "\"d_max\": -1"), "params.d_max"},
      {replaced("\"d_max\": 12.5", "\"d_max\": \"big\""), "params.d_max"},
      {replaced("\"l_max\": 7", "\"l_max\": 1e300"), "params.l_max"},
      {replaced("\"l_max\": 7", "\"l_max\": 99999999999999999999"), "params.l_max"},
      {replaced("\"channel\": \"luma\"", "\"channel\": \"blue\""), "sequence.channel"},
      {replaced("\"vertex\": 4", "\"vertex\": -4"), "shapes[0].pins[0].vertex"},
      {replaced("\"added_keyframes\": [", "\"added_keyframes\": [\"x\","), "added_keyframes[0]"},
      {replaced("\"in\": [", "\"in_\": ["), "pins[2].in"},
      {replaced("\"corner\": true", "\"corner\": 1"), "corners[0].corner"},
      {replaced("\"corners\": [", "\"corners\": [3,"), "corners[0]"},
      {good.substr(0, good.size() / 2), "syntax"},
  };
  for (const auto& [text, field] : cases) {
    try {
      projectFromJson(text, "case.tutrace");
      ADD_FAILURE() << "accepted: " << text.substr(0, 80);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::BadInput);
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("case.tutrace"), std::string::npos) << e.what();
    }
  }
}

// The project's text with params.<key> set to `value` (JSON text).
std::string withParam(const std::string& project, const std::string& key, const std::string& value) {
  const std::string at = "\"" + key + "\": ";
  const auto from = project.find(at);
  EXPECT_NE(from, std::string::npos) << key;
  const auto to = project.find_first_of(",\n}", from + at.size());
  std::string s = project;
  return s.replace(from + at.size(), to - from - at.size(), value);
}

TEST(ProjectFile, EveryParameterOfTheTableRoundTrips) {
  for (const Parameter& p : parameterTable()) {
    Project project = sampleProject();
    p.field.set(project.params, testing::otherValue(p, p.field.get(project.params)));
    const Project back = projectFromJson(projectToJson(project));
    EXPECT_TRUE(back.params == project.params) << p.key;
    EXPECT_NE(projectToJson(project).find(std::string("\"") + p.key + "\""), std::string::npos) << p.key;
  }
}

TEST(ProjectFile, AMissingParameterKeepsThePaperValue) {
  const Project project = sampleProject();
  std::string text = projectToJson(project);
  const auto at = text.find("  \"split_penalty\"");
  ASSERT_NE(at, std::string::npos);
  text.erase(at, text.find('\n', at) + 1 - at);
  Project expected = project;
  expected.params.untangle.split_penalty = paperDefaults().untangle.split_penalty;
  EXPECT_TRUE(projectFromJson(text).params == expected.params);
}

TEST(ProjectFile, RefusedParameterValuesNameTheFieldAndTheRange) {
  const std::string good = projectToJson(sampleProject());
  for (const Parameter& p : parameterTable()) {
    std::vector<std::pair<std::string, std::string>> cases;  // JSON value, what the message says
    switch (p.type) {
      case ParameterType::Real:
      case ParameterType::Integer: {
        const std::string range = formatNumber(p.min) + " to " + formatNumber(p.max);
        // JSON has no NaN or infinity (1e999 is a syntax error): the largest finite values stand in.
        const char* kind = p.type == ParameterType::Integer ? "integer" : "number";
        cases = {{formatNumber(p.max * 2 + 1), range}, {formatNumber(p.min - 1), range}, {"1.7e308", kind},
                 {"-1.7e308", kind}, {"\"3\"", kind}, {"true", kind}, {"null", kind}};
        if (p.type == ParameterType::Integer) cases.push_back({formatNumber(p.min + 0.5), "integer"});
        break;
      }
      case ParameterType::Choice: cases = {{"\"nonsense\"", p.choices.front().name}, {"3", "string"}}; break;
      case ParameterType::Switch: cases = {{"\"yes\"", "boolean"}, {"1", "boolean"}}; break;
    }
    for (const auto& [value, says] : cases) {
      try {
        projectFromJson(withParam(good, p.key, value), "case.tutrace");
        ADD_FAILURE() << p.key << " accepted " << value;
      } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.kind(), ErrorKind::BadInput);
        EXPECT_NE(message.find(std::string("params.") + p.key), std::string::npos) << message;
        EXPECT_NE(message.find(says), std::string::npos) << message;
        EXPECT_LT(message.size(), 300u) << message;
      }
    }
  }
}

}  // namespace
}  // namespace tutrace::test
