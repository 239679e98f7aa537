// `tutrace batch MANIFEST`: every shot of a manifest (batch_manifest.h) traced in turn,
// with a progress line per shot, resumable from the outputs themselves.
#pragma once

#include <string>

#include "cli_options.h"

namespace tutrace::cli {

// Runs the selected shots; returns the exit status (kManifestHelp). Throws Error for a
// manifest that cannot be read or a selection of no shot.
int batchCommand(const BatchOptions& options);

// The 64-bit FNV-1a digest of a sequence's files, their names (not their folder),
// sizes and bytes, in listing order, as "fnv1a64:" and 16 hex digits. Error(BadInput)
// when the input lists no frame.
std::string inputDigest(const std::string& input);

}  // namespace tutrace::cli
