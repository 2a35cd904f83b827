#include "core/simulate/SessionSimulator.h"

#include "core/Error.h"
#include "core/calibration/CalibrationEstimator.h"
#include "core/io/ApdmWriter.h"
#include "core/io/AtomicFile.h"
#include "core/io/ConsensysWriter.h"
#include "core/io/ShimmerCsvWriter.h"
#include "core/simulate/AdlLibrary.h"
#include "core/simulate/BvhMotion.h"
#include "core/simulate/NodeOrientationMotion.h"
#include "core/simulate/VirtualNodeSampler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <numbers>
#include <numeric>

namespace inertialab {
namespace {

using nlohmann::json;

std::uint64_t streamSeed(std::uint64_t seed, std::uint64_t stream)
{
    // splitmix64: independent, reproducible generator seeds per purpose and node.
    std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

json quaternionJson(const Eigen::Quaterniond& q)
{
    return {q.w(), q.x(), q.y(), q.z()};
}

/// Buffered CSV text output for the ground-truth tables.
class CsvOut {
public:
    explicit CsvOut(const std::filesystem::path& file)
        : file_(file)
        , out_(file, std::ios::binary)
    {
        if (!out_) {
            throw Error("cannot create the file.", file);
        }
    }
    std::ofstream& stream() { return out_; }
    void close()
    {
        out_.close();
        if (!out_) {
            throw Error("cannot write the file.", file_);
        }
    }

private:
    std::filesystem::path file_;
    std::ofstream out_;
};

} // namespace

SessionSimulator::SessionSimulator(SimulationOptions options)
    : options_(std::move(options))
{
}

std::vector<SimulatedNode> SessionSimulator::plan() const
{
    std::mt19937_64 rng(streamSeed(options_.seed, 0));
    const BodyModel model(options_.lengths);
    std::vector<SimulatedNode> nodes;
    for (BodyLocation location : options_.locations) {
        SimulatedNode n;
        n.id = static_cast<int>(location);
        n.location = location;
        n.mount = NodeMount::strap(location, model, rng, options_.backPitchDeg);
        n.errors = options_.noiseless ? NodeErrorModel::ideal()
                                      : NodeErrorModel::draw(options_.errors, rng);
        nodes.push_back(std::move(n));
    }
    // Switched on one after another over Bluetooth, in an order of the operator's choosing.
    std::vector<std::size_t> order(nodes.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    std::uniform_real_distribution<double> gap(options_.minStartGapS, options_.maxStartGapS);
    std::uniform_real_distribution<double> reset(0.5, 1.5);
    std::normal_distribution<double> ppm(0.0, 1.0);
    const double resetS = -reset(rng);
    double start = 0.0;
    for (std::size_t i = 0; i < order.size(); ++i) {
        SimulatedNode& n = nodes[order[i]];
        if (i > 0) {
            start += gap(rng);
        }
        n.clock.resetS = resetS;
        n.clock.startS = start;
        n.clock.rateHz = options_.rateHz;
        n.clock.ppm = options_.clockPpmSigma * ppm(rng);
    }
    return nodes;
}

std::int64_t SessionSimulator::motionStartSample(const SimulatedNode& n)
{
    constexpr double kMotionStartDegS = 8.0; // eq 6.1's default H1
    std::size_t dropped = 0;
    for (std::size_t k = 0; k < n.ideal.size(); ++k) {
        if (std::binary_search(n.dropped.begin(), n.dropped.end(), k)) {
            ++dropped;
            continue;
        }
        if (n.ideal[k].angularRate.cwiseAbs().sum() * 180.0 / std::numbers::pi > kMotionStartDegS) {
            return static_cast<std::int64_t>(k - dropped);
        }
    }
    return -1;
}

double SessionSimulator::leadInS(const std::vector<SimulatedNode>& nodes)
{
    double lastStart = 0.0;
    for (const SimulatedNode& n : nodes) {
        lastStart = std::max(lastStart, n.clock.startS);
    }
    return std::max(5.0, lastStart + 1.0) + 5.0;
}

double SessionSimulator::leadIn(const std::vector<SimulatedNode>& nodes) const
{
    if (!options_.trial) {
        return leadInS(nodes);
    }
    double lastStart = 0.0;
    for (const SimulatedNode& n : nodes) {
        lastStart = std::max(lastStart, n.clock.startS);
    }
    return lastStart + options_.trialQuietS;
}

std::unique_ptr<MotionSource> SessionSimulator::makeMotion(double leadInS) const
{
    const BodyModel model(options_.lengths);
    if (options_.bvh) {
        return std::make_unique<BvhMotion>(
            BvhMotion::load(*options_.bvh, model, leadInS, options_.repetitions));
    }
    ManifestProtocol protocol;
    protocol.repetitions = options_.repetitions;
    std::unique_ptr<ProceduralMotion> motion;
    std::mt19937_64 rng(streamSeed(options_.seed, 10));
    const Tempo tempo{
        options_.tempoMax > options_.tempoMin
            ? std::uniform_real_distribution<double>(options_.tempoMin, options_.tempoMax)(rng)
            : options_.tempoMin};
    if (options_.trial) {
        TrialPlan plan = *options_.trial;
        plan.seed = streamSeed(options_.seed, 9);
        motion =
            std::make_unique<ProceduralMotion>(AdlLibrary::buildTrial(plan, model, leadInS, tempo));
    } else {
        motion = std::make_unique<ProceduralMotion>(AdlLibrary::build(
            options_.adl, model, leadInS, protocol,
            {options_.nearFalls, options_.seed * 7919 + 17, options_.falls}, tempo));
    }
    if (options_.sway) {
        motion->setSway(PosturalSway(options_.swayParams, streamSeed(options_.seed, 7)));
    }
    motion->setOnsetStagger(options_.onsetStaggerS, streamSeed(options_.seed, 8));
    return motion;
}

void SessionSimulator::record(const MotionSource& motion, std::vector<SimulatedNode>& nodes,
                              const FrameCallback& onFrame) const
{
    const BodyModel model(options_.lengths);
    std::vector<VirtualNodeSampler::Node> specs;
    for (const SimulatedNode& n : nodes) {
        const double span = motion.duration() - n.clock.startS;
        const auto samples =
            static_cast<std::size_t>(std::max(0.0, std::floor(span * options_.rateHz)));
        specs.push_back({n.mount, n.clock, samples});
    }
    auto ideal = VirtualNodeSampler(motion, model).sample(specs, options_.rateHz, onFrame);
    const double dt = 1.0 / options_.rateHz;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        SimulatedNode& n = nodes[i];
        n.ideal = std::move(ideal[i]);
        std::mt19937_64 rng(streamSeed(options_.seed, 100 + static_cast<std::uint64_t>(n.id)));
        std::uniform_real_distribution<double> chance(0.0, 1.0);
        std::uniform_int_distribution<int> runLength(1, 5);
        n.raw = {};
        n.dropped.clear();
        n.raw.counter.reserve(n.ideal.size());
        n.raw.adc.reserve(n.ideal.size());
        int dropping = 0;
        for (std::size_t k = 0; k < n.ideal.size(); ++k) {
            const AdcSample counts = n.errors.measure(n.ideal[k], dt, rng);
            // Never drop the first or last sample: a file always starts and ends with data.
            if (dropping == 0 && options_.dropProbability > 0.0 && k > 0 &&
                k + 6 < n.ideal.size() && chance(rng) < options_.dropProbability) {
                dropping = runLength(rng);
            }
            if (dropping > 0) {
                --dropping;
                n.dropped.push_back(k);
                continue;
            }
            n.raw.counter.push_back(n.clock.counterAt(k));
            n.raw.adc.push_back(counts);
        }
    }
}

void SessionSimulator::writeStaticRecording(const std::filesystem::path& file, double seconds,
                                            NodeErrorModel errors, std::uint64_t seed,
                                            double rateHz)
{
    std::mt19937_64 rng(streamSeed(seed, 7));
    errors.powerOn(rng);
    NodeClock clock;
    clock.rateHz = rateHz;
    IdealSample still;
    still.specificForce = Eigen::Vector3d(0.0, 0.0, VirtualNodeSampler::kGravity);
    ShimmerCsvWriter writer(file);
    const auto samples = static_cast<std::size_t>(std::floor(seconds * rateHz));
    for (std::size_t k = 0; k < samples; ++k) {
        writer.append(clock.counterAt(k), errors.measure(still, 1.0 / rateHz, rng));
    }
    writer.close();
}

SessionSimulator::PhysicalRecording SessionSimulator::physicalOf(const SimulatedNode& n) const
{
    // What Consensys and Mobility Lab export: the counts in physical units through the unit's
    // own calibration (its true levels), every sample stamped by the one clock the nodes share.
    const NodeErrorModel& e = n.errors;
    PhysicalRecording out;
    CalibratedStream& s = out.stream;
    s.reserve(n.raw.size());
    out.unixNs.reserve(n.raw.size());
    std::size_t dropped = 0;
    for (std::size_t k = 0; k < n.ideal.size(); ++k) {
        if (dropped < n.dropped.size() && n.dropped[dropped] == k) {
            ++dropped;
            continue;
        }
        const AdcSample& c = n.raw.adc[k - dropped];
        Eigen::Vector3d acc;
        Eigen::Vector3d gyr;
        for (int a = 0; a < 3; ++a) {
            const auto i = static_cast<std::size_t>(a);
            acc[a] = (c[i] - e.accelZero[i]) * e.accelGPerCount[i] * kStandardGravity;
            gyr[a] = (c[3 + i] - e.gyroZero[i]) / e.gyroCountsPerDegS[i] * std::numbers::pi / 180.0;
        }
        const double t = n.clock.timeOf(k);
        s.time.push_back(static_cast<TimeNs>(std::llround((t - n.clock.timeOf(0)) * 1e9)));
        s.acc.push_back(acc);
        s.gyr.push_back(gyr);
        out.unixNs.push_back(options_.unixStartMs * 1'000'000 + std::llround(t * 1e9));
    }
    return out;
}

std::string SessionSimulator::apdmLabel(BodyLocation location)
{
    switch (location) {
    case BodyLocation::RightThigh: return "Right Upper Leg";
    case BodyLocation::LeftThigh: return "Left Upper Leg";
    case BodyLocation::RightCalf: return "Right Lower Leg";
    case BodyLocation::LeftCalf: return "Left Lower Leg";
    case BodyLocation::RightLowerArm: return "Right Forearm";
    case BodyLocation::LeftLowerArm: return "Left Forearm";
    case BodyLocation::Pelvis: return "Lumbar";
    case BodyLocation::Back: return "Upper Back";
    default: break;
    }
    std::string label = toLabel(location); // "right foot" -> "Right Foot"
    for (std::size_t i = 0; i < label.size(); ++i) {
        if (i == 0 || label[i - 1] == ' ') {
            label[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(label[i])));
        }
    }
    return label;
}

double SessionSimulator::write(const std::filesystem::path& folder, const Progress& progress) const
{
    auto say = [&](const std::string& what) {
        if (progress) {
            progress(what);
        }
    };
    std::filesystem::create_directories(folder / "nodes");
    std::filesystem::create_directories(folder / "ground_truth");
    const BodyModel model(options_.lengths);
    std::vector<SimulatedNode> nodes = plan();

    // Calibration: each unit on the table in six poses, as in thesis 5.1, then our estimator.
    std::vector<NodeCalibration> calibrations(nodes.size(), NodeCalibration::factory());
    // Consensys and APDM export physical units: no calibration of ours.
    const bool consensys = options_.format != SimulationOptions::Format::ShimmerCsv;
    const bool apdm = options_.format == SimulationOptions::Format::Apdm;
    if (options_.calibrationRecordings && !consensys) {
        std::filesystem::create_directories(folder / "calibration");
        const NodeOrientationMotion table = NodeOrientationMotion::sixPoses();
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            say("calibrating node " + std::to_string(nodes[i].id));
            SimulatedNode calib = nodes[i];
            calib.mount = NodeMount{};
            calib.clock = NodeClock{};
            calib.clock.rateHz = options_.rateHz;
            std::mt19937_64 rng(
                streamSeed(options_.seed, 200 + static_cast<std::uint64_t>(calib.id)));
            calib.errors.powerOn(rng);
            std::vector<SimulatedNode> one{calib};
            SimulationOptions calOptions = options_;
            calOptions.dropProbability = 0.0;
            SessionSimulator(calOptions).record(table, one);
            const std::string stem = "calibration/node" + std::to_string(calib.id);
            ShimmerCsvWriter::write(one[0].raw, folder / (stem + "-recording.csv"));
            CalibrationResult result =
                CalibrationEstimator(options_.rateHz).estimate(one[0].raw, stem + "-recording.csv");
            calibrations[i] = result.calibration;
            calibrations[i].save(folder / (stem + ".json"));
        }
    }

