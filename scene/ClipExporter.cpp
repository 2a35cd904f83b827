#include "scene/ClipExporter.h"

#include "core/Error.h"
#include "core/body/NodePlacement.h"
#include "core/video/VideoClock.h"
#include "core/video/VideoReader.h"
#include "core/video/VideoWriter.h"

#include "scene/ClipRenderer.h"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <future>
#include <memory>

namespace inertialab {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

struct OpenVideo {
    ManifestVideo video;
    std::unique_ptr<VideoReader> reader;
};

/// The size a picture gets in `pane`, keeping its aspect (letterboxed), even sides.
std::pair<int, int> fittedSize(const PixelRect& pane, int width, int height)
{
    const double scale = std::min(static_cast<double>(pane.width) / std::max(1, width),
                                  static_cast<double>(pane.height) / std::max(1, height));
    return {std::max(2, static_cast<int>(width * scale) & ~1),
            std::max(2, static_cast<int>(height * scale) & ~1)};
}

/// `picture` (already fitted) centred in `pane` of `frame`, on even pixels (4:2:0).
void blit(YuvFrame& frame, const PixelRect& pane, const YuvFrame& picture)
{
    frame.paste(picture, pane.x + (pane.width - picture.width) / 2,
                pane.y + (pane.height - picture.height) / 2);
}

/// The node the plot strip shows: the trunk's (back or sternum), else the pelvis's, else the
/// first.
std::size_t plottedNode(const Session& session)
{
    const auto& nodes = session.nodes();
    for (Segment wanted : {Segment::Trunk, Segment::Pelvis}) {
        for (std::size_t i = 0; i < nodes.size(); ++i) {
            if (NodePlacement::segmentOf(nodes[i].entry.location) == wanted) {
                return i;
            }
        }
    }
    return 0;
}

} // namespace

/// What the last clip opened, for the next of the same kind.
struct ClipExporter::Kept {
    int width = 0;
    int height = 0;
    ClipLayout::Arrangement arrangement = ClipLayout::Arrangement::Grid;
    std::vector<std::string> views;
    const std::atomic<bool>* abort = nullptr;
    std::vector<OpenVideo> videos; ///< a reader is null until it opened
    std::unique_ptr<ClipRenderer> renderer;
};

ClipExporter::ClipExporter(const Session& session, const SynchronizedSession& synced,
                           const SessionPose& pose, std::vector<ManifestVideo> videos)
    : session_(session)
    , synced_(synced)
    , pose_(pose)
    , videos_(std::move(videos))
{
}

ClipExporter::~ClipExporter() = default;

TimeRange ClipExporter::recordingOf(const SynchronizedSession& synced)
{
    if (synced.nodes.empty() || synced.nodes.front().stream.time.empty()) {
        return {};
    }
    const std::vector<TimeNs>& time = synced.nodes.front().stream.time;
    return {time.front(), time.back()};
}

void ClipExporter::check(const ClipRequest& request, TimeRange recording)
{
    if (request.framesPerSecond < 1 || request.framesPerSecond > 120) {
        throw Error("a clip has 1 to 120 frames per second, not " +
                    std::to_string(request.framesPerSecond) + ".");
    }
    if (request.range.begin < recording.begin || request.range.end > recording.end) {
        throw Error("the clip " + formatTime(request.range.begin) + " - " +
                    formatTime(request.range.end) + " is not within the recording (" +
                    formatTime(recording.begin) + " - " + formatTime(recording.end) + ").");
    }
    if (frameCount(request.range, request.framesPerSecond) < 1) {
        throw Error("the clip " + formatTime(request.range.begin) + " - " +
                    formatTime(request.range.end) + " is shorter than one frame.");
    }
}

std::size_t ClipExporter::frameCount(TimeRange range, int framesPerSecond)
{
    return static_cast<std::size_t>(
        std::llround(toSeconds(range.duration()) * static_cast<double>(framesPerSecond)));
}

