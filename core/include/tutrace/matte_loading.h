// A matte as the shape-set pipeline's layers (shape_set_pipeline.h): binary masks are one
// layer, a label map one layer per object (label_maps.h). The command line, the editor
// and the bindings load through here, so they read the same files the same way.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tutrace/error.h"
#include "tutrace/mask_sequence.h"
#include "tutrace/progress.h"
#include "tutrace/shape_set_pipeline.h"

namespace tutrace {

// Off: binary masks; On: label maps (grey values as ids too); Auto: label maps when the
// first file is a palette PNG (isLabelMapSequence).
enum class LabelMapMode { Auto, On, Off };

struct LoadedMatte {
  std::vector<MatteLayer> layers;  // at least one
  std::vector<Diagnostic> report;  // the label maps' own (ids found, gaps)
  bool label_maps = false;
};

// `only_object` picks one object of a label map (Error(BadUsage) when the input is read
// as binary masks). Errors as loadMaskSequence and loadLabelSequence.
LoadedMatte loadMatte(const std::string& input, const SequenceParams& params, LabelMapMode mode,
                      std::optional<int> only_object = std::nullopt, const Progress& progress = {});

// Every loading diagnostic; the cleaning's only for a single shape per object (`largest`),
// since a shape set keeps every part.
std::vector<Diagnostic> matteDiagnostics(const LoadedMatte& matte, bool largest);

// The matte as one mask sequence to draw and compare against: on each frame the union of
// every layer's raw and of every layer's cleaned mask (the layers share their frames),
// with every diagnostic of the loading. Binary masks are returned as they are.
std::shared_ptr<const MaskSequence> unionOfLayers(const LoadedMatte& matte);

}  // namespace tutrace
