// The manifest of `tutrace batch`: its shots read from JSON or CSV, each turned into the
// argument list of a `tutrace run`, so a shot takes exactly the options of the command
// line and is refused with the same messages.
#pragma once

#include <string>
#include <vector>

namespace tutrace::cli {

struct ManifestShot {
  std::string name;                    // as given, else the output's file name
  std::string input;                   // as given in the manifest
  // The options after the input as written in the manifest (what the shot's record
  // keeps), and the same with relative paths taken from the manifest's folder.
  std::vector<std::string> arguments;
  std::vector<std::string> run_arguments;  // "run", the input, then the options
  std::string problem;                 // why the shot cannot run ("" when it can)
};

// Reads a manifest (.csv by its extension, else JSON). Error(BadInput) when the file
// cannot be read or is not a manifest at all; a shot's own problem (no input, a value of
// the wrong kind) is kept in its `problem` so the other shots still run.
std::vector<ManifestShot> readManifest(const std::string& path);
// The same on the text of a manifest at `path`.
std::vector<ManifestShot> parseManifest(const std::string& text, const std::string& path);

}  // namespace tutrace::cli