bool ClipExporter::write(const ClipRequest& request, const std::filesystem::path& file,
                         const Progress& progress, Timing* timing)
{
    Timing spent;
    using Clock = std::chrono::steady_clock;
    auto since = [](Clock::time_point t) {
        return std::chrono::duration<double>(Clock::now() - t).count();
    };
    const Clock::time_point started = Clock::now();
    const PoseTrack& track = pose_.pose;
    if (track.size() == 0) {
        throw Error("the session has no body to show (no pose was computed).");
    }
    check(request, recordingOf(synced_));
    const std::size_t frames = frameCount(request.range, request.framesPerSecond);

    std::vector<ManifestVideo> shown;
    for (const ManifestVideo& v : videos_) {
        if (request.views.empty() ||
            std::find(request.views.begin(), request.views.end(), v.view) != request.views.end()) {
            shown.push_back(v);
        }
    }
    for (const std::string& view : request.views) {
        if (std::none_of(shown.begin(), shown.end(),
                         [&](const ManifestVideo& v) { return v.view == view; })) {
            throw Error("the session has no \"" + view + "\" video.");
        }
    }
    const ClipLayout layout = ClipLayout::make(request.width, request.height,
                                               static_cast<int>(shown.size()), request.arrangement);

    // The videos and the renderer of the last clip serve this one when it has the same size,
    // layout and cameras (a tier's clips): opening them is most of a short clip's first second.
    const bool reuse = kept_ && kept_->width == request.width && kept_->height == request.height &&
                       kept_->arrangement == request.arrangement && kept_->views == request.views &&
                       kept_->abort == request.abort;
    if (!reuse) {
        kept_.reset();
        auto fresh = std::make_unique<Kept>();
        fresh->width = request.width;
        fresh->height = request.height;
        fresh->arrangement = request.arrangement;
        fresh->views = request.views;
        fresh->abort = request.abort;
        for (const ManifestVideo& v : shown) {
            fresh->videos.push_back({v, nullptr});
        }
        kept_ = std::move(fresh);
    }
    std::vector<OpenVideo>& videos = kept_->videos;
    for (std::size_t v = 0; v < videos.size(); ++v) {
        videos[v].video.offset = shown[v].offset; // video-sync.json may have changed
    }
    const TimeNs origin = synced_.report.commonBeginTime();
    // Exact to the ns: frame k shows k / fps seconds after the begin.
    auto timeOf = [&](std::size_t k) {
        return request.range.begin +
               static_cast<TimeNs>(k) * kNanosPerSecond / request.framesPerSecond;
    };
    // Three stages on their own threads: the videos of frame k decode and frame k-1 encodes
    // while frame k renders (VTK stays on this thread, which owns its GL context). Each reader
    // and the writer are used by one thread at a time. The futures are declared after the
    // readers and the writer, so on a return or a throw they wait for their tasks first.
    using Pictures = std::vector<std::shared_ptr<const YuvFrame>>;
    std::vector<std::string> damaged(videos.size()); ///< the first problem per video
    auto decodeAt = [&](std::size_t k) {
        Pictures out(videos.size());
        for (std::size_t v = 0; v < videos.size(); ++v) {
            OpenVideo& o = videos[v];
            if (const auto at =
                    o.reader->frameAt(VideoClock{o.video.offset}.videoTime(timeOf(k) + origin))) {
                try {
                    out[v] = o.reader->frameYuv(*at);
                } catch (const VideoError& e) {
                    if (damaged[v].empty()) { // the pane stays dark; said once
                        damaged[v] = e.what();
                    }
                }
            }
        }
        return out;
    };
    // The videos open (each reads its whole index) and the first frame decodes while the
    // renderer is made here.
    std::future<Pictures> decoded = std::async(std::launch::async, [&] {
        for (std::size_t v = 0; v < videos.size(); ++v) {
            OpenVideo& o = videos[v];
            if (!o.reader) {
                VideoReader::Options readerOptions;
                readerOptions.abort = request.abort;
                o.reader =
                    std::make_unique<VideoReader>(session_.resolve(o.video.file), readerOptions);
                const VideoInfo& info = o.reader->info();
                const auto [w, h] = fittedSize(layout.videos[v], info.width, info.height);
                o.reader->setOutputSize(w, h); // decoded straight to the pane's size
            }
        }
        return decodeAt(0);
    });
    if (!kept_->renderer) {
        std::vector<BodyLocation> locations;
        for (const SessionNode& n : session_.nodes()) {
            locations.push_back(n.entry.location);
        }
        const BodyModel model(session_.manifest().segmentLengths);
        std::array<bool, kSegmentCount> tracked{};
        for (Segment s : kAllSegments) {
            tracked[index(s)] = track.tracked(s);
        }
        kept_->renderer = std::make_unique<ClipRenderer>(
            model, tracked, BodyAvatar::boxesFor(locations, model, pose_.mounts), layout,
            request.width, request.height);
    }
    ClipRenderer& renderer = *kept_->renderer;

    // The plot strip: the trunk node's angular velocity over the clip, deg/s.
    const std::size_t node = plottedNode(session_);
    const CalibratedStream& stream = synced_.nodes.at(node).stream;
    std::vector<ClipRenderer::Series> series(3);
    const std::array<Rgb, 3> axisColors = {Rgb{230, 80, 70}, Rgb{90, 190, 90}, Rgb{80, 140, 230}};
    double low = -1.0;
    double high = 1.0;
    for (std::size_t i = 0; i < stream.time.size(); ++i) {
        if (stream.time[i] < request.range.begin || stream.time[i] > request.range.end) {
            continue;
        }
        for (int a = 0; a < 3; ++a) {
            const double v = stream.gyr[i][a] * kRadToDeg;
            series[static_cast<std::size_t>(a)].values.push_back(v);
            low = std::min(low, v);
            high = std::max(high, v);
        }
    }
    for (int a = 0; a < 3; ++a) {
        series[static_cast<std::size_t>(a)].color = axisColors[static_cast<std::size_t>(a)];
    }
    const std::string subject = session_.manifest().subjectId;
    std::optional<std::pair<double, double>> marked;
    if (request.marked) {
        const auto at = [&](TimeNs t) {
            return static_cast<double>(t - request.range.begin) /
                   static_cast<double>(request.range.duration());
        };
        marked = std::pair{at(request.marked->begin), at(request.marked->end)};
    }
    renderer.setBackground(
        request.label + "    " + formatTime(request.range.begin) + " - " +
            formatTime(request.range.end) + "    subject " + subject,
        series, low, high,
        toLabel(session_.nodes()[node].entry.location) + ": angular velocity x, y, z (deg/s), " +
            std::to_string(std::lround(low)) + " to " + std::to_string(std::lround(high)) +
            (request.marked ? "; the annotation shaded" : ""),
        marked);

    VideoWriter::Settings settings;
    settings.width = request.width;
    settings.height = request.height;
    settings.framesPerSecond = request.framesPerSecond;
    // A review clip: speed over size. "ultrafast" took 20 % less of the export's CPU than
    // "superfast" here, for files half again as large (about 1.7 Mbit/s at CRF 20).
    settings.preset = "ultrafast";
    VideoWriter writer(file, settings);
    std::future<void> encoded;
    spent.setupS = since(started);
    for (std::size_t k = 0; k < frames; ++k) {
        if (progress && !progress(k, frames)) {
            return false; // the writer, destroyed unfinished, leaves nothing behind
        }
        const TimeNs t = timeOf(k);
        // The pose sample nearest the frame's time.
        const auto poseIndex = static_cast<std::size_t>(
            std::clamp<long long>(std::llround(toSeconds(t) * track.rateHz), 0,
                                  static_cast<long long>(track.size()) - 1));
        auto clock = Clock::now();
        auto pane = std::make_shared<const VideoFrame>(
            renderer.drawPane(track.poses[poseIndex], formatTime(t)));
        spent.renderS += since(clock);
        clock = Clock::now();
        auto pictures = std::make_shared<const Pictures>(decoded.get());
        spent.decodeWaitS += since(clock);
        if (k + 1 < frames) {
            decoded = std::async(std::launch::async, decodeAt, k + 1);
        }
        clock = Clock::now();
        if (encoded.valid()) {
            encoded.get(); // the previous frame's, and what it threw
        }
        spent.encodeWaitS += since(clock);
        // Putting the frame together (the pane converted to YUV, the videos pasted in) is the
        // encoder thread's too: this thread goes on to draw the next pane meanwhile.
        const double at = static_cast<double>(t - request.range.begin) /
                          static_cast<double>(request.range.duration());
        encoded = std::async(std::launch::async, [&writer, &renderer, &layout, pane, pictures, at] {
            YuvFrame frame = renderer.compose(*pane, at);
            for (std::size_t v = 0; v < pictures->size(); ++v) {
                if ((*pictures)[v]) {
                    blit(frame, layout.videos[v], *(*pictures)[v]);
                }
            }
            writer.write(frame);
        });
    }
    if (encoded.valid()) {
        encoded.get();
    }
    if (progress) {
        progress(frames, frames);
    }
    writer.finish();
    for (const std::string& w : damaged) {
        if (!w.empty()) {
            spent.warnings.push_back(w);
        }
    }
    if (timing != nullptr) {
        *timing = spent;
    }
    return true;
}

} // namespace inertialab
