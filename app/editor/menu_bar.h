// The main menu bar: File, Edit, Export, View and Help, each item an editor command
// (the keyboard shortcuts run the same ones), and the document's name on the right.
#pragma once

namespace tutrace::app {

class Editor;

void drawMenuBar(Editor& editor);

}  // namespace tutrace::app
