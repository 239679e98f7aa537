// `tutrace batch`: JSON and CSV manifests, a rerun that skips the shots done and leaves
// their files untouched, reruns after a parameter or an input change, a failing shot
// among good ones, the exit status and the --shot / --only selectors.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_test_support.h"
#include "mask_test_support.h"
#include "tutrace/shape_json.h"

namespace tutrace {
namespace {

using testing::runCli;
using testing::shellQuote;
using testing::TempDir;

const std::string kSample = std::string(TUTRACE_SOURCE_DIR) + "/assets/sample";

std::filesystem::file_time_type modified(const std::string& path) { return std::filesystem::last_write_time(path); }

nlohmann::json record(const std::string& path) { return nlohmann::json::parse(testing::readFile(path)).at("batch"); }

testing::CliResult batch(const std::string& manifest, const std::string& options = "") {
  return runCli("batch " + shellQuote(manifest) + " --progress lines " + options);
}

// Every one of `texts` is in the output.
void expectPrinted(const testing::CliResult& r, std::initializer_list<std::string> texts) {
  for (const std::string& text : texts) EXPECT_NE(r.output.find(text), std::string::npos) << text << "\n" << r.output;
}

// A copy of the sample the test may change.
std::string copySample(const TempDir& dir) {
  const std::filesystem::path copy = std::filesystem::path(dir.str()) / "plate";
  std::filesystem::copy(kSample, copy);
  return copy.string();
}

TEST(CliBatch, AJsonManifestTracesEveryShotAndItsExports) {
  TempDir dir;
  testing::writeFile(dir.file("shots.json"), R"({"defaults": {"preset": "paper"}, "shots": [
    {"name": "one", "input": ")" + kSample + R"(", "output": "out/one.json", "exports": ["nuke=out/one.py"]},
    {"input": ")" + kSample + R"(", "output": "out/two.json", "theta_kf": 3, "exports": {"fxs": "out/two.fxs"}}]})");
  const auto r = batch(dir.file("shots.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectPrinted(r, {"[1/2] one: traced", "[2/2] two.json: traced", "[1/2] one: 50%", "2 traced, 0 skipped, 0 failed",
                    "shots per hour"});
  for (const char* file : {"out/one.json", "out/one.py", "out/two.json", "out/two.fxs"})
    EXPECT_TRUE(std::filesystem::exists(dir.file(file))) << file;
  // The record rides along in a file every reader still takes.
  const ShapeSet set = loadShapeSet(dir.file("out/two.json"));
  EXPECT_EQ(set.params.at("theta_kf"), 3.0);
  const nlohmann::json two = record(dir.file("out/two.json"));
  EXPECT_EQ(two["parameters"]["theta_kf"], "3");
  EXPECT_EQ(two["parameters"]["d_max"], "20");  // the paper preset's, from the defaults
  EXPECT_EQ(two["input_digest"].get<std::string>().rfind("fnv1a64:", 0), 0u);
  EXPECT_EQ(two["input_digest"], record(dir.file("out/one.json"))["input_digest"]);
}

