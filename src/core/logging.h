// Logging set-up: human progress and diagnostics go to stderr, so stdout stays machine-readable.
#pragma once

namespace di {

// verbosity: 0 warnings only, 1 info, 2 debug.
void setup_logging(int verbosity);

}  // namespace di
