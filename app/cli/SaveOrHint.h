#pragma once

#include "core/Error.h"

#include <functional>

namespace inertialab::cli {

/// Runs a save that a command does unless told --no-save. When it fails (a read-only session,
/// a full disk) the error also says how to get the results without saving.
inline void saveOrHint(const std::function<void()>& save)
{
    try {
        save();
    } catch (const Error& e) {
        throw Error(e.sentence() + " To run without saving, add --no-save.", e.file(), e.position(),
                    e.where());
    }
}

} // namespace inertialab::cli
