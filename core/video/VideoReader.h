#pragma once

#include "core/Time.h"
#include "core/video/VideoFrame.h"
#include "core/video/YuvFrame.h"

#include <atomic>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace inertialab {

/// What the container says about a video, and what reading it found.
struct VideoInfo {
    int width = 0;
    int height = 0;
    std::string codec;      ///< FFmpeg's decoder name, e.g. "h264", "mjpeg"
    std::string container;  ///< e.g. "mov,mp4,m4a,3gp,3g2,mj2", "avi", "matroska,webm"
    double frameRate = 0.0; ///< the container's average rate, frames/s
    TimeNs duration = 0;    ///< the container's duration, ns (0 when it does not say)
    std::size_t frames = 0; ///< frames actually present
    std::size_t keyframes = 0;
};

/// A video file decoded with FFmpeg (libavformat, libavcodec, libswscale): MP4/MOV and MKV with
/// H.264, AVI with MJPEG, and whatever else the libraries decode. Opening reads every packet's
/// timestamp (no decoding), so a frame is found by its presentation time: variable frame rates
/// and edit lists are handled by timestamps, never by counting at a nominal rate. frame(i)
/// decodes forward from the keyframe before frame i (or from where the decoder is, if that is
/// nearer) and keeps the last frames decoded around it in a cache. Not thread-safe: one reader
/// per thread.
class VideoReader {
public:
    struct Options {
        std::size_t cacheFrames = 24; ///< decoded frames kept (2.6 MB each at 720p)
        int decoderThreads = 1;       ///< libavcodec threads; 0 lets FFmpeg choose
        /// When set (by another thread), reading stops soon with a VideoError: a reader being
        /// closed does not wait for a long file to be indexed.
        const std::atomic<bool>* abort = nullptr;
    };

    /// Throws VideoError naming the file: missing, empty, not a video, no video stream, a codec
    /// FFmpeg cannot decode, or no frame at all.
    explicit VideoReader(const std::filesystem::path& file);
    VideoReader(const std::filesystem::path& file, const Options& options);
    ~VideoReader();
    VideoReader(const VideoReader&) = delete;
    VideoReader& operator=(const VideoReader&) = delete;

    const std::filesystem::path& file() const;
    const VideoInfo& info() const;
    /// Frames from now on come converted to width x height (one libswscale pass from the
    /// decoder's pixels, instead of a full-size conversion and a second scaling); 0 x 0: the
    /// video's own size. Forgets the frames decoded so far.
    void setOutputSize(int width, int height);
    /// Presentation time of each frame from the first frame's, ns, increasing.
    const std::vector<TimeNs>& frameTimes() const;
    /// The time after the last frame (its time plus the typical frame interval), ns.
    TimeNs endTime() const;
    /// The frame on screen at `videoTime` (ns from the first frame): the last one that starts at
    /// or before it. Empty before the first frame and from endTime() on.
    std::optional<std::size_t> frameAt(TimeNs videoTime) const;
    /// Decodes frame `index` (< info().frames). Throws VideoError naming the file and frame
    /// when it cannot be decoded (a truncated or damaged file).
    std::shared_ptr<const VideoFrame> frame(std::size_t index);
    /// The same frame in the encoder's layout (YUV 4:2:0 at the output size, which must then
    /// be even): for putting clips together without converting to RGB and back. Not cached.
    std::shared_ptr<const YuvFrame> frameYuv(std::size_t index);
    /// Found while opening: a file that ends before the container says, damaged packets.
    const std::vector<std::string>& warnings() const;

    struct Statistics {
        std::size_t seeks = 0;         ///< jumps back to a keyframe
        std::size_t decodedFrames = 0; ///< pictures out of the decoder
        std::size_t cacheHits = 0;
    };
    const Statistics& statistics() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace inertialab