    // The session's power-on: a new turn-on bias per unit.
    for (SimulatedNode& n : nodes) {
        std::mt19937_64 rng(streamSeed(options_.seed, 300 + static_cast<std::uint64_t>(n.id)));
        n.errors.powerOn(rng);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        const NodeErrorModel& e = nodes[i].errors;
        const NodeCalibration& c = calibrations[i];
        const Eigen::Vector3d turnOn = e.gyroBiasRadS() * 180.0 / std::numbers::pi;
        Eigen::Vector3d biasDegS = turnOn; // Consensys calibrates with the unit's true levels
        for (int a = 0; a < 3 && !consensys; ++a) {
            // What the node reads at rest, through its calibration file (eq 5.2).
            const double restCounts = e.gyroZero[a] + turnOn[a] * e.gyroCountsPerDegS[a];
            biasDegS[a] = (restCounts - c.gyroZero[a]) / c.gyroCountsPerDegS[a];
        }
        nodes[i].gyroBiasAtStartRadS = biasDegS * std::numbers::pi / 180.0;
    }

    const double leadIn = this->leadIn(nodes);
    const std::unique_ptr<MotionSource> motion = makeMotion(leadIn);
    say("simulating " + motion->description());

    CsvOut segments(folder / "ground_truth" / "segments.csv");
    CsvOut points(folder / "ground_truth" / "joints.csv");
    segments.stream() << "frame,time_ns";
    for (Segment s : kAllSegments) {
        for (const char* c : {"qw", "qx", "qy", "qz"}) {
            segments.stream() << ',' << toKey(s) << '_' << c;
        }
    }
    segments.stream() << '\n';
    points.stream() << "frame,time_ns";
    for (const BodyPoint& p : model.points()) {
        for (const char* c : {"x", "y", "z"}) {
            points.stream() << ',' << p.key << '_' << c;
        }
    }
    points.stream() << '\n';
    std::size_t frame = 0;
    char number[32];
    auto put = [&](std::ofstream& out, double v) {
        std::snprintf(number, sizeof number, ",%.9g", v);
        out << number;
    };
    record(*motion, nodes, [&](double t, const BodyPose& pose) {
        const auto timeNs = static_cast<long long>(std::llround(t * 1e9));
        segments.stream() << frame << ',' << timeNs;
        for (Segment s : kAllSegments) {
            Eigen::Quaterniond q = pose[s].normalized();
            if (q.w() < 0.0) {
                q.coeffs() = -q.coeffs(); // one sign convention: w >= 0
            }
            put(segments.stream(), q.w());
            put(segments.stream(), q.x());
            put(segments.stream(), q.y());
            put(segments.stream(), q.z());
        }
        segments.stream() << '\n';
        const auto joints = model.jointPositions(pose);
        points.stream() << frame << ',' << timeNs;
        for (const BodyPoint& p : model.points()) {
            const Eigen::Vector3d x = model.pointPosition(pose, joints, p.segment, p.local);
            put(points.stream(), x.x());
            put(points.stream(), x.y());
            put(points.stream(), x.z());
        }
        points.stream() << '\n';
        ++frame;
    });
    segments.close();
    points.close();

