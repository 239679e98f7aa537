// Action scripts: parsed line by line into plain actions, then run through the
// editor's public edit calls (the ones its views' handlers make).
#include "host/action_script.h"

#include <cmath>
#include <sstream>

#include "editor/edit_model.h"
#include "editor/exporters.h"
#include "host/offscreen_host.h"
#include "tutrace/animated_shape.h"
#include "tutrace/parameters.h"

namespace tutrace::app {

namespace {

struct Syntax {
  const char* word;
  Action::Kind kind;
  int min_numbers, max_numbers;  // -1: any count from min
  int texts;                     // words before the numbers (set, export, screenshot, save)
  const char* usage;
};

const Syntax kSyntax[] = {
    {"frame", Action::Kind::Frame, 1, 1, 0, "frame N"},
    {"select", Action::Kind::Select, 1, -1, 0, "select I [I...]"},
    {"drag", Action::Kind::Drag, 2, 2, 0, "drag DX DY"},
    {"transform", Action::Kind::Transform, 2, 4, 0, "transform ROT_DEG SCALE [PIVOT_X PIVOT_Y]"},
    {"delete-points", Action::Kind::DeletePoints, 0, 0, 0, "delete-points"},
    {"add-point", Action::Kind::AddPoint, 2, 2, 0, "add-point EDGE T"},
    {"key-move", Action::Kind::KeyMove, 2, 2, 0, "key-move FROM TO"},
    {"key-delete", Action::Kind::KeyDelete, 1, 1, 0, "key-delete F"},
    {"rekey-all", Action::Kind::RekeyAll, 0, 0, 0, "rekey-all"},
    {"corner", Action::Kind::Corner, 0, -1, 0, "corner [I...]"},
    {"smooth", Action::Kind::Smooth, 0, -1, 0, "smooth [I...]"},
    {"handle", Action::Kind::Handle, 3, 3, 0, "handle I in|out DX DY"},
    {"ripple", Action::Kind::Ripple, 2, 3, 0, "ripple FROM TO [FALLOFF]"},
    {"ripple-off", Action::Kind::RippleOff, 0, 0, 0, "ripple-off"},
    {"key-select", Action::Kind::KeySelect, 0, -1, 0, "key-select [F...]"},
    {"key-shift", Action::Kind::KeyShift, 1, 1, 0, "key-shift DT"},
    {"keys-delete", Action::Kind::KeysDelete, 0, 0, 0, "keys-delete"},
    {"copy", Action::Kind::Copy, 0, 0, 0, "copy"},
    {"paste", Action::Kind::Paste, 1, 1, 0, "paste F"},
    {"set", Action::Kind::Set, 0, 0, 2, "set KEY VALUE"},
    {"undo", Action::Kind::Undo, 0, 0, 0, "undo"},
    {"redo", Action::Kind::Redo, 0, 0, 0, "redo"},
    {"export", Action::Kind::Export, 0, 0, 2, "export FORMAT PATH"},
    {"screenshot", Action::Kind::Screenshot, 0, 0, 1, "screenshot PATH"},
    {"save", Action::Kind::Save, 0, 0, 1, "save PROJECT"},
};

bool readNumber(const std::string& word, double* value) {
  std::istringstream in(word);
  in >> *value;
  return in && in.peek() == std::char_traits<char>::eof() && std::isfinite(*value);
}

bool integral(double value) { return value == std::floor(value) && std::abs(value) < 1e9; }

std::string onLine(int line, const std::string& what) { return "line " + std::to_string(line) + ": " + what; }

}  // namespace

ParsedScript parseActionScript(std::string_view text) {
  ParsedScript script;
  std::istringstream lines{std::string(text)};
  std::string line_text;
  for (int line = 1; std::getline(lines, line_text); ++line) {
    if (const auto hash = line_text.find('#'); hash != std::string::npos) line_text.erase(hash);
    std::istringstream words(line_text);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    const Syntax* syntax = nullptr;
    for (const Syntax& s : kSyntax)
      if (w[0] == s.word) syntax = &s;
    if (!syntax) {
      script.error = onLine(line, "unknown action '" + w[0] + "'");
      return script;
    }
    std::string side;  // handle's in|out, between its numbers
    if (syntax->kind == Action::Kind::Handle && w.size() == 5 && (w[2] == "in" || w[2] == "out")) {
      side = w[2];
      w.erase(w.begin() + 2);
    }
    const bool side_ok = syntax->kind != Action::Kind::Handle || !side.empty();
    const int given = static_cast<int>(w.size()) - 1 - syntax->texts;
    const bool count_ok = given >= syntax->min_numbers && (syntax->max_numbers < 0 || given <= syntax->max_numbers) &&
                          static_cast<int>(w.size()) - 1 >= syntax->texts;
    const bool pivot_pair = syntax->kind != Action::Kind::Transform || given != 3;
    if (!count_ok || !pivot_pair || !side_ok) {
      script.error = onLine(line, std::string("expected '") + syntax->usage + "'");
      return script;
    }
    Action action;
    action.kind = syntax->kind;
    action.line = line;
    action.key = side;
    if (syntax->texts >= 1) (syntax->texts == 2 ? action.key : action.path) = w[1];
    if (syntax->texts == 2) (action.kind == Action::Kind::Set ? action.value : action.path) = w[2];
    for (std::size_t i = 1 + static_cast<std::size_t>(syntax->texts); i < w.size(); ++i) {
      double value = 0.0;
      if (!readNumber(w[i], &value)) {
        script.error = onLine(line, "'" + w[i] + "' is not a number (" + syntax->usage + ")");
        return script;
      }
      action.numbers.push_back(value);
    }
    using K = Action::Kind;
    const K k = action.kind;
    const bool integers = k == K::Frame || k == K::Select || k == K::KeyMove || k == K::KeyDelete || k == K::AddPoint ||
                          k == K::Corner || k == K::Smooth || k == K::Handle || k == K::Ripple ||
                          k == K::KeySelect || k == K::KeyShift || k == K::Paste;
    const bool indices = k == K::Select || k == K::Corner || k == K::Smooth || k == K::KeySelect;  // point indices or frames, never negative
    for (std::size_t i = 0; integers && i < action.numbers.size(); ++i) {
      const bool real = (k == K::AddPoint && i == 1) || (k == K::Handle && i > 0);  // add-point's T, handle's DX DY
      if (real) continue;
      if (!integral(action.numbers[i]) || ((indices || (k == K::Ripple && i == 2)) && action.numbers[i] < 0)) {
        script.error = onLine(line, "'" + w[i + 1] + "' is not a whole number (" + syntax->usage + ")");
        return script;
      }
    }
    if (indices)
      for (double n : action.numbers) action.indices.push_back(static_cast<int>(n));
    script.actions.push_back(std::move(action));
  }
  return script;
}

namespace {

// One action on the editor; "" when it was done.
std::string run(OffscreenHost& host, const Action& a) {
  Editor& editor = host.editor();
  const auto editable = [&]() -> std::string {
    if (editor.canEdit()) return "";
    return "the selected shape cannot be edited on frame " + std::to_string(editor.frame());
  };
  const auto number = [&](std::size_t i) { return a.numbers[i]; };
  switch (a.kind) {
    case Action::Kind::Frame: {
      const int frame = static_cast<int>(number(0));
      if (frame < editor.firstFrame() || frame > editor.lastFrame())
        return "frame " + std::to_string(frame) + " is outside the shot (" + std::to_string(editor.firstFrame()) + " to " +
               std::to_string(editor.lastFrame()) + ")";
      editor.setFrame(frame);
      return "";
    }
    case Action::Kind::Select: {
      const int count = editor.shape().vertexCount();
      for (int point : a.indices)
        if (point >= count) return "no point " + std::to_string(point) + " (the shape has " + std::to_string(count) + ")";
      editor.select({a.indices.begin(), a.indices.end()});
      return "";
    }
    case Action::Kind::Drag:
    case Action::Kind::Transform: {
      if (auto why = editable(); !why.empty()) return why;
      if (editor.selection().empty()) return "nothing is selected";
      SelectionTransform t;
      if (a.kind == Action::Kind::Drag) {
        t.offset = {number(0), number(1)};
      } else {
        t.degrees = number(0);
        t.scale = number(1);
        if (a.numbers.size() == 4) t.pivot = Vec2{number(2), number(3)};
      }
      editor.transformSelection(t);
      return "";
    }
    case Action::Kind::DeletePoints:
      if (auto why = editable(); !why.empty()) return why;
      if (editor.selection().empty()) return "nothing is selected";
      return editor.deleteSelectedPoints();
    case Action::Kind::AddPoint:
      if (auto why = editable(); !why.empty()) return why;
      return editor.addPoint(static_cast<int>(number(0)), number(1));
    case Action::Kind::KeyMove:
      return editor.moveKeyframe(static_cast<int>(number(0)), static_cast<int>(number(1)));
    case Action::Kind::KeyDelete:
      return editor.deleteKeyframe(static_cast<int>(number(0)));
    case Action::Kind::RekeyAll:
      return editor.rekeyAll();
    case Action::Kind::Corner:
    case Action::Kind::Smooth: {
      if (auto why = editable(); !why.empty()) return why;
      if (!editor.shape().isBezier()) return "the shape has no anchors to convert (it is a polygon)";
      const int count = editor.shape().vertexCount();
      for (int point : a.indices)
        if (point >= count) return "no point " + std::to_string(point) + " (the shape has " + std::to_string(count) + ")";
      if (!a.indices.empty()) editor.select({a.indices.begin(), a.indices.end()});
      if (editor.selection().empty()) return "nothing is selected";
      editor.convertSelection(a.kind == Action::Kind::Corner);
      return "";
    }
    case Action::Kind::Handle:
      return editor.dragHandle(static_cast<int>(number(0)), a.key == "out", {number(1), number(2)});
    case Action::Kind::Ripple: {
      const int from = static_cast<int>(number(0)), to = static_cast<int>(number(1));
      if (to < from) return "the ripple range ends before it starts";
      editor.setRipple(RippleRange{from, to, a.numbers.size() > 2 ? static_cast<int>(number(2)) : 0});
      return "";
    }
    case Action::Kind::RippleOff:
      editor.setRipple(std::nullopt);
      return "";
    case Action::Kind::KeySelect: {
      for (int f : a.indices)
        if (!editor.shape().hasKeyAt(f))
          return "no key on frame " + std::to_string(f);
      editor.selectKeys({a.indices.begin(), a.indices.end()});
      return "";
    }
    case Action::Kind::KeyShift:
      return editor.moveKeyframes(editor.keySelection(), static_cast<int>(number(0)));
    case Action::Kind::KeysDelete:
      return editor.deleteKeyframes(editor.keySelection());
    case Action::Kind::Copy:
      return editor.copyShapeHere();
    case Action::Kind::Paste: {
      const int frame = static_cast<int>(number(0));
      if (frame < editor.firstFrame() || frame > editor.lastFrame())
        return "frame " + std::to_string(frame) + " is outside the shot";
      editor.setFrame(frame);
      return editor.pasteShapeHere();
    }
    case Action::Kind::Set: {
      const Parameter* parameter = findParameter(a.key);
      if (!parameter) return "no parameter '" + a.key + "'";
      const ParsedValue parsed = parseParameterValue(*parameter, a.value);
      if (!parsed.problem.empty()) return a.key + " " + parsed.problem;
      parameter->field.set(editor.liveDocument().project.params, parsed.value);
      editor.commit();
      return "";
    }
    case Action::Kind::Undo:
      if (!editor.undoStack().canUndo()) return "nothing to undo";
      editor.undo();
      return "";
    case Action::Kind::Redo:
      if (!editor.undoStack().canRedo()) return "nothing to redo";
      editor.redo();
      return "";
    case Action::Kind::Export: {
      const tutrace::Exporter* core = findExporter(a.key);
      const auto& list = exporters();
      for (std::size_t i = 0; core && i < list.size(); ++i)
        if (list[i].core == core) {
          if (editor.exportShape(a.path, static_cast<int>(i))) return "";
          return editor.latestNotice() ? editor.latestNotice()->text : "export failed";
        }
      return "no export format '" + a.key + "'";
    }
    case Action::Kind::Screenshot:
      host.settle(2);
      if (!OffscreenHost::writePng(a.path, host.width(), host.height(), host.pixels())) return "cannot write " + a.path;
      return "";
    case Action::Kind::Save:
      if (editor.saveProject(a.path)) return "";
      return editor.latestNotice() ? editor.latestNotice()->text : "cannot save " + a.path;
  }
  return "";
}

}  // namespace

std::string runActionScript(OffscreenHost& host, const std::vector<Action>& actions) {
  for (const Action& action : actions) {
    host.settle(1);
    if (std::string why = run(host, action); !why.empty()) return onLine(action.line, why);
  }
  host.settle(1);
  return "";
}

}  // namespace tutrace::app
