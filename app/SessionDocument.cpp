#include "app/SessionDocument.h"

#include "core/calibration/StreamCalibrator.h"

#include <algorithm>

namespace inertialab {

std::shared_ptr<const SessionDocument> SessionDocument::load(const std::filesystem::path& folder,
                                                             const Session::Progress& progress)
{
    auto doc = std::make_shared<SessionDocument>(
        SessionDocument{Session::open(folder, progress), {}, {}, {}});
    for (const SessionNode& node : doc->session.nodes()) {
        doc->calibrated.push_back(StreamCalibrator::apply(node.recording, node.calibration));
        doc->inspections.push_back(RecordingInspection::of(node.recording));
        if (!doc->calibrated.back().time.empty()) {
            doc->range.end = std::max(doc->range.end, doc->calibrated.back().time.back());
        }
    }
    return doc;
}

} // namespace inertialab
