// SilhouetteFX shape file (.fxs, read by Silhouette's "Silhouette Shapes" import and
// by Mocha). Layout and coordinates as in magnoborgo/NukeFXSExporter, summarised in
// docs/formats.md section 2: origin at the image centre, y down,
// 1.0 = the image height, x times the pixel aspect; numbers in %f notation.
//
// Key frames are relative to sessionStartFrame, which is the plate's first frame
// number (shape frame 0), so a key's frame attribute is its shape frame. Each Bezier
// point is the vertex followed by its two handles; handles on the vertex make every
// corner a cusp and every edge straight (and sidestep the handle-order question).
#include "export/export_text.h"
#include "tutrace/export.h"

namespace tutrace {

std::string exportSilhouette(const AnimatedShape& shape, const ExportSettings& settings) {
  using export_text::fixed;
  const double width = shape.width, height = shape.height;
  const auto coordinate = [&](Vec2 p) {
    const std::string pair =
        "(" + fixed((p.x - width / 2.0) / height * shape.pixel_aspect, 6) + "," + fixed((p.y - height / 2.0) / height, 6) + ")";
    return pair + "," + pair + "," + pair;
  };
  const std::string closed = shape.closed ? "True" : "False";
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<Silhouette width=\"" + std::to_string(shape.width) + "\" height=\"" + std::to_string(shape.height) +
       "\" workRangeStart=\"" + std::to_string(settings.targetFrame(shape.first_frame)) + "\" workRangeEnd=\"" +
       std::to_string(settings.targetFrame(shape.last_frame)) + "\" sessionStartFrame=\"" +
       std::to_string(settings.first_frame_number) + "\">\n";
  x += "  <Layer type=\"Layer\" label=\"Tutrace\" expanded=\"True\">\n"
       "    <Properties>\n"
       "      <Property id=\"color\" constant=\"True\"><Value>(1.000000,1.000000,1.000000)</Value></Property>\n"
       "      <Property id=\"invert\" constant=\"True\"><Value>false</Value></Property>\n"
       "      <Property id=\"mode\" constant=\"True\"><Value>Add</Value></Property>\n"
       "      <Property id=\"objects\" constant=\"True\" expanded=\"True\">\n"
       "        <Object type=\"Shape\" label=\"TutraceShape\" shape_type=\"Bezier\" hidden=\"False\" locked=\"False\">\n"
       "          <Properties>\n"
       "            <Property id=\"opacity\" constant=\"True\"><Value>100</Value></Property>\n"
       "            <Property id=\"invert\" constant=\"True\"><Value>false</Value></Property>\n"
       "            <Property id=\"mode\" constant=\"True\"><Value>Add</Value></Property>\n"
       "            <Property id=\"path\">\n";
  for (const Keyframe& key : shape.keyframes) {
    x += "              <Key frame=\"" + std::to_string(key.frame) + "\" interp=\"linear\">\n";
    x += "                <Path closed=\"" + closed + "\" type=\"Bezier\">\n";
    for (const Vec2& p : key.points) x += "                  <Point>" + coordinate(p) + "</Point>\n";
    x += "                </Path>\n              </Key>\n";
  }
  x += "            </Property>\n"
       "          </Properties>\n"
       "        </Object>\n"
       "      </Property>\n"
       "    </Properties>\n"
       "  </Layer>\n"
       "</Silhouette>\n";
  return x;
}

}  // namespace tutrace
