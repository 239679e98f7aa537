// `tutrace-gui --headless --actions FILE`: a line-based script of edits run through the
// editor's own edit, undo and document calls (the ones its mouse and keyboard handlers
// make), so a script reproduces what an artist does. Parsing gives plain structs; the
// runner needs an offscreen host (screenshots).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace tutrace::app {

class OffscreenHost;

struct Action {
  enum class Kind {
    Frame,         // frame N
    Select,        // select I [I...]: control points of the selected shape
    Drag,          // drag DX DY: the selection moved on the current frame, image px
    Transform,     // transform ROT_DEG SCALE [PIVOT_X PIVOT_Y]: about the pivot (default the centroid)
    DeletePoints,  // delete-points
    AddPoint,      // add-point EDGE T
    KeyMove,       // key-move FROM TO
    KeyDelete,     // key-delete F
    RekeyAll,      // rekey-all: the whole shot keyed again (key edits re-key only around themselves)
    Corner,        // corner [I...]: the selected anchors (or these) made corners
    Smooth,        // smooth [I...]: made smooth, handles aligned on the current frame
    Handle,        // handle I in|out DX DY: anchor I's handle dragged, image px
    Ripple,        // ripple FROM TO [FALLOFF]: later drags, transforms and handle drags move every key of the range
    RippleOff,     // ripple-off
    KeySelect,     // key-select [F...]: the timeline's key selection (none: cleared)
    KeyShift,      // key-shift DT: the selected keys moved by DT frames
    KeysDelete,    // keys-delete: the selected keys deleted
    Copy,          // copy: the shape on the current frame
    Paste,         // paste F: the copied shape as a key on frame F
    Set,           // set KEY VALUE: a parameter by its table key
    Undo,
    Redo,
    Export,        // export FORMAT PATH
    Screenshot,    // screenshot PATH
    Save,          // save PROJECT
  };
  Kind kind = Kind::Frame;
  int line = 0;                  // 1-based line of the script
  std::vector<double> numbers;   // the numeric arguments, in order
  std::vector<int> indices;      // select's points, key-select's frames
  std::string key, value, path;  // set's KEY and VALUE; export's FORMAT and handle's side are `key`
};

struct ParsedScript {
  std::vector<Action> actions;
  std::string error;  // "" when every line was understood; else names the line
};

// Never throws; stops at the first line it does not understand.
ParsedScript parseActionScript(std::string_view text);

// Runs `actions` on the host's editor, each after the pending pipeline result is
// shown. Returns "" on success, else why the first failing action failed (naming its line).
std::string runActionScript(OffscreenHost& host, const std::vector<Action>& actions);

}  // namespace tutrace::app
