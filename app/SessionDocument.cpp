#include "app/SessionDocument.h"

#include "core/Error.h"

namespace inertialab {

std::shared_ptr<const SessionDocument> openForWorkbench(const std::filesystem::path& folder,
                                                        const Session::Progress& progress,
                                                        const std::atomic<bool>* cancel,
                                                        bool diskCache)
{
    auto doc = std::make_shared<SessionDocument>(
        ProcessedSession::open(folder, SyncParams{}, progress, cancel, diskCache));
    if (doc->sync) {
        try {
            doc->sync->save(SyncReport::pathIn(doc->session.folder()));
        } catch (const Error& e) {
            doc->warnings.push_back(std::string("the synchronization report was not kept: ") +
                                    e.what());
        }
    }
    return doc;
}

} // namespace inertialab
