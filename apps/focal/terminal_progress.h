#pragma once
// A progress bar on stderr for long work (a reference render, a volume load): drawn only on
// a terminal, and only once the work has taken more than a second.
#include <string>

#include <focal/core/progress.h>

namespace focal::app {

/// A callback drawing "LABEL [#####     ]  42%  ETA 0:31" on stderr. Silent when `enabled` is false or
/// stderr is not a terminal. The bar ends with a newline once it reaches 100 %.
ProgressCallback terminal_progress(std::string label, bool enabled = true);

} // namespace focal::app
