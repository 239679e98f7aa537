// SVG 1.1 with SMIL animation: one <path> whose "d" is animated by
// <animate calcMode="linear">, and static per-frame SVGs. Reference: SVG 1.1
// section 19 (animation), docs/formats.md section 5.
//
// Time, not frames: the lifetime's first frame is t = 0 and frame f is at
// (f - first) / fps; fill="freeze" holds the last value. keyTimes are written with
// full precision (4 decimals would misplace a key by a fraction of a frame). Both
// lifetime ends are always values, evaluated from the shape, which gives the holds
// when the first key comes after the first frame or the last before the last.
// User units are pixels through the viewBox; a non-square pixel aspect stretches
// the displayed width.
#include <filesystem>

#include "export/export_text.h"
#include "tutrace/atomic_file.h"
#include "tutrace/error.h"
#include "tutrace/export.h"

namespace tutrace {

namespace {

using export_text::number;

std::string pathData(const Polygon& points, bool closed) {
  std::string d;
  for (std::size_t i = 0; i < points.size(); ++i)
    d += (i == 0 ? "M " : " L ") + number(points[i].x) + " " + number(points[i].y);
  if (closed) d += " Z";
  return d;
}

std::string svgOpening(const AnimatedShape& shape) {
  const std::string w = std::to_string(shape.width), h = std::to_string(shape.height);
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(shape.width * shape.pixel_aspect) +
         "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\" preserveAspectRatio=\"none\">\n"
         "  <rect x=\"0\" y=\"0\" width=\"" + w + "\" height=\"" + h + "\" fill=\"#000\"/>\n";
}

}  // namespace

std::string exportSvg(const AnimatedShape& shape, const ExportSettings& settings) {
  const int first = shape.first_frame, last = shape.last_frame;
  std::string svg = svgOpening(shape);
  svg += "  <!-- Tutrace: frames " + std::to_string(settings.targetFrame(first)) + ".." +
         std::to_string(settings.targetFrame(last)) + " at " + std::to_string(settings.fps.numerator) + "/" +
         std::to_string(settings.fps.denominator) + " fps; frame f is at t = (f - " +
         std::to_string(settings.targetFrame(first)) + ") / fps -->\n";
  const std::string opening = pathData(shape.evaluate(first), shape.closed);
  svg += "  <path fill=\"#fff\" fill-rule=\"evenodd\" d=\"" + opening + "\"";
  if (last <= first || shape.keyframes.size() < 2) return svg + "/>\n</svg>\n";

  std::string key_times = "0", values = opening;
  for (const Keyframe& key : shape.keyframes) {
    if (key.frame <= first || key.frame >= last) continue;
    key_times += ";" + number(static_cast<double>(key.frame - first) / (last - first));
    values += ";\n      " + pathData(key.points, shape.closed);
  }
  key_times += ";1";
  values += ";\n      " + pathData(shape.evaluate(last), shape.closed);
  const double duration_seconds =
      static_cast<double>(last - first) * settings.fps.denominator / static_cast<double>(settings.fps.numerator);
  svg += ">\n    <animate attributeName=\"d\" begin=\"0s\" dur=\"" + number(duration_seconds) +
         "s\" fill=\"freeze\" calcMode=\"linear\"\n      keyTimes=\"" + key_times + "\"\n      values=\"" + values +
         "\"/>\n  </path>\n</svg>\n";
  return svg;
}

std::string exportSvgFrame(const AnimatedShape& shape, int frame) {
  return svgOpening(shape) + "  <path fill=\"#fff\" fill-rule=\"evenodd\" d=\"" +
         pathData(shape.evaluate(frame), shape.closed) + "\"/>\n</svg>\n";
}

std::string svgFrameFileName(long long target_frame) {
  char name[48];
  std::snprintf(name, sizeof name, "frame.%04lld.svg", target_frame);
  return name;
}

void writeSvgFrames(const std::string& folder, const AnimatedShape& shape, const ExportSettings& settings) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (!std::filesystem::is_directory(folder))
    throw Error(ErrorKind::OutputFailed, "cannot create the folder " + folder, folder);
  for (int f = shape.first_frame; f <= shape.last_frame; ++f)
    writeFileAtomically((std::filesystem::path(folder) / svgFrameFileName(settings.targetFrame(f))).string(),
                        exportSvgFrame(shape, f));
}

}  // namespace tutrace
