#include "core/video/VideoWriter.h"

#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/video/FFmpegText.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <cstring>
#include <string_view>

namespace inertialab {

struct VideoWriter::Impl {
    std::filesystem::path file;
    std::filesystem::path temporary;
    Settings settings;
    AVFormatContext* format = nullptr;
    AVCodecContext* codec = nullptr;
    AVStream* stream = nullptr;
    AVFrame* yuv = nullptr;
    AVPacket* packet = nullptr;
    SwsContext* sws = nullptr;
    std::size_t written = 0;
    std::int64_t lastPts = -1;
    bool finished = false;

    ~Impl()
    {
        sws_freeContext(sws);
        av_packet_free(&packet);
        av_frame_free(&yuv);
        avcodec_free_context(&codec);
        if (format != nullptr) {
            if (format->pb != nullptr) {
                avio_closep(&format->pb);
            }
            avformat_free_context(format);
        }
        if (!finished && !temporary.empty()) {
            std::error_code ec;
            std::filesystem::remove(temporary, ec);
        }
    }

    [[noreturn]] void fail(const std::string& sentence) const { throw VideoError(sentence, file); }
    void check(int err, const char* what) const
    {
        if (err < 0) {
            fail(std::string(what) + " (" + ffmpegErrorText(err) + ").");
        }
    }

    void open();
    void encode(const AVFrame* frame);
    void push(const VideoFrame& frame, std::int64_t pts);
    void push(const YuvFrame& frame, std::int64_t pts);
    void checkNext(int width, int height, std::int64_t pts);
    void send(std::int64_t pts);
};

void VideoWriter::Impl::open()
{
    quietFFmpegLog();
    if (settings.width <= 0 || settings.height <= 0 || settings.width % 2 != 0 ||
        settings.height % 2 != 0) {
        fail("the picture size must be positive and even, not " + std::to_string(settings.width) +
             "x" + std::to_string(settings.height) + ".");
    }
    const AVOutputFormat* container = av_guess_format(nullptr, file.c_str(), nullptr);
    if (container == nullptr) {
        fail("the extension '" + file.extension().string() +
             "' names no video container FFmpeg writes (use .mp4, .mov, .mkv or .avi).");
    }
    // AVI keeps no timestamps, only a frame rate: variable rates and reordered (B-) frames
    // cannot be told apart from missing frames there.
    const bool avi = std::string_view(container->name) == "avi";
    if (avi && settings.variableFrameRate) {
        fail("an AVI file cannot hold a variable frame rate; use .mkv or .mp4.");
    }
    temporary = AtomicFile::temporaryFor(file);
    check(avformat_alloc_output_context2(&format, container, nullptr, temporary.c_str()),
          "cannot set up the container");

    const bool h264 = settings.codec == Codec::H264;
    const AVCodec* encoder =
        h264 ? avcodec_find_encoder_by_name("libx264") : avcodec_find_encoder(AV_CODEC_ID_MJPEG);
    if (encoder == nullptr && h264) {
        encoder = avcodec_find_encoder(AV_CODEC_ID_H264);
    }
    if (encoder == nullptr) {
        fail(std::string("this FFmpeg has no ") + (h264 ? "H.264" : "MJPEG") + " encoder.");
    }
    codec = avcodec_alloc_context3(encoder);
    codec->width = settings.width;
    codec->height = settings.height;
    codec->time_base =
        settings.variableFrameRate ? AVRational{1, 1000} : AVRational{1, settings.framesPerSecond};
    codec->framerate = AVRational{settings.framesPerSecond, 1};
    codec->gop_size = std::max(
        1, static_cast<int>(std::lround(settings.keyframeIntervalS * settings.framesPerSecond)));
    if (h264) {
        codec->pix_fmt = AV_PIX_FMT_YUV420P;
        av_opt_set(codec->priv_data, "preset", settings.preset.c_str(), 0);
        av_opt_set(codec->priv_data, "crf", std::to_string(settings.quality).c_str(), 0);
        // Written to be seeked: keyframes exactly every gop_size frames (no scene-cut keyframes),
        // so seeks cost the same everywhere, and B-frames that no picture refers to (no B-pyramid),
        // which a seek skips (VideoReader): 40 % faster seeks for 1 % more bytes.
        av_opt_set(codec->priv_data, "x264-params",
                   avi ? "scenecut=0:bframes=0" : "scenecut=0:b-pyramid=none", 0);
    } else {
        codec->pix_fmt = AV_PIX_FMT_YUVJ420P;
        codec->flags |= AV_CODEC_FLAG_QSCALE;
        codec->global_quality = FF_QP2LAMBDA * settings.quality;
    }
    if ((format->oformat->flags & AVFMT_GLOBALHEADER) != 0) {
        codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    check(avcodec_open2(codec, encoder, nullptr), "cannot start the encoder");
    stream = avformat_new_stream(format, nullptr);
    if (stream == nullptr) {
        fail("cannot add a video stream to the container.");
    }
    check(avcodec_parameters_from_context(stream->codecpar, codec), "cannot describe the stream");
    stream->time_base = codec->time_base;
    stream->avg_frame_rate = codec->framerate;
    check(avio_open(&format->pb, temporary.c_str(), AVIO_FLAG_WRITE),
          "cannot create the file in its folder");
    check(avformat_write_header(format, nullptr), "cannot write the container's header");

    yuv = av_frame_alloc();
    yuv->format = codec->pix_fmt;
    yuv->width = settings.width;
    yuv->height = settings.height;
    check(av_frame_get_buffer(yuv, 0), "out of memory for a frame");
    packet = av_packet_alloc();
    sws = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGB24, settings.width,
                         settings.height, codec->pix_fmt, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (sws == nullptr) {
        fail("cannot convert pictures for the encoder.");
    }
}

void VideoWriter::Impl::encode(const AVFrame* frame)
{
    check(avcodec_send_frame(codec, frame), "the encoder refused a frame");
    for (;;) {
        const int got = avcodec_receive_packet(codec, packet);
        if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) {
            return;
        }
        check(got, "the encoder failed");
        av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
        packet->stream_index = stream->index;
        check(av_interleaved_write_frame(format, packet), "cannot write to the file");
    }
}

void VideoWriter::Impl::push(const VideoFrame& frame, std::int64_t pts)
{
    checkNext(frame.width, frame.height, pts);
    check(av_frame_make_writable(yuv), "out of memory for a frame");
    const std::uint8_t* planes[4] = {frame.rgb.data(), nullptr, nullptr, nullptr};
    const int strides[4] = {3 * frame.width, 0, 0, 0};
    sws_scale(sws, planes, strides, 0, frame.height, yuv->data, yuv->linesize);
    send(pts);
}

void VideoWriter::Impl::push(const YuvFrame& frame, std::int64_t pts)
{
    if (codec->pix_fmt != AV_PIX_FMT_YUV420P) {
        fail("YUV pictures are for H.264 videos only.");
    }
    checkNext(frame.width, frame.height, pts);
    const auto pixels =
        static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height);
    if (frame.y.size() != pixels || frame.u.size() != pixels / 4 || frame.v.size() != pixels / 4) {
        fail("a YUV frame's planes do not match its size (frame " + std::to_string(written) + ").");
    }
    check(av_frame_make_writable(yuv), "out of memory for a frame");
    auto copy = [](std::uint8_t* to, int toStride, const std::vector<std::uint8_t>& from, int w,
                   int h) {
        for (int r = 0; r < h; ++r) {
            std::memcpy(to + static_cast<std::ptrdiff_t>(r) * toStride,
                        from.data() + static_cast<std::size_t>(r) * static_cast<std::size_t>(w),
                        static_cast<std::size_t>(w));
        }
    };
    copy(yuv->data[0], yuv->linesize[0], frame.y, frame.width, frame.height);
    copy(yuv->data[1], yuv->linesize[1], frame.u, frame.width / 2, frame.height / 2);
    copy(yuv->data[2], yuv->linesize[2], frame.v, frame.width / 2, frame.height / 2);
    send(pts);
}

