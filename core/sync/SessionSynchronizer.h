#pragma once

#include "core/io/BodyLocation.h"
#include "core/io/CalibratedStream.h"
#include "core/sync/MotionOnsetDetector.h"
#include "core/sync/SyncReport.h"
#include "core/sync/ZeroErrorCompensation.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <vector>

namespace inertialab {

class Session;

struct SyncParams {
    MotionOnsetParams onset;
    ZeroErrorParams zeroError;
    BodyLocation reference = BodyLocation::Waist; ///< the thesis aligns to one node
    double restS = 2.0;              ///< s at or below H1 that separate two motion starts
    double matchToleranceS = 0.9;    ///< s; motion starts this close count as one event. Under
                                     ///< half a counter wrap (1 s), so a wrap is never in doubt
    double minMatchedFraction = 0.5; ///< of the motion starts (of the node with fewer) that
                                     ///< must match, else the node is from another recording
    double maxMeanOffsetS = 0.25;    ///< s; matched starts' offsets further from their median
                                     ///< on average: the same verdict. About the median, not the
                                     ///< first pairing: real segments set off up to ~0.5 s after
                                     ///< one another, each with a lag of its own
    double minConfidence = 0.25;     ///< an alignment by motion starts below this is refused: the
                                     ///< next best explains the starts (nearly) as well
    bool useSharedClock = true;      ///< nodes whose time stamps come from one clock are aligned by
                                     ///< them; motion starts only cross-check
    double clockCheckS = 0.5;        ///< s; motion starts further from the reference's than this by
                                     ///< the shared clock earn a warning
    std::int64_t correlationRefineSamples = 0; ///< without time stamps: search this far around
                                               ///< the median start offset for the best
                                               ///< correlation of |w| (0: keep the median)
    double minDriftSpanS = 60.0;       ///< s between first and last event to measure a clock rate
    double resampleAboveSamples = 0.5; ///< drift over the recording that triggers resampling
};

/// One node's calibrated recording as synchronization takes it.
struct SyncInput {
    int id = 0;
    BodyLocation location = BodyLocation::Waist;
    std::filesystem::path file;                ///< for messages
    CalibratedStream stream;                   ///< time in ns from the node's first sample
    std::optional<std::uint16_t> firstCounter; ///< 16-bit time stamp of the first sample, when
                                               ///< the node has one (SHIMMER SD logs)
    std::optional<std::int64_t> clockStartNs;  ///< time of the first sample on a clock every
                                               ///< node of the session shares (Consensys: Unix
                                               ///< time), ns; when every node has it, it aligns
};

/// A node on the common time base: every node has the same samples, at the same times.
struct SynchronizedNode {
    int id = 0;
    CalibratedStream stream; ///< zero error removed; time in ns from the first sample every
                             ///< node has (the first-started node's common_begin_sample)
    std::vector<std::uint8_t> bridged; ///< 1 where a dropped sample was interpolated
};

struct SynchronizedSession {
    SyncReport report;
    std::vector<SynchronizedNode> nodes; ///< in the input order, trimmed to the common range
};

/// Thesis 6.1: puts a session's nodes on one time base and removes their zero error.
/// Nodes stamped by one shared clock (every input has clockStartNs) are aligned by it, and
/// their motion starts only cross-check it (a warning when they disagree). Otherwise:
/// coarse: eq 6.1 motion starts (every start after a rest, not only the first). Fine: for nodes
/// with time stamps, the counter value of the first sample fixes the delay modulo one counter
/// wrap (100 samples at 50 Hz) and the motion starts choose the wrap by majority; without
/// time stamps the median offset of the matched motion starts gives the delay (the
/// correlation of |w| around them weighs its confidence). Then dropped
/// samples are bridged, a clock that runs fast or slow against the reference's is measured from
/// the motion starts' drift and resampled, and the zero error is subtracted.
class SessionSynchronizer {
public:
    using Progress = std::function<void(std::size_t done, std::size_t all)>;

    explicit SessionSynchronizer(SyncParams params = {}, double rateHz = 50.0)
        : params_(params)
        , rateHz_(rateHz)
    {
    }

    /// Throws SyncError naming the file of a node that never moves while others do (without a
    /// shared clock), whose motion matches the reference's at no alignment (another recording)
    /// or too ambiguously (confidence below minConfidence), or that shares no time with the
    /// others. A session in which no node moves is aligned by its time stamps (the counter
    /// wrap nearest the start) or first samples, with a warning: nothing in it can be misplaced.
    SynchronizedSession run(std::vector<SyncInput> inputs, const Progress& progress = {}) const;
    /// The session's nodes, calibrated.
    static std::vector<SyncInput> inputsOf(const Session& session);
    /// The same with the nodes' streams already calibrated (same order as session.nodes()),
    /// so that nothing is calibrated twice.
    static std::vector<SyncInput> inputsOf(const Session& session,
                                           std::vector<CalibratedStream> calibrated);

private:
    SyncParams params_;
    double rateHz_;
};

} // namespace inertialab
