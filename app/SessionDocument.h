#pragma once

#include "core/pipeline/ProcessedSession.h"

namespace inertialab {

/// The workbench's open session: the pipeline's processed session (core/pipeline), which
/// WorkbenchDocument holds with the user's settings.
using SessionDocument = ProcessedSession;

} // namespace inertialab
