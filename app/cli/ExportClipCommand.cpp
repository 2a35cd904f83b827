// inertialab-cli export-clip: annotated clips of a session (docs/clips.md).
#include "app/cli/Commands.h"
#include "core/Error.h"
#include "core/annotate/AnnotationFile.h"
#include "core/body/MountingSettings.h"
#include "core/body/SessionPose.h"
#include "core/session/Session.h"
#include "core/sync/SessionSynchronizer.h"
#include "widgets/lab/ClipExporter.h"

#include <charconv>
#include <chrono>
#include <csignal>
#include <iostream>
#include <nlohmann/json.hpp>

namespace inertialab::cli {
namespace {

/// Set by SIGTERM or SIGINT (the workbench's Cancel, Ctrl+C): the clip being written stops
/// and leaves nothing behind.
volatile std::sig_atomic_t stopRequested = 0;

extern "C" void requestStop(int /*signal*/)
{
    stopRequested = 1;
}

struct Clip {
    ClipRequest request;
    std::filesystem::path file;
};

/// "12.5" as ns; throws naming what was expected.
TimeNs secondsOf(const std::string& text, const std::string& range)
{
    double s = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), s);
    if (ec != std::errc() || end != text.data() + text.size()) {
        throw Error("--range takes A:B in seconds (e.g. 12.5:20), not \"" + range + "\".");
    }
    return static_cast<TimeNs>(std::llround(s * 1e9));
}

/// An instant gets a second on either side, within the recording.
TimeRange shown(const Annotation& a, TimeNs recordingEnd)
{
    if (!a.isInstant()) {
        return a.range();
    }
    return {std::max<TimeNs>(0, a.begin - kNanosPerSecond),
            std::min(recordingEnd, a.end + kNanosPerSecond)};
}

/// A file name from an annotation: its id and label, letters, digits and '-' only.
std::string fileNameOf(const Annotation& a)
{
    std::string name = a.id + "-" + a.label;
    for (char& c : name) {
        const auto u = static_cast<unsigned char>(c);
        if (!std::isalnum(u) && c != '-') {
            c = '_';
        }
    }
    return name + ".mp4";
}

} // namespace

int runExportClip(const ExportClipOptions& options)
{
    const Session session = Session::open(options.session);
    const SynchronizedSession synced = SessionSynchronizer({}, session.manifest().samplingRateHz)
                                           .run(SessionSynchronizer::inputsOf(session));
    SessionPoseOptions poseOptions;
    poseOptions.estimator = options.estimator;
    poseOptions.corrections =
        MountingSettings::load(MountingSettings::pathIn(session.folder())).corrections;
    const SessionPose pose = SessionPose::run(synced, session.manifest(), poseOptions);
    const TimeNs recordingEnd =
        static_cast<TimeNs>(pose.pose.size() > 0 ? pose.pose.size() - 1 : 0) *
        static_cast<TimeNs>(std::llround(1e9 / pose.pose.rateHz));

    ClipRequest base;
    base.width = options.width;
    base.height = options.height;
    base.framesPerSecond = options.framesPerSecond;
    base.arrangement = ClipLayout::parse(options.layout);
    base.views = options.views;

    std::vector<Clip> clips;
    if (!options.range.empty()) {
        const auto colon = options.range.find(':');
        if (colon == std::string::npos) {
            throw Error("--range takes A:B in seconds (e.g. 12.5:20), not \"" + options.range +
                        "\".");
        }
        Clip c{base, options.output};
        c.request.range = {secondsOf(options.range.substr(0, colon), options.range),
                           secondsOf(options.range.substr(colon + 1), options.range)};
        if (c.request.range.end <= c.request.range.begin) {
            throw Error("--range " + options.range + " ends before it begins.");
        }
        c.request.label = "range " + options.range + " s";
        clips.push_back(std::move(c));
    } else {
        const std::filesystem::path file = AnnotationFile::pathIn(session.folder());
        const AnnotationSet set = AnnotationFile::load(file);
        if (!options.annotation.empty()) {
            const Annotation* a = set.find(options.annotation);
            if (a == nullptr) {
                throw Error("there is no annotation " + options.annotation + " in " +
                            file.string() + ".");
            }
            Clip c{base, options.output};
            c.request.range = shown(*a, recordingEnd);
            c.request.label = a->label + " (" + a->tier + ")";
            clips.push_back(std::move(c));
        } else {
            std::filesystem::create_directories(options.output);
            for (const Annotation& a : set.annotations()) {
                if (a.tier != options.tier) {
                    continue;
                }
                Clip c{base, options.output / fileNameOf(a)};
                c.request.range = shown(a, recordingEnd);
                c.request.label = a.label + " (" + a.tier + ")";
                clips.push_back(std::move(c));
            }
            if (clips.empty()) {
                throw Error("the tier \"" + options.tier + "\" has no annotations in " +
                            file.string() + ".");
            }
        }
    }

    std::signal(SIGTERM, requestStop);
    std::signal(SIGINT, requestStop);
    const ClipExporter exporter(session, synced, pose);
    std::size_t total = 0;
    for (const Clip& c : clips) {
        total += ClipExporter::frameCount(c.request.range, c.request.framesPerSecond);
    }
    std::size_t before = 0;
    nlohmann::json written = nlohmann::json::array();
    for (const Clip& c : clips) {
        const auto start = std::chrono::steady_clock::now();
        ClipExporter::Timing timing;
        const bool complete = exporter.write(
            c.request, c.file,
            [&](std::size_t done, std::size_t) {
                if (options.progress) {
                    std::cout << "progress " << before + done << ' ' << total << std::endl;
                }
                return stopRequested == 0;
            },
            &timing);
        if (!complete) {
            std::cerr << "export-clip: stopped; " << c.file.generic_string()
                      << " was not written.\n";
            return 130;
        }
        const double took =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const std::size_t frames =
            ClipExporter::frameCount(c.request.range, c.request.framesPerSecond);
        before += frames;
        const double seconds = toSeconds(c.request.range.duration());
        written.push_back({{"file", c.file.generic_string()},
                           {"begin_s", toSeconds(c.request.range.begin)},
                           {"end_s", toSeconds(c.request.range.end)},
                           {"frames", frames},
                           {"export_s", took},
                           {"x_real_time", took > 0 ? seconds / took : 0.0},
                           {"render_s", timing.renderS},
                           {"decode_wait_s", timing.decodeWaitS},
                           {"encode_wait_s", timing.encodeWaitS}});
        if (!options.json) {
            std::cout << "Wrote " << c.file.generic_string() << ": " << frames << " frames, "
                      << seconds << " s, in " << took << " s (" << (took > 0 ? seconds / took : 0.0)
                      << "x real time)" << '\n';
        }
    }
    if (options.json) {
        std::cout << nlohmann::json{{"session", session.folder().generic_string()},
                                    {"clips", written}}
                         .dump(2)
                  << '\n';
    }
    return 0;
}

} // namespace inertialab::cli