void VideoWriter::Impl::checkNext(int width, int height, std::int64_t pts)
{
    if (finished) {
        fail("the video is already finished.");
    }
    if (width != settings.width || height != settings.height) {
        fail("a frame of " + std::to_string(width) + "x" + std::to_string(height) +
             " does not fit a video of " + std::to_string(settings.width) + "x" +
             std::to_string(settings.height) + ".");
    }
    if (pts <= lastPts) {
        fail("frame times must increase (frame " + std::to_string(written) + ").");
    }
}

void VideoWriter::Impl::send(std::int64_t pts)
{
    yuv->pts = pts;
    encode(yuv);
    lastPts = pts;
    ++written;
}

VideoWriter::VideoWriter(const std::filesystem::path& file, const Settings& settings)
    : impl_(std::make_unique<Impl>())
{
    impl_->file = file;
    impl_->settings = settings;
    impl_->open();
}

VideoWriter::~VideoWriter() = default;

void VideoWriter::write(const VideoFrame& frame)
{
    if (impl_->settings.variableFrameRate) {
        impl_->fail("a variable-rate video needs a time for every frame.");
    }
    impl_->push(frame, static_cast<std::int64_t>(impl_->written));
}

void VideoWriter::write(const YuvFrame& frame)
{
    if (impl_->settings.variableFrameRate) {
        impl_->fail("a variable-rate video needs a time for every frame.");
    }
    impl_->push(frame, static_cast<std::int64_t>(impl_->written));
}

void VideoWriter::write(const VideoFrame& frame, TimeNs time)
{
    if (!impl_->settings.variableFrameRate) {
        impl_->fail("frame times are for variable-rate videos only.");
    }
    impl_->push(frame, time / kNanosPerMilli);
}

void VideoWriter::finish()
{
    if (impl_->finished) {
        return;
    }
    impl_->encode(nullptr);
    impl_->check(av_write_trailer(impl_->format), "cannot finish the file");
    impl_->check(avio_closep(&impl_->format->pb), "cannot close the file");
    try {
        AtomicFile::commit(impl_->temporary, impl_->file);
    } catch (const Error& e) {
        throw VideoError(e.sentence(), impl_->file);
    }
    impl_->finished = true;
}

std::size_t VideoWriter::framesWritten() const
{
    return impl_->written;
}

} // namespace inertialab
