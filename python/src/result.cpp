#include "result.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "trace_run.h"
#include "tutrace/export.h"

namespace py = pybind11;

namespace tutrace::python {
namespace {

// One shape of a result, kept alive with its run.
struct ShapeView {
  std::shared_ptr<const TraceRun> run;
  std::size_t index = 0;
  const AnimatedShape& shape() const { return run->result.set.shapes[index]; }
};

using Points = std::vector<Vec2> Keyframe::*;

// [K, N, 2] of one of a key's point lists.
py::array_t<double> keyArray(const AnimatedShape& shape, Points member) {
  const auto k = static_cast<py::ssize_t>(shape.keyframes.size()), n = static_cast<py::ssize_t>(shape.vertexCount());
  py::array_t<double> out({k, n, static_cast<py::ssize_t>(2)});
  auto view = out.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < k; ++i) {
    const std::vector<Vec2>& points = shape.keyframes[static_cast<std::size_t>(i)].*member;
    for (py::ssize_t j = 0; j < n; ++j) {
      view(i, j, 0) = points[static_cast<std::size_t>(j)].x;
      view(i, j, 1) = points[static_cast<std::size_t>(j)].y;
    }
  }
  return out;
}

py::array_t<double> polygonArray(const Polygon& polygon) {
  py::array_t<double> out({static_cast<py::ssize_t>(polygon.size()), static_cast<py::ssize_t>(2)});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    view(static_cast<py::ssize_t>(i), 0) = polygon[i].x;
    view(static_cast<py::ssize_t>(i), 1) = polygon[i].y;
  }
  return out;
}

template <typename T, typename Get>
py::array_t<T> column(std::size_t count, Get get) {
  py::array_t<T> out(static_cast<py::ssize_t>(count));
  auto view = out.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < count; ++i) view(static_cast<py::ssize_t>(i)) = get(i);
  return out;
}

// The transform track as a dict of arrays (None for the identity).
py::object transformDict(const TransformTrack& track) {
  if (track.isIdentity()) return py::none();
  const std::size_t n = track.keyframes.size();
  py::array_t<double> translate({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(2)});
  py::array_t<double> matrix({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(2), static_cast<py::ssize_t>(3)});
  auto t = translate.mutable_unchecked<2>();
  auto m = matrix.mutable_unchecked<3>();
  for (std::size_t i = 0; i < n; ++i) {
    const TransformKey& k = track.keyframes[i];
    const Affine2 a = track.kind == TransformKind::Affine ? k.linear : k.similarityMatrix();
    const auto r = static_cast<py::ssize_t>(i);
    t(r, 0) = k.translate.x;
    t(r, 1) = k.translate.y;
    const double rows[2][3] = {{a.a, a.c, k.translate.x}, {a.b, a.d, k.translate.y}};
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) m(r, y, x) = rows[y][x];
  }
  py::dict out;
  out["kind"] = transformKindName(track.kind);
  out["center"] = py::make_tuple(track.center.x, track.center.y);
  out["key_frames"] = column<int>(n, [&](std::size_t i) { return track.keyframes[i].frame; });
  out["translate"] = translate;
  out["rotate"] = column<double>(n, [&](std::size_t i) { return track.keyframes[i].rotate; });
  out["scale"] = column<double>(n, [&](std::size_t i) { return track.keyframes[i].scale; });
  out["matrix"] = matrix;
  return out;
}

// format=None: by the path's extension as `tutrace run -o` chooses.
const Exporter& chooseExporter(const std::string& path, const py::object& format) {
  if (!format.is_none()) {
    const std::string name = py::str(format);
    if (const Exporter* e = findExporter(name)) return *e;
    std::string names;
    for (const Exporter& e : exporters()) names += (names.empty() ? "" : ", ") + std::string(e.name);
    throw py::value_error("format must be one of " + names + " (got \"" + name + "\")");
  }
  const std::vector<const Exporter*> candidates = exportersForPath(path);
  if (candidates.size() == 1) return *candidates.front();
  if (candidates.empty()) return *findExporter("json");
  std::string names;
  for (const Exporter* e : candidates) names += (names.empty() ? "" : "|") + std::string(e->name);
  throw py::value_error(path + " needs format=" + names);
}