TEST(CliBatch, ACsvManifestReadsHeaderNamedColumns) {
  TempDir dir;
  testing::writeFile(dir.file("shots.csv"),
                     "name,input,output,exports,theta_kf,similarity\n"
                     "a," + kSample + ",a.json,\"svg=a.svg;nk=a.nk\",2.5,on\n"
                     "b," + kSample + ",b.json,,,\n");
  const auto r = batch(dir.file("shots.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* file : {"a.json", "a.svg", "a.nk", "b.json"}) EXPECT_TRUE(std::filesystem::exists(dir.file(file))) << file;
  EXPECT_EQ(record(dir.file("a.json"))["parameters"]["theta_kf"], "2.5");
  EXPECT_EQ(record(dir.file("a.json"))["parameters"]["similarity"], "on");
  EXPECT_EQ(record(dir.file("b.json"))["parameters"]["similarity"], "off");
}

TEST(CliBatch, ARerunSkipsTheShotsDoneAndLeavesTheirFilesUntouched) {
  TempDir dir;
  testing::writeFile(dir.file("shots.json"), R"([{"input": ")" + kSample + R"(", "output": "a.json", "exports": ["lottie=a.lottie.json"]}])");
  ASSERT_EQ(batch(dir.file("shots.json")).exit_code, 0);
  const auto json_time = modified(dir.file("a.json")), lottie_time = modified(dir.file("a.lottie.json"));
  const auto again = batch(dir.file("shots.json"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  expectPrinted(again, {"a.json: skipped"});
  expectPrinted(again, {"0 traced, 1 skipped"});
  EXPECT_EQ(modified(dir.file("a.json")), json_time);
  EXPECT_EQ(modified(dir.file("a.lottie.json")), lottie_time);

  // An output gone: the shot is traced again.
  std::filesystem::remove(dir.file("a.lottie.json"));
  const auto missing = batch(dir.file("shots.json"));
  expectPrinted(missing, {"a.json: traced"});
  EXPECT_TRUE(std::filesystem::exists(dir.file("a.lottie.json")));
}

TEST(CliBatch, AChangedParameterOrInputTracesTheShotAgain) {
  TempDir dir;
  const std::string plate = copySample(dir);
  const auto manifest = [&](const std::string& theta) {
    testing::writeFile(dir.file("shots.json"),
                       R"([{"input": ")" + plate + R"(", "output": "a.json", "theta_kf": )" + theta + "}]");
  };
  manifest("2");
  ASSERT_EQ(batch(dir.file("shots.json")).exit_code, 0);
  const nlohmann::json first = record(dir.file("a.json"));

  manifest("4");
  const auto changed = batch(dir.file("shots.json"));
  ASSERT_EQ(changed.exit_code, 0) << changed.output;
  expectPrinted(changed, {"a.json: traced"});
  EXPECT_EQ(record(dir.file("a.json"))["parameters"]["theta_kf"], "4");
  EXPECT_EQ(record(dir.file("a.json"))["input_digest"], first["input_digest"]);
  EXPECT_NE(batch(dir.file("shots.json")).output.find("a.json: skipped"), std::string::npos);

  // One frame replaced by another: same names, new bytes.
  std::filesystem::copy_file(plate + "/0003.png", plate + "/0004.png", std::filesystem::copy_options::overwrite_existing);
  const auto input = batch(dir.file("shots.json"));
  ASSERT_EQ(input.exit_code, 0) << input.output;
  expectPrinted(input, {"a.json: traced"});
  EXPECT_NE(record(dir.file("a.json"))["input_digest"], first["input_digest"]);
}

TEST(CliBatch, AFailingShotIsReportedAndTheOthersStillRun) {
  TempDir dir;
  testing::writeFile(dir.file("shots.json"), R"([
    {"input": ")" + kSample + R"(", "output": "good1.json"},
    {"input": "no/such/plate", "output": "bad.json"},
    {"input": ")" + kSample + R"(", "output": "typo.json", "d_max": -1},
    {"output": "noinput.json"},
    {"input": ")" + kSample + R"(", "output": "good2.json"},
    {"input": ["a", "b"], "output": "list.json"}])");
  const auto r = batch(dir.file("shots.json"));
  EXPECT_EQ(r.exit_code, 5) << r.output;
  expectPrinted(r, {"[2/6] bad.json: failed: ", "no/such/plate", "[3/6] typo.json: failed: bad options: --d-max",
                    "[4/6] noinput.json: failed: bad manifest entry: no \"input\"",
                    "[6/6] shot 6: failed: bad manifest entry: \"input\" takes a string", "2 traced, 0 skipped, 4 failed"});
  EXPECT_TRUE(std::filesystem::exists(dir.file("good1.json")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("good2.json")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.json")));

  // Quiet: the failures and the summary only.
  const auto quiet = runCli("batch " + shellQuote(dir.file("shots.json")) + " -q");
  EXPECT_EQ(quiet.exit_code, 5);
  EXPECT_EQ(quiet.output.find("good1.json: "), std::string::npos) << quiet.output;
  expectPrinted(quiet, {"bad.json: failed"});

  testing::writeFile(dir.file("broken.json"), "[{\"input\": ");
  EXPECT_EQ(batch(dir.file("broken.json")).exit_code, 1);
  EXPECT_EQ(batch(dir.file("absent.json")).exit_code, 1);
}

TEST(CliBatch, ShotAndOnlyRunOneShotOfTheManifest) {
  TempDir dir;
  testing::writeFile(dir.file("shots.json"), R"([
    {"name": "first", "input": ")" + kSample + R"(", "output": "1.json"},
    {"name": "second", "input": ")" + kSample + R"(", "output": "2.json"},
    {"name": "third", "input": ")" + kSample + R"(", "output": "3.json"}])");
  const auto two = batch(dir.file("shots.json"), "--shot 2");
  ASSERT_EQ(two.exit_code, 0) << two.output;
  expectPrinted(two, {"[2/3] second: traced"});
  expectPrinted(two, {"1 shots: 1 traced"});
  EXPECT_FALSE(std::filesystem::exists(dir.file("1.json")));
  EXPECT_TRUE(std::filesystem::exists(dir.file("2.json")));

  const auto third = batch(dir.file("shots.json"), "--only third");
  ASSERT_EQ(third.exit_code, 0) << third.output;
  EXPECT_TRUE(std::filesystem::exists(dir.file("3.json")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("1.json")));

  EXPECT_EQ(batch(dir.file("shots.json"), "--shot 4").exit_code, 2);
  EXPECT_EQ(batch(dir.file("shots.json"), "--only fourth").exit_code, 2);
  EXPECT_EQ(batch(dir.file("shots.json"), "--shot 0").exit_code, 2);
  const auto help = runCli("batch --help");
  EXPECT_EQ(help.exit_code, 0);
  expectPrinted(help, {"RESUMING"});
}

TEST(CliBatch, AShotWithoutAShapeJsonIsTracedOnEveryRun) {
  TempDir dir;
  testing::writeFile(dir.file("shots.json"), R"([{"input": ")" + kSample + R"(", "output": "a.nk"}])");
  ASSERT_EQ(batch(dir.file("shots.json")).exit_code, 0);
  const auto again = batch(dir.file("shots.json"));
  expectPrinted(again, {"a.nk: traced"});
}

}  // namespace
}  // namespace tutrace