    say("writing node files");
    SessionManifest manifest;
    manifest.subjectId = options_.subjectId;
    manifest.segmentLengths = options_.lengths;
    manifest.samplingRateHz = options_.rateHz;
    if (!options_.bvh) {
        manifest.protocol.adl = options_.adl;
    }
    manifest.protocol.description =
        motion->description() + " (simulated, seed " + std::to_string(options_.seed) + ")";
    manifest.protocol.nodeStartStillS =
        options_.trial ? leadIn - options_.trialQuietS : leadIn - 5.0;
    manifest.protocol.zeroErrorStillS = options_.trial ? options_.trialQuietS : 5.0;
    manifest.protocol.repetitions =
        options_.adl == 10 || options_.bvh || options_.trial ? 1 : options_.repetitions;
    if (options_.trial) {
        manifest.protocol.adl.reset();
    }

    double firstStart = 1e9;
    std::int64_t firstSlot = std::numeric_limits<std::int64_t>::max();
    for (const SimulatedNode& n : nodes) {
        firstStart = std::min(firstStart, n.clock.timeOf(0));
        firstSlot = std::min(firstSlot, n.clock.firstSlot());
    }
    json truthNodes = json::array();
    std::vector<ApdmSensor> opals; // APDM: one file for the set, written after the loop
    for (const SimulatedNode& n : nodes) {
        const std::string data =
            apdm ? std::string("nodes/opals.h5") : "nodes/node" + std::to_string(n.id) + ".csv";
        if (apdm) {
            PhysicalRecording r = physicalOf(n);
            opals.push_back({"XI-" + std::to_string(100000 + n.id), apdmLabel(n.location),
                             options_.rateHz, std::move(r.stream),
                             r.unixNs.empty() ? 0 : r.unixNs.front()});
        } else if (consensys) {
            const PhysicalRecording r = physicalOf(n);
            ConsensysWriter::write(r.stream, r.unixNs, "Shimmer_" + std::to_string(1000 + n.id),
                                   folder / data);
        } else {
            ShimmerCsvWriter::write(n.raw, folder / data);
        }
        ManifestNode entry;
        entry.id = n.id;
        entry.serial = "SIM-" + std::to_string(options_.seed) + "-" + std::to_string(n.id);
        entry.location = n.location;
        entry.dataFile = data;
        if (apdm) {
            entry.sensor = opals.back().id;
        }
        if (options_.calibrationRecordings && !consensys) {
            entry.calibrationFile = "calibration/node" + std::to_string(n.id) + ".json";
        }
        manifest.nodes.push_back(entry);

        json drops = json::array();
        for (std::size_t k : n.dropped) {
            drops.push_back(k);
        }
        const double delayS = n.clock.timeOf(0) - firstStart;
        truthNodes.push_back(
            {{"id", n.id},
             {"location", std::string(toKey(n.location))},
             {"segment", std::string(toKey(n.mount.segment))},
             {"serial", entry.serial},
             {"start_time_s", n.clock.timeOf(0)},
             {"start_delay_s", delayS},
             // Whole sampling slots: with exact clocks, sample k of this node and sample
             // k + delay of the first node were taken at the same instant, same counter value.
             {"start_delay_samples", n.clock.firstSlot() - firstSlot},
             {"first_counter", n.clock.counterAt(0)},
             {"clock_ppm", n.clock.ppm},
             {"motion_start_sample", SessionSimulator::motionStartSample(n)},
             {"samples_simulated", n.ideal.size()},
             {"samples_written", n.raw.size()},
             {"dropped_samples", drops},
             {"mount_rotation_wxyz", quaternionJson(n.mount.rotation)},
             {"mount_point_m", {n.mount.point.x(), n.mount.point.y(), n.mount.point.z()}},
             {"gyro_bias_rad_s",
              {n.gyroBiasAtStartRadS.x(), n.gyroBiasAtStartRadS.y(), n.gyroBiasAtStartRadS.z()}},
             {"errors", n.errors.toJson()}});
    }
    if (apdm) {
        ApdmWriter::write(opals, folder / "nodes/opals.h5");
    }
    AtomicFile::write(folder / "session.json", manifest.toJson().dump(2) + "\n");

