// vtracer-wasm driver: PNG frames out, Node script run once, SVG polygons back.
#include "vtracer_baseline.h"

#include <stb_image_write.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "process.h"

namespace tutrace::baselines {

namespace {

namespace fs = std::filesystem;

// Value of attribute `name` in one element's text, or "" when absent.
std::string attribute(const std::string& element, const std::string& name) {
  for (std::size_t at = element.find(name + "=\""); at != std::string::npos; at = element.find(name + "=\"", at + 1)) {
    if (at == 0 || !std::isspace(static_cast<unsigned char>(element[at - 1]))) continue;  // e.g. "id" inside "grid"
    const std::size_t start = at + name.size() + 2;
    const std::size_t end = element.find('"', start);
    if (end == std::string::npos) throw std::runtime_error("SVG: unterminated attribute " + name);
    return element.substr(start, end - start);
  }
  return {};
}

Vec2 parseTranslate(const std::string& transform) {
  if (transform.empty()) return {};
  // translate(x,y) or translate(x y); nothing else is VTracer's.
  std::string text = transform;
  for (char& c : text)
    if (c == ',') c = ' ';
  double x = 0.0, y = 0.0;
  char close = 0;
  if (std::sscanf(text.c_str(), " translate ( %lf %lf %c", &x, &y, &close) == 3 && close == ')') return {x, y};
  throw std::runtime_error("SVG: unsupported transform \"" + transform + "\"");
}

// Path data with straight segments only, appended to `out` (one polygon per subpath).
void parsePathData(const std::string& d, Vec2 offset, PathSet& out) {
  const char* p = d.c_str();
  char command = 0;
  Vec2 current{}, start{};
  Polygon polygon;
  auto closeSubpath = [&] {
    // A closing vertex that repeats the first is the same corner.
    if (polygon.size() > 1 && polygon.back() == polygon.front()) polygon.pop_back();
    if (!polygon.empty()) out.push_back(std::move(polygon));
    polygon.clear();
  };
  auto skip = [&] {
    while (*p && (std::isspace(static_cast<unsigned char>(*p)) || *p == ',')) ++p;
  };
  auto number = [&] {
    skip();
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p) throw std::runtime_error("SVG: number expected in path data at \"" + std::string(p).substr(0, 20) + "\"");
    p = end;
    return v;
  };
  for (skip(); *p; skip()) {
    if (std::isalpha(static_cast<unsigned char>(*p))) command = *p++;
    else if (command == 0) throw std::runtime_error("SVG: path data must start with a command");
    switch (command) {
      case 'M': case 'm': {
        closeSubpath();
        const double x = number(), y = number();
        current = command == 'M' ? Vec2{x, y} : current + Vec2{x, y};
        start = current;
        polygon.push_back(current + offset);
        command = command == 'M' ? 'L' : 'l';  // further pairs are implicit line-tos
        break;
      }
      case 'L': case 'l': {
        const double x = number(), y = number();
        current = command == 'L' ? Vec2{x, y} : current + Vec2{x, y};
        polygon.push_back(current + offset);
        break;
      }
      case 'H': case 'h': {
        const double x = number();
        current.x = command == 'H' ? x : current.x + x;
        polygon.push_back(current + offset);
        break;
      }
      case 'V': case 'v': {
        const double y = number();
        current.y = command == 'V' ? y : current.y + y;
        polygon.push_back(current + offset);
        break;
      }
      case 'Z': case 'z':
        closeSubpath();
        current = start;
        command = 0;
        break;
      default:
        throw std::runtime_error(std::string("SVG: path command '") + command + "' is not polygon output");
    }
  }
  closeSubpath();
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

PathSet parseVtracerSvg(const std::string& svg) {
  PathSet paths;
  for (std::size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) {
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) throw std::runtime_error("SVG: unterminated <path>");
    const std::string element = svg.substr(at, end - at);
    parsePathData(attribute(element, "d"), parseTranslate(attribute(element, "transform")), paths);
  }
  return paths;
}

VtracerRun traceVtracer(const std::vector<BitMask>& masks, const VtracerSetup& setup) {
  VtracerRun run;
  if (!programAvailable("node") || !programAvailable("npm")) {
    run.note = "VTracer skipped: node/npm not found in PATH (Debian: apt-get install nodejs npm)";
    return run;
  }
  const fs::path frames_dir = fs::path(setup.work_dir) / "frames";
  const fs::path svg_dir = fs::path(setup.work_dir) / "svg";
  fs::create_directories(frames_dir);
  std::vector<unsigned char> pixels;
  for (std::size_t i = 0; i < masks.size(); ++i) {
    const BitMask& m = masks[i];
    pixels.assign(static_cast<std::size_t>(m.width()) * static_cast<std::size_t>(m.height()), 255);
    for (int y = 0; y < m.height(); ++y)
      for (int x = 0; x < m.width(); ++x)
        if (m.get(x, y)) pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(m.width()) + static_cast<std::size_t>(x)] = 0;
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.png", i);
    if (!stbi_write_png((frames_dir / name).c_str(), m.width(), m.height(), 1, pixels.data(), m.width()))
      throw std::runtime_error("cannot write " + (frames_dir / name).string());
  }

  const auto start = std::chrono::steady_clock::now();
  const ProcessResult result = runProcess({"node", setup.script, "--cache", setup.cache_dir, "--in", frames_dir.string(),
                                           "--out", svg_dir.string()}, true);
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.exit_code != 0)
    throw std::runtime_error("VTracer driver failed (exit " + std::to_string(result.exit_code) + "): node " + setup.script);
  // The script's summary is its last stdout line.
  std::string line = result.out;
  while (!line.empty() && line.back() == '\n') line.pop_back();
  line = line.substr(line.rfind('\n') == std::string::npos ? 0 : line.rfind('\n') + 1);
  const nlohmann::json summary = nlohmann::json::parse(line);
  run.version = summary.at("version").get<std::string>();
  run.node_version = summary.at("node").get<std::string>();
  run.config_json = summary.at("config").dump();
  run.trace_seconds = summary.at("to_svg_ms").get<double>() / 1000.0;
  if (summary.at("frames").get<std::size_t>() != masks.size())
    throw std::runtime_error("VTracer driver traced " + summary.at("frames").dump() + " frames, expected " +
                             std::to_string(masks.size()));
  for (std::size_t i = 0; i < masks.size(); ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "%06zu.svg", i);
    run.frames.push_back(parseVtracerSvg(readFile(svg_dir / name)));
  }
  fs::remove_all(setup.work_dir);
  run.ran = true;
  return run;
}

}  // namespace tutrace::baselines
