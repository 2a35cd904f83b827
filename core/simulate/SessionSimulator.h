#pragma once

#include "core/io/CalibratedStream.h"
#include "core/io/RawStream.h"
#include "core/io/SegmentLengths.h"
#include "core/session/AdlProtocol.h"
#include "core/session/SessionManifest.h"
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/IdealSample.h"
#include "core/simulate/MotionSource.h"
#include "core/simulate/NodeClock.h"
#include "core/simulate/NodeErrorModel.h"
#include "core/simulate/NodeMount.h"
#include "core/simulate/PosturalSway.h"

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

struct SimulationOptions {
    int adl = 10; ///< thesis ADL 1..10 (ignored with a BVH file)
    /// Of ADLs 1-9 and of a BVH clip (the protocol's 5); ADL 10 is one sequence.
    int repetitions = AdlProtocol::kRepetitions;
    std::optional<std::filesystem::path> bvh; ///< drive the body with motion capture instead
    std::uint64_t seed = 1;
    std::string subjectId = "S01";
    SegmentLengths lengths; ///< Table 5.3 by default
    /// Where nodes are strapped, one a segment: the thesis's ten by default. Each node's id is
    /// its location's number (the thesis's sensor number for its ten).
    std::vector<BodyLocation> locations{kThesisBodyLocations.begin(), kThesisBodyLocations.end()};
    double rateHz = 50.0;
    NodeErrorParams errors;
    bool noiseless = false;            ///< ideal nodes: factory levels, no noise or bias
    double minStartGapS = 0.3;         ///< nodes start one after another (thesis 5.4) ...
    double maxStartGapS = 3.0;         ///< ... with a random gap in this range, s
    double clockPpmSigma = 0.0;        ///< per-node crystal error, ppm (0: exact clocks)
    double dropProbability = 0.0;      ///< per sample: chance a run of 1-5 samples is lost
    bool calibrationRecordings = true; ///< simulate each node's calibration and estimate it
    double backPitchDeg = 15.0;        ///< back node pitched against the spine (6.3.2)
    int nearFalls = 0; ///< stumbles with recovery added to the ADL (AdlLibrary::NearFalls)
    int falls = 0;     ///< falls (then getting up) added to the ADL
    bool sway = false; ///< postural sway while "still" (PosturalSway; procedural ADLs only)
    PosturalSwayParams swayParams;
    double onsetStaggerS = 0.0; ///< segments set off up to this far apart, s (procedural only)
    /// The person's tempo, drawn per session in [min, max]: voluntary movements take that many
    /// times the protocol's time (people differ by about a third either way).
    double tempoMin = 1.0;
    double tempoMax = 1.0;
    /// A short laboratory trial instead of the protocol's ADL (AdlLibrary::buildTrial): the
    /// activity starts `trialQuietS` after the last node.
    std::optional<TrialPlan> trial;
    double trialQuietS = 1.0;
    /// Node files as SHIMMER SD logs (raw counts, free-running counters), as a Shimmer
    /// Consensys export (physical units, every sample stamped by one clock, Unix ms) or as one
    /// APDM Opal file for the whole set (physical units, one clock, Unix us; ApdmWriter).
    enum class Format { ShimmerCsv, Consensys, Apdm } format = Format::ShimmerCsv;
    std::int64_t unixStartMs = 1'700'000'000'000; ///< Consensys: the clock at session time 0

    /// Sway, onset stagger and a tempo of their own: a subject who moves like people
    /// (docs/simulator.md).
    void makeRealistic()
    {
        sway = true;
        onsetStaggerS = 0.5;
        tempoMin = 0.7;
        tempoMax = 1.3;
    }
};

/// One simulated node: how it was strapped, clocked and how wrong it is, and what it logged.
struct SimulatedNode {
    int id = 0;
    BodyLocation location = BodyLocation::Waist;
    NodeMount mount;
    NodeClock clock;
    NodeErrorModel errors;
    std::vector<IdealSample> ideal;   ///< every sample, including dropped ones
    RawStream raw;                    ///< what the node wrote (dropped samples missing)
    std::vector<std::size_t> dropped; ///< indices into `ideal` that were not written
    Eigen::Vector3d gyroBiasAtStartRadS = Eigen::Vector3d::Zero(); ///< vs its calibration file
};

/// Writes simulated sessions (docs/simulator.md): real-format node files and calibrations, plus
/// ground_truth/ with segment orientations, joint positions and every node's true errors.
class SessionSimulator {
public:
    using Progress = std::function<void(const std::string&)>;

    explicit SessionSimulator(SimulationOptions options);

    using FrameCallback = std::function<void(double, const BodyPose&)>;

    /// Draws the ten nodes (Table 5.2): order and times they start, mounts, clocks, errors.
    std::vector<SimulatedNode> plan() const;
    /// Still time before the activity: until every node runs (at least 5 s), then the 5 s
    /// zero-error window (thesis 5.4).
    static double leadInS(const std::vector<SimulatedNode>& nodes);
    /// leadInS, or for a short trial `trialQuietS` after the last node starts.
    double leadIn(const std::vector<SimulatedNode>& nodes) const;
    /// The motion the options describe (procedural ADL or BVH clip), with the lead-in.
    std::unique_ptr<MotionSource> makeMotion(double leadInS) const;
    /// Records the motion with planned nodes until the motion ends: fills ideal, raw and
    /// dropped. Ground-truth frames go to onFrame at the sampling rate.
    void record(const MotionSource& motion, std::vector<SimulatedNode>& nodes,
                const FrameCallback& onFrame = {}) const;
    /// True motion start: the first sample whose true |gx| + |gy| + |gz| passes 8 deg/s (eq
    /// 6.1's default H1), counted like the file's samples (dropped ones excluded); -1 if never.
    static std::int64_t motionStartSample(const SimulatedNode& node);
    /// Writes a whole session folder; returns its duration in seconds.
    double write(const std::filesystem::path& folder, const Progress& progress = {}) const;

    /// Static recordings of one unit, streamed to disk with O(1) memory: the node lying z-up.
    static void writeStaticRecording(const std::filesystem::path& file, double seconds,
                                     NodeErrorModel errors, std::uint64_t seed,
                                     double rateHz = 50.0);

    const SimulationOptions& options() const { return options_; }

    /// The label Mobility Lab gives a sensor at `location` ("Left Upper Leg", "Lumbar").
    static std::string apdmLabel(BodyLocation location);

private:
    struct PhysicalRecording {
        CalibratedStream stream;
        std::vector<std::int64_t> unixNs; ///< the shared clock, per sample
    };
    /// A node's recording as Consensys or Mobility Lab exports it.
    PhysicalRecording physicalOf(const SimulatedNode& node) const;
    SimulationOptions options_;
};

} // namespace inertialab