    json phases = json::array();
    for (const MotionPhase& p : motion->phases()) {
        phases.push_back({{"label", p.label}, {"begin_s", p.begin}, {"end_s", p.end}});
    }
    json segmentKeys = json::array();
    for (Segment s : kAllSegments) {
        segmentKeys.push_back(std::string(toKey(s)));
    }
    json pointKeys = json::array();
    for (const BodyPoint& p : model.points()) {
        pointKeys.push_back(p.key);
    }
    const json truth = {{"schema_version", 1},
                        {"generator", "inertialab-cli simulate"},
                        {"seed", options_.seed},
                        {"motion", motion->description()},
                        {"adl", options_.bvh ? json(nullptr) : json(options_.adl)},
                        {"duration_s", motion->duration()},
                        {"lead_in_s", leadIn},
                        {"rate_hz", options_.rateHz},
                        {"frames", frame},
                        {"frame_files", {{"segments", "segments.csv"}, {"joints", "joints.csv"}}},
                        {"earth_frame", "x forward at the start, y left, z up; gravity along -z"},
                        {"counter_reset_s", nodes.front().clock.resetS},
                        {"segments", segmentKeys},
                        {"points", pointKeys},
                        {"phases", phases},
                        {"nodes", truthNodes}};
    AtomicFile::write(folder / "ground_truth" / "truth.json", truth.dump(2) + "\n");
    return motion->duration();
}

} // namespace inertialab
