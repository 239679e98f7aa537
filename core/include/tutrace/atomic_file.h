// Atomic file writes: data goes to a temporary file in the same folder, is flushed,
// then renamed over the destination, so a failure never leaves a half-written file
// nor damages the previous one.
#pragma once

#include <string>
#include <string_view>

namespace tutrace {

// Throws Error(OutputFailed) naming `path` when any step fails; the temporary is removed.
void writeFileAtomically(const std::string& path, std::string_view data);

}  // namespace tutrace