ExportSettings exportSettings(const TraceRun& run, bool nuke_set_project, std::optional<long long> fxs_session_start) {
  ExportSettings settings{run.fps, run.result.set.source_first_frame};
  settings.nuke_set_project = nuke_set_project;
  settings.fxs_session_start = fxs_session_start;
  return settings;
}

void bindShape(py::module_& m) {
  py::class_<ShapeView>(m, "Shape", "One animated shape of a Result: N points keyed at K key frames.")
      .def_property_readonly("name", [](const ShapeView& s) { return s.shape().name; })
      .def_property_readonly("label", [](const ShapeView& s) -> py::object {
        return s.shape().label >= 0 ? py::object(py::int_(s.shape().label)) : py::none();
      }, "The label map's object id, None for binary masks.")
      .def_property_readonly("role", [](const ShapeView& s) { return shapeRoleName(s.shape().role); }, "'fill' or 'hole'.")
      .def_property_readonly("parent", [](const ShapeView& s) -> py::object {
        return s.shape().role == ShapeRole::Hole ? py::object(py::int_(s.shape().parent)) : py::none();
      }, "A hole's fill, as an index into Result.shapes; None for a fill.")
      .def_property_readonly("colour", [](const ShapeView& s) -> py::object {
        if (!s.shape().colour) return py::none();
        return py::make_tuple(s.shape().colour->r, s.shape().colour->g, s.shape().colour->b);
      })
      .def_property_readonly("first_frame", [](const ShapeView& s) { return s.shape().first_frame; })
      .def_property_readonly("last_frame", [](const ShapeView& s) { return s.shape().last_frame; })
      .def_property_readonly("curve", [](const ShapeView& s) { return curveKindName(s.shape().curve); },
                             "'polygon' or 'bezier'.")
      .def_property_readonly("vertex_count", [](const ShapeView& s) { return s.shape().vertexCount(); })
      .def_property_readonly("key_frames", [](const ShapeView& s) {
        const AnimatedShape& shape = s.shape();
        return column<int>(shape.keyframes.size(), [&](std::size_t i) { return shape.keyframes[i].frame; });
      }, "int array (K,): the key frames, in the frame numbering.")
      .def_property_readonly("keys", [](const ShapeView& s) { return keyArray(s.shape(), &Keyframe::points); },
                             "float array (K, N, 2): the points at each key, in the shape's own coordinates.")
      .def_property_readonly("tangents", [](const ShapeView& s) -> py::object {
        if (!s.shape().isBezier()) return py::none();
        return py::make_tuple(keyArray(s.shape(), &Keyframe::in), keyArray(s.shape(), &Keyframe::out));
      }, "(in, out), each (K, N, 2): a Bezier shape's tangent offsets from its points; None for a polygon.")
      .def_property_readonly("corners", [](const ShapeView& s) -> py::object {
        const AnimatedShape& shape = s.shape();
        if (!shape.isBezier()) return py::none();
        return column<bool>(shape.corner.size(), [&](std::size_t i) { return shape.corner[i] != 0; });
      }, "bool array (N,): a Bezier anchor's tangents are free; None for a polygon.")
      .def_property_readonly("transform", [](const ShapeView& s) { return transformDict(s.shape().transform); },
                             "The transform track (kind, center, key_frames, translate, rotate, scale, matrix), or None.")
      .def("points", [](const ShapeView& s, double frame) { return polygonArray(s.shape().evaluate(frame)); },
           py::arg("frame"), "float array (N, 2): the points in image coordinates at any frame.")
      .def("outline", [](const ShapeView& s, double frame) { return polygonArray(s.shape().outline(frame)); },
           py::arg("frame"), "float array (M, 2): what renders at a frame (a Bezier shape flattened).")
      .def("__repr__", [](const ShapeView& s) {
        const AnimatedShape& shape = s.shape();
        return "<tutrace.Shape '" + shape.name + "' " + shapeRoleName(shape.role) + " frames " +
               std::to_string(shape.first_frame) + ".." + std::to_string(shape.last_frame) + ", N=" +
               std::to_string(shape.vertexCount()) + ", K=" + std::to_string(shape.keyframeCount()) + ">";
      });
}

}  // namespace

