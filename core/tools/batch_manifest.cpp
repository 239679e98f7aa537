#include "batch_manifest.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_options.h"
#include "tutrace/error.h"
#include "tutrace/parameters.h"

namespace tutrace::cli {

const char* const kManifestHelp = R"(MANIFEST
  JSON: an array of shots, or {"defaults": {...}, "shots": [...]} where each shot
  takes the defaults' fields it does not set. CSV: a header row naming the fields,
  then one shot per row (an empty cell sets nothing; quote cells holding commas).
  Fields of a shot:
    input    mask sequence, a folder or a printf pattern, as `tutrace run` takes (required)
    output   the main output, format by extension as -o (required)
    exports  further outputs FORMAT=PATH: a JSON array, {"nuke": "a.py"}, or a CSV
             cell of FORMAT=PATH separated by ';'
    name     what the progress, the summary and --only call the shot (default: the
             output's file name)
    preset, and any other option of `tutrace run` by its name without the dashes,
    '-' or '_' alike (theta_kf, d-max, shapes, curve, channel, frames, fps, ...);
    a switch (similarity, nuke_set_project) takes true/false, on/off or 1/0.
  Relative paths are taken from the manifest's folder.
  Example: [{"input": "plates/a", "output": "a.json", "theta_kf": 1.5},
            {"input": "plates/b.%04d.png", "output": "b.nk", "exports": ["json=b.json"]}]

RESUMING
  A shot whose shape JSON (its output, or an export json=PATH) holds the record of
  a run on the same input files (a 64-bit FNV-1a digest of their names, sizes and
  bytes) with the same options and resolved parameters is skipped and its files are
  left untouched. That JSON is written last, so it is there only once every output
  of the shot is. A shot without a shape JSON output is traced on every run.

EXIT STATUS
  0 every shot traced or skipped; 5 one shot or more failed (each is reported with
  its error, the others still run); 1 the manifest cannot be read; 2 bad usage (a
  --shot or --only that selects no shot).
)";

namespace {

using nlohmann::json;

// A shot as the manifest gives it: field name to the text of its value(s), in order.
using ShotFields = std::vector<std::pair<std::string, std::vector<std::string>>>;

// A shot of the file, or why it could not be read as one.
struct ShotEntry {
  ShotFields fields;
  std::string problem;
};

std::string normalKey(std::string key) {
  key.erase(0, key.find_first_not_of('-'));
  std::replace(key.begin(), key.end(), '_', '-');
  std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
  return key;
}

bool isSwitch(const std::string& key) {
  if (key == "nuke-set-project") return true;
  for (const Parameter& p : parameterTable())
    if (p.type == ParameterType::Switch && key == std::string(p.flag).substr(2)) return true;
  return false;
}

std::string jsonText(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_boolean()) return value.get<bool>() ? "true" : "false";
  if (value.is_number() || value.is_null()) return value.is_null() ? "" : value.dump();
  throw std::invalid_argument("takes a string, a number or true/false, got " + value.dump());
}

std::string resolved(const std::filesystem::path& folder, const std::string& path) {
  if (path.empty() || folder.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (folder / path).string();
}

ManifestShot makeShot(const ShotFields& fields, const std::filesystem::path& folder, std::size_t index) {
  ManifestShot shot;
  std::string output;
  std::vector<std::string> exports;
  std::vector<std::string> options;
  try {
    for (const auto& [field, values] : fields) {
      const std::string key = normalKey(field);
      const std::string value = values.empty() ? "" : values.front();
      if (key == "exports" || key == "export") {
        for (const std::string& e : values)
          if (!e.empty()) exports.push_back(e);
      } else if (values.size() > 1) {
        throw std::invalid_argument("\"" + field + "\" takes one value, got a list");
      } else if (key == "name") {
        shot.name = value;
      } else if (key == "input") {
        shot.input = value;
      } else if (key == "output" || key == "o") {
        output = value;
      } else if (value.empty()) {
        continue;  // an empty CSV cell sets nothing
      } else if (isSwitch(key)) {
        std::string v = value;
        std::transform(v.begin(), v.end(), v.begin(), [](unsigned char c) { return std::tolower(c); });
        const bool on = v == "true" || v == "on" || v == "1" || v == "yes";
        if (!on && v != "false" && v != "off" && v != "0" && v != "no")
          throw std::invalid_argument("\"" + field + "\" is a switch: true/false, on/off or 1/0 (got \"" + value + "\")");
        if (on) options.push_back("--" + key);
      } else {
        options.push_back("--" + key);
        options.push_back(value);
      }
    }
    if (shot.input.empty()) throw std::invalid_argument("no \"input\"");
    if (output.empty()) throw std::invalid_argument("no \"output\"");
  } catch (const std::invalid_argument& e) {
    shot.problem = e.what();
  }
  if (shot.name.empty())
    shot.name = output.empty() ? "shot " + std::to_string(index + 1) : std::filesystem::path(output).filename().string();
  shot.arguments = {"-o", output};
  shot.run_arguments = {"run", resolved(folder, shot.input), "-o", resolved(folder, output)};
  for (const std::string& e : exports) {
    const auto equals = e.find('=');
    shot.arguments.insert(shot.arguments.end(), {"--export", e});
    shot.run_arguments.insert(shot.run_arguments.end(),
                              {"--export", equals == std::string::npos
                                               ? e
                                               : e.substr(0, equals + 1) + resolved(folder, e.substr(equals + 1))});
  }
  shot.arguments.insert(shot.arguments.end(), options.begin(), options.end());
  shot.run_arguments.insert(shot.run_arguments.end(), options.begin(), options.end());
  return shot;
}

ShotFields jsonFields(const json& object) {
  ShotFields fields;
  for (const auto& [key, value] : object.items()) {
    std::vector<std::string> values;
    try {
      if (normalKey(key) == "exports" && value.is_array()) {
        for (const json& e : value) values.push_back(jsonText(e));
      } else if (normalKey(key) == "exports" && value.is_object()) {
        for (const auto& [format, path] : value.items()) values.push_back(format + "=" + jsonText(path));
      } else {
        values.push_back(jsonText(value));
      }
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("\"" + key + "\" " + e.what());
    }
    fields.emplace_back(key, std::move(values));
  }
  return fields;
}

std::vector<ShotEntry> jsonManifest(const std::string& text, const std::string& path) {
  const auto fail = [&](const std::string& what) -> void {
    throw Error(ErrorKind::BadInput, path + ": not a manifest: " + what, path);
  };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    fail(std::string("JSON syntax error: ") + e.what());
  }
  json defaults = json::object();
  if (j.is_object()) {
    if (j.contains("defaults")) defaults = j["defaults"];
    j = j.contains("shots") ? j["shots"] : json();
  }
  if (!j.is_array() || !defaults.is_object()) fail("expected an array of shots or {\"shots\": [...]}");
  std::vector<ShotEntry> shots;
  for (const json& shot : j) {
    if (!shot.is_object()) fail("a shot is not an object: " + shot.dump());
    json merged = defaults;
    for (const auto& [key, value] : shot.items()) merged[key] = value;
    try {
      shots.push_back({jsonFields(merged), ""});
    } catch (const std::invalid_argument& e) {
      shots.push_back({{}, e.what()});
    }
  }
  return shots;
}

// One record of RFC 4180 CSV from `at`: fields split on commas, "..." quoting with "".
std::vector<std::string> csvRecord(const std::string& text, std::size_t& at) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (; at < text.size(); ++at) {
    const char c = text[at];
    if (quoted) {
      if (c == '"' && at + 1 < text.size() && text[at + 1] == '"') fields.back() += text[++at];
      else if (c == '"') quoted = false;
      else fields.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c == '\n') {
      ++at;
      break;
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  for (std::string& f : fields) {  // spaces around a cell are not part of it
    f.erase(0, f.find_first_not_of(" \t"));
    f.erase(f.find_last_not_of(" \t") + 1);
  }
  return fields;
}

std::vector<ShotEntry> csvManifest(const std::string& text, const std::string& path) {
  std::size_t at = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) at = 3;  // a spreadsheet's byte order mark
  const std::vector<std::string> header = csvRecord(text, at);
  if (header.size() == 1 && header.front().empty())
    throw Error(ErrorKind::BadInput, path + ": not a manifest: no header row", path);
  std::vector<ShotEntry> shots;
  while (at < text.size()) {
    const std::vector<std::string> row = csvRecord(text, at);
    if (row.size() == 1 && row.front().empty()) continue;
    ShotFields fields;
    if (row.size() > header.size()) {
      shots.push_back({{}, "a row of " + std::to_string(row.size()) + " cells under a header of " +
                               std::to_string(header.size())});
      continue;
    }
    for (std::size_t c = 0; c < row.size(); ++c) {
      std::vector<std::string> values{row[c]};
      if (normalKey(header[c]) == "exports") {
        values.clear();
        std::stringstream cell(row[c]);
        for (std::string e; std::getline(cell, e, ';');) {
          e.erase(0, e.find_first_not_of(' '));
          values.push_back(e);
        }
      }
      fields.emplace_back(header[c], std::move(values));
    }
    shots.push_back({std::move(fields), ""});
  }
  return shots;
}

}  // namespace

std::vector<ManifestShot> parseManifest(const std::string& text, const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::vector<ShotEntry> all = extension == ".csv" ? csvManifest(text, path) : jsonManifest(text, path);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::vector<ManifestShot> shots;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!all[i].problem.empty()) {
      ManifestShot shot;
      shot.name = "shot " + std::to_string(i + 1);
      shot.problem = all[i].problem;
      shots.push_back(std::move(shot));
      continue;
    }
    shots.push_back(makeShot(all[i].fields, folder, i));
  }
  return shots;
}

std::vector<ManifestShot> readManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw Error(ErrorKind::BadInput, "cannot read the manifest " + path, path);
  return parseManifest(text.str(), path);
}

}  // namespace tutrace::cli