void bindResult(py::module_& m) {
  bindShape(m);
  using Run = std::shared_ptr<TraceRun>;
  py::class_<TraceRun, Run>(m, "Result", "The shapes trace() made, their figures and their exports.")
      .def_property_readonly("shapes", [](const Run& run) {
        py::list shapes;
        for (std::size_t i = 0; i < run->result.set.shapes.size(); ++i) shapes.append(ShapeView{run, i});
        return shapes;
      })
      .def_property_readonly("metrics", [](const Run& run) {
        return py::module_::import("json").attr("loads")(evaluationReportJson(*run));
      }, "The figures of `tutrace eval --json` (measured on first use).")
      .def_property_readonly("stage_seconds", [](const Run& run) {
        py::dict seconds;
        for (int s = 0; s < kStageCount; ++s)
          seconds[stageName(static_cast<Stage>(s))] = run->result.sources.front().result.stage_seconds[s];
        return seconds;
      }, "The first shape's time in each pipeline stage.")
      .def_property_readonly("load_seconds", [](const Run& run) { return run->load_seconds; },
                             "Time spent reading (or converting) and cleaning the masks.")
      .def_property_readonly("warnings", [](const Run& run) {
        std::vector<std::string> out;
        for (const Diagnostic& d : matteDiagnostics(run->matte, run->params.shapes.mode == ShapesMode::Largest))
          if (d.severity == Severity::Warning) out.push_back(d.message);
        for (const Diagnostic& d : run->result.report)
          if (d.severity == Severity::Warning) out.push_back(d.message);
        return out;
      })
      .def_property_readonly("width", [](const Run& run) { return run->result.set.width; })
      .def_property_readonly("height", [](const Run& run) { return run->result.set.height; })
      .def_property_readonly("first_frame", [](const Run& run) { return run->result.set.first_frame; })
      .def_property_readonly("last_frame", [](const Run& run) { return run->result.set.last_frame; })
      .def_property_readonly("source_first_frame", [](const Run& run) { return run->result.set.source_first_frame; })
      .def_property_readonly("fps", [](const Run& run) { return run->result.set.fps; })
      .def_property_readonly("params", [](const Run& run) { return run->result.set.params; })
      .def("to_json", [](const Run& run) { return exportShapeJson(run->result.set, exportSettings(*run, false, {})); },
           "The shape JSON (version 2) as text, as write() stores it.")
      .def("write", [](const Run& run, const py::object& path, const py::object& format, bool nuke_set_project,
                       std::optional<long long> fxs_session_start) {
        const std::string file = py::str(py::module_::import("os").attr("fspath")(path));
        const Exporter& exporter = chooseExporter(file, format);
        const ExportSettings settings = exportSettings(*run, nuke_set_project, fxs_session_start);
        py::gil_scoped_release released;
        exporter.write(file, run->result.set, settings);
      }, py::arg("path"), py::arg("format") = py::none(), py::kw_only(), py::arg("nuke_set_project") = false,
         py::arg("fxs_session_start") = py::none(),
         "Writes the shapes in `format` (by default chosen by the extension; other extensions: the shape JSON).")
      .def("__repr__", [](const Run& run) {
        return "<tutrace.Result " + std::to_string(run->result.set.shapes.size()) + " shapes, frames " +
               std::to_string(run->result.set.first_frame) + ".." + std::to_string(run->result.set.last_frame) + ">";
      });
}

}  // namespace tutrace::python
