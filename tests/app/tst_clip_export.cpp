// inertialab-cli export-clip on the demo session (which has both lab videos): ffprobe reads the
// clip's duration and frame count back, and the video panes show the burned-in frame counter of
// the frame the sensors' time asks for.
#include "core/annotate/AnnotationFile.h"
#include "core/body/MountingSettings.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/pipeline/ProcessingSettings.h"
#include "core/session/ProcessingFolder.h"
#include "core/session/Session.h"
#include "core/sync/SessionSynchronizer.h"
#include "core/video/ClipLayout.h"
#include "core/video/FrameCounterStamp.h"
#include "core/video/VideoClock.h"
#include "core/video/VideoReader.h"
#include "core/video/VideoScaler.h"
#include "core/video/VideoSyncSettings.h"
#include "tests/support/ProcessRun.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sys/stat.h>

using namespace inertialab;

namespace {

using Run = test::ProcessRun;

/// The clip is drawn with Mesa: the tools run without leak checks.
Run run(const QString& program, const QStringList& args)
{
    return test::runProcess(program, args, true);
}

Run cli(const QStringList& args)
{
    return run(qEnvironmentVariable("INERTIALAB_CLI"), args);
}

/// ffprobe's count of decoded frames and the stream's duration, s.
std::pair<int, double> probe(const QString& file)
{
    const Run r =
        run("ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                        "stream=nb_read_frames,duration,codec_name", "-of", "json", file});
    const QJsonObject stream =
        QJsonDocument::fromJson(r.out).object()["streams"].toArray().first().toObject();
    if (stream["codec_name"].toString() != "h264") {
        return {-1, -1.0};
    }
    return {stream["nb_read_frames"].toString().toInt(), stream["duration"].toString().toDouble()};
}

} // namespace

class TstClipExport : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString session_;

    /// The front pane of `clip`'s frames `frames` shows the burned-in counter of the front
    /// video's frame at begin + k / 30 s on the timeline.
    /// `offsets`: the video offsets the clip was made with (default: the session's saved ones).
    void checkFrontCounters(const QString& clip, double beginS,
                            const std::vector<std::size_t>& frames,
                            const std::optional<VideoSyncSettings>& offsets = std::nullopt)
    {
        const ProcessedSession processed = ProcessedSession::open(session_.toStdString());
        const Session& session = processed.session;
        const SynchronizedSession& synced = processed.requireSynced();
        const auto videos =
            offsets ? offsets->appliedTo(session.manifest().videos)
                    : VideoSyncSettings::applied(session.folder(), session.manifest().videos);
        QCOMPARE(videos.front().view, std::string("front"));
        VideoReader source(session.resolve(videos.front().file));
        VideoReader written(clip.toStdString());
        const ClipLayout layout = ClipLayout::make(1280, 720, 2, ClipLayout::Arrangement::Grid);
        const PixelRect pane = layout.videos.front();
        // The picture fills the pane's width (16:9 in a pane at least as tall).
        const int h = (pane.width * 9 / 16) & ~1;
        const int y0 = (pane.y + (pane.height - h) / 2) & ~1; // pasted on even pixels (4:2:0)
        VideoScaler scaler;
        for (std::size_t k : frames) {
            const TimeNs t = static_cast<TimeNs>(std::llround(beginS * 1e9)) +
                             static_cast<TimeNs>(k) * kNanosPerSecond / 30;
            const auto expected = source.frameAt(
                VideoClock{videos.front().offset}.videoTime(t + synced.report.commonBeginTime()));
            QVERIFY(expected.has_value());
            const auto frame = written.frame(k);
            VideoFrame crop(pane.width & ~1, h);
            for (int y = 0; y < crop.height; ++y) {
                std::memcpy(crop.pixel(0, y), frame->pixel(pane.x, y0 + y),
                            static_cast<std::size_t>(crop.width) * 3);
            }
            const auto counter = FrameCounterStamp::read(scaler.scaled(crop, 1280, 720));
            QVERIFY2(counter.has_value(), qPrintable(QString("clip frame %1").arg(k)));
            QCOMPARE(static_cast<std::size_t>(*counter), *expected);
        }
    }

private slots:
    void initTestCase()
    {
        QVERIFY2(!qEnvironmentVariable("INERTIALAB_CLI").isEmpty(), "set INERTIALAB_CLI");
        QVERIFY2(!qEnvironmentVariable("INERTIALAB_DEMO").isEmpty(), "set INERTIALAB_DEMO");
        QVERIFY2(run("ffprobe", {"-version"}).exitCode == 0, "ffprobe (Debian's ffmpeg) is needed");
        session_ = dir_.filePath("demo");
        std::filesystem::copy(qEnvironmentVariable("INERTIALAB_DEMO").toStdString(),
                              session_.toStdString(), std::filesystem::copy_options::recursive);
        std::filesystem::remove_all(std::filesystem::path(session_.toStdString()) / "processing");
    }

    void rangeHasItsFramesAndTheVideosFrames()
    {
        const QString out = dir_.filePath("range.mp4");
        const Run r = cli({"export-clip", session_, "--range", "20:23.5", "-o", out, "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonObject clip =
            QJsonDocument::fromJson(r.out).object()["clips"].toArray().first().toObject();
        QCOMPARE(clip["frames"].toInt(), 105); // 3.5 s at 30 fps
        const auto [frames, duration] = probe(out);
        QCOMPARE(frames, 105);
        QVERIFY2(std::abs(duration - 3.5) < 0.5 / 30.0, qPrintable(QString::number(duration)));

        // Frame k shows the front video's frame at 20 s + k/30 on the timeline.
        checkFrontCounters(out, 20.0, {0, 31, 104});
    }

    void annotationsOneOrATier()
    {
        const std::filesystem::path csv = dir_.filePath("labels.csv").toStdString();
        std::ofstream(csv) << "id,tier,label,begin_s,end_s,text,author,created,modified\n"
                              "r1,review,near-fall,12.000000000,13.000000000,,t,,\n"
                              "r2,review,recovery,30.000000000,30.000000000,,t,,\n"
                              "n1,other,note,40.000000000,41.000000000,,t,,\n";
        QCOMPARE(cli({"annotations", session_, "--import", QString::fromStdString(csv.string())})
                     .exitCode,
                 0);
        const QString one = dir_.filePath("r1.mp4");
        // The annotation and its margins (issue 21: clips had none): 0.5 + 1 + 0.5 s.
        Run r = cli({"export-clip", session_, "--annotation", "r1", "-o", one, "--layout", "row",
                     "--width", "960", "--height", "540", "--lead-in", "0.5", "--lead-out", "0.5",
                     "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QCOMPARE(probe(one).first, 60);
        const QJsonObject first =
            QJsonDocument::fromJson(r.out).object()["clips"].toArray().first().toObject();
        QCOMPARE(first["begin_s"].toDouble(), 11.5);
        QCOMPARE(first["end_s"].toDouble(), 13.5);
        QCOMPARE(first["annotation_s"].toArray().first().toDouble(), 12.0);
        QCOMPARE(first["annotation_s"].toArray().last().toDouble(), 13.0);
        // A tier: one clip per annotation, each with the margins (an instant too).
        const QString folder = dir_.filePath("review");
        r = cli({"export-clip", session_, "--tier", "review", "-o", folder, "--view", "side",
                 "--lead-in", "1", "--lead-out", "0", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray clips = QJsonDocument::fromJson(r.out).object()["clips"].toArray();
        QCOMPARE(clips.size(), 2);
        QCOMPARE(probe(clips[0].toObject()["file"].toString()).first, 60);
        QCOMPARE(probe(clips[1].toObject()["file"].toString()).first, 30);
        QVERIFY(clips[1].toObject()["file"].toString().endsWith("r2-recovery.mp4"));
        // An instant and no margins is no clip; a range takes no margins.
        r = cli({"export-clip", session_, "--annotation", "r2", "-o", one, "--lead-in", "0",
                 "--lead-out", "0"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("without a lead-in or a lead-out"), r.err.constData());
        r = cli({"export-clip", session_, "--range", "1:2", "--lead-in", "1", "-o", one});
        QVERIFY(r.exitCode != 0);
        QVERIFY2(r.err.contains("--range excludes --lead-in"), r.err.constData());
    }

    void rowLayoutKeepsEachPaneToItself()
    {
        // Row layout at 1280 x 720: the videos' pictures are letterboxed, and the letterbox
        // beside the avatar's pane stays as dark as the rest of it (nothing of the avatar's
        // pane spills over: libswscale writes past a row's end).
        const QString out = dir_.filePath("row.mp4");
        const Run r =
            cli({"export-clip", session_, "--range", "20:21", "-o", out, "--layout", "row"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const ClipLayout layout = ClipLayout::make(1280, 720, 2, ClipLayout::Arrangement::Row);
        const PixelRect pane = layout.videos.front();
        QCOMPARE(pane.x, layout.avatar.x + layout.avatar.width);
        VideoReader written(out.toStdString());
        const auto frame = written.frame(15);
        const int y = pane.y + 24; // above the picture (426 x 238 in a pane 532 high)
        const std::uint8_t* far = frame->pixel(pane.x + pane.width / 2, y);
        for (int x = pane.x; x < pane.x + 24; ++x) {
            const std::uint8_t* p = frame->pixel(x, y);
            for (int k = 0; k < 3; ++k) {
                QVERIFY2(std::abs(p[k] - far[k]) <= 6,
                         qPrintable(QString("x %1: %2 against %3").arg(x).arg(p[k]).arg(far[k])));
            }
        }
    }

    void aTiersLaterClipShowsItsOwnMoments()
    {
        // The later clip reuses the earlier one's videos and renderer.
        const std::filesystem::path csv = dir_.filePath("order.csv").toStdString();
        std::ofstream(csv) << "id,tier,label,begin_s,end_s,text,author,created,modified\n"
                              "o1,order,note,50.000000000,51.000000000,,t,,\n"
                              "o2,order,note,10.000000000,11.000000000,,t,,\n";
        QCOMPARE(cli({"annotations", session_, "--import", QString::fromStdString(csv.string())})
                     .exitCode,
                 0);
        const QString folder = dir_.filePath("order");
        const Run r = cli({"export-clip", session_, "--tier", "order", "-o", folder, "--lead-in",
                           "0", "--lead-out", "0", "--json"});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        const QJsonArray clips = QJsonDocument::fromJson(r.out).object()["clips"].toArray();
        QCOMPARE(clips.size(), 2);
        QCOMPARE(clips[0].toObject()["begin_s"].toDouble(), 10.0);
        QCOMPARE(clips[1].toObject()["begin_s"].toDouble(), 50.0);
        checkFrontCounters(clips[0].toObject()["file"].toString(), 10.0, {0, 29});
        checkFrontCounters(clips[1].toObject()["file"].toString(), 50.0, {0, 17, 29});
    }

    void theCommandLinesPoseIsThePipelinesAndIsKept()
    {
        // The clips above computed the smoother's orientations and kept them in the session's
        // cache. Read back here, as the workbench reads them on opening, they give bit for bit
        // the pose computed from scratch: the command line and the workbench show one body.
        const std::filesystem::path folder = session_.toStdString();
        QVERIFY(std::filesystem::exists(ProcessingFolder::cacheIn(folder) / "smoother.bin"));
        const ProcessedSession opened = ProcessedSession::open(folder);
        ResultCache::From from{};
        const auto kept = opened.pose({}, &from); // export-clip's defaults: smoother, fixed hip
        QVERIFY(from == ResultCache::From::Disk);
        const ProcessedSession fresh = ProcessedSession::open(folder, {}, {}, nullptr, false);
        const SessionPose direct =
            SessionPose::run(fresh.requireSynced(), fresh.session.manifest(), {});
        QCOMPARE(kept->pose.size(), direct.pose.size());
        for (std::size_t i = 0; i < direct.pose.size(); ++i) {
            for (std::size_t k = 0; k < kSegmentCount; ++k) {
                QVERIFY(kept->pose.joints[i][k] == direct.pose.joints[i][k]);
                QVERIFY(kept->pose.poses[i].orientation[k].coeffs() ==
                        direct.pose.poses[i].orientation[k].coeffs());
            }
        }
    }

    void givenSettingsReplaceTheSavedOnes()
    {
        // The workbench's unsaved video offsets: the front camera half a second later than
        // the manifest says (15 of its frames at 30 fps).
        const Session session = Session::open(session_.toStdString());
        VideoSyncSettings later;
        const ManifestVideo& front = session.manifest().videos.front();
        later.offsets[front.file.generic_string()] = front.offset + kNanosPerSecond / 2;
        QCOMPARE(later.appliedTo(session.manifest().videos).front().offset,
                 front.offset + kNanosPerSecond / 2);
        const std::filesystem::path syncFile = dir_.filePath("video-sync.json").toStdString();
        later.save(syncFile);
        const QString shifted = dir_.filePath("shifted.mp4");
        Run r = cli({"export-clip", session_, "--range", "20:21", "-o", shifted, "--video-sync",
                     QString::fromStdString(syncFile.string())});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        checkFrontCounters(shifted, 20.0, {0, 29}, later);

        // Unsaved mounting corrections: the back node pitched by 60 degrees tilts the trunk.
        // The clip made with them in a file of their own matches the one made with them saved
        // in the session, and differs from the one without.
        const MountingSettings pitched{{{9, MountingCorrection{0.0, 60.0, 0.0}}}};
        const std::filesystem::path mountingFile = dir_.filePath("mounting.json").toStdString();
        pitched.save(mountingFile);
        const auto clipWith = [&](const QString& name, const QStringList& extra) {
            const QString out = dir_.filePath(name);
            const Run made =
                cli(QStringList{"export-clip", session_, "--range", "20:21", "-o", out} + extra);
            return made.exitCode == 0 ? out : QString::fromUtf8(made.err);
        };
        const QString plain = clipWith("upright.mp4", {});
        const QString given = clipWith(
            "pitched-given.mp4", {"--mounting", QString::fromStdString(mountingFile.string())});
        const std::filesystem::path saved = MountingSettings::pathIn(session.folder());
        pitched.save(saved);
        const QString fromSession = clipWith("pitched-saved.mp4", {});
        std::filesystem::remove(saved);
        // All of it in one settings file, as the workbench hands it over.
        ProcessingSettings all;
        all.corrections = pitched.corrections;
        const std::filesystem::path settingsFile = dir_.filePath("settings.json").toStdString();
        all.save(settingsFile);
        const QString fromSettings = clipWith(
            "pitched-settings.mp4", {"--settings", QString::fromStdString(settingsFile.string())});
        const Run both =
            cli({"export-clip", session_, "--range", "20:21", "-o", dir_.filePath("both.mp4"),
                 "--settings", QString::fromStdString(settingsFile.string()), "--root", "feet"});
        QVERIFY2(both.exitCode != 0 && both.err.contains("--root"), both.err.constData());
        for (const QString& f : {plain, given, fromSession, fromSettings}) {
            QVERIFY2(f.endsWith(".mp4"), qPrintable(f));
        }
        // Pixels of the avatar's pane in frame 15 that differ by more than 40 grey levels.
        const ClipLayout layout = ClipLayout::make(1280, 720, 2, ClipLayout::Arrangement::Grid);
        const auto differing = [&](const QString& a, const QString& b) {
            const auto fa = VideoReader(a.toStdString()).frame(15);
            const auto fb = VideoReader(b.toStdString()).frame(15);
            int n = 0;
            for (int y = layout.avatar.y; y < layout.avatar.y + layout.avatar.height; ++y) {
                for (int x = layout.avatar.x; x < layout.avatar.x + layout.avatar.width; ++x) {
                    const std::uint8_t* pa = fa->pixel(x, y);
                    const std::uint8_t* pb = fb->pixel(x, y);
                    n += std::abs(int(pa[0]) - int(pb[0])) + std::abs(int(pa[1]) - int(pb[1])) +
                             std::abs(int(pa[2]) - int(pb[2])) >
                         120;
                }
            }
            return n;
        };
        const int moved = differing(plain, given);
        const int same = differing(given, fromSession);
        QVERIFY2(moved > 2000, qPrintable(QString::number(moved)));
        QVERIFY2(same < moved / 20, qPrintable(QString("%1 against %2").arg(same).arg(moved)));
        const int sameFromSettings = differing(given, fromSettings);
        QVERIFY2(sameFromSettings < moved / 20,
                 qPrintable(QString("%1 against %2").arg(sameFromSettings).arg(moved)));

        // A given file that is not a settings file is an error naming it.
        const std::filesystem::path bad = dir_.filePath("bad-mounting.json").toStdString();
        std::ofstream(bad) << "not json";
        r = cli({"export-clip", session_, "--range", "20:21", "-o", dir_.filePath("no.mp4"),
                 "--mounting", QString::fromStdString(bad.string())});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("bad-mounting.json"), r.err.constData());
    }

    void stoppedBySigtermLeavesNothing()
    {
        // A tier of two, stopped during the second clip: the first goes too.
        const QString folder = dir_.filePath("stopped");
        QProcess p;
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1");
        p.setProcessEnvironment(env);
        const std::filesystem::path csv = dir_.filePath("long.csv").toStdString();
        std::ofstream(csv) << "id,tier,label,begin_s,end_s,text,author,created,modified\n"
                              "l1,long,note,1.000000000,2.000000000,,t,,\n"
                              "l2,long,note,3.000000000,80.000000000,,t,,\n";
        QCOMPARE(cli({"annotations", session_, "--import", QString::fromStdString(csv.string())})
                     .exitCode,
                 0);
        p.start(qEnvironmentVariable("INERTIALAB_CLI"),
                {"export-clip", session_, "--tier", "long", "-o", folder, "--lead-in", "0",
                 "--lead-out", "0", "--progress"});
        QVERIFY(p.waitForStarted());
        int reached = 0;
        while (reached < 60 && p.waitForReadyRead(120000)) { // into the second clip
            while (p.canReadLine()) {
                const QList<QByteArray> parts = p.readLine().trimmed().split(' ');
                if (parts.size() == 3 && parts[0] == "progress") {
                    reached = parts[1].toInt();
                }
            }
        }
        QVERIFY(reached >= 60);
        p.terminate();
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 130);
        QVERIFY(QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::System).isEmpty());
    }

    void aClipNeverLandsOnALabVideoAndAFifoVideoIsRefused()
    {
        // Issue 22: -o SESSION/videos/side.mp4 replaced the lab video; a FIFO as a video made
        // export-clip wait for ever, deaf to SIGTERM, leaving a .tmp.
        const std::filesystem::path side =
            std::filesystem::path(session_.toStdString()) / "videos" / "side.mp4";
        const auto sizeBefore = std::filesystem::file_size(side);
        Run r = cli({"export-clip", session_, "--range", "5:6", "-o",
                     QString::fromStdString(side.string())});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("side.mp4: is one of this command's inputs"), r.err.constData());
        QCOMPARE(std::filesystem::file_size(side), sizeBefore);

        QTemporaryDir copy;
        const std::filesystem::path fifoSession = copy.filePath("s").toStdString();
        std::filesystem::copy(session_.toStdString(), fifoSession,
                              std::filesystem::copy_options::recursive);
        const std::filesystem::path front = fifoSession / "videos" / "front.mp4";
        std::filesystem::remove(front);
        QCOMPARE(::mkfifo(front.c_str(), 0644), 0);
        const QString out = copy.filePath("clip.mp4");
        r = cli({"export-clip", QString::fromStdString(fifoSession.string()), "--range", "5:6",
                 "-o", out});
        QVERIFY(r.exitCode > 0); // -1 would be a timeout: it waited on the FIFO
        QVERIFY2(r.err.contains("front.mp4") && r.err.contains("not a file"), r.err.constData());
        QVERIFY(!QFile::exists(out));
        QCOMPARE(
            QDir(copy.path()).entryList({"*.tmp*", ".*tmp*"}, QDir::Files | QDir::Hidden).size(),
            0);
    }

    void badRequestsAreSentences()
    {
        const QString out = dir_.filePath("bad.mp4");
        Run r = cli({"export-clip", session_, "--range", "90:500", "-o", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("not within the recording"), r.err.constData());
        r = cli({"export-clip", session_, "--range", "5:4", "-o", out});
        QVERIFY2(r.err.contains("ends before it begins"), r.err.constData());
        r = cli({"export-clip", session_, "--range", "five:6", "-o", out});
        QVERIFY2(r.err.contains("A:B in seconds"), r.err.constData());
        // Issue 22: these all said "ends before it begins", after the session was processed.
        r = cli({"export-clip", session_, "--range", "nan:nan", "-o", out});
        QVERIFY2(r.err.contains("A:B in seconds"), r.err.constData());
        r = cli({"export-clip", session_, "--range", "0:1e12", "-o", out});
        QVERIFY2(r.err.contains("seconds from the recording's start"), r.err.constData());
        r = cli({"export-clip", session_, "--range", "10:10", "-o", out});
        QVERIFY2(r.err.contains("is empty"), r.err.constData());
        // Without a display: a sentence, not VTK's abort (exit 134).
        {
            QProcess p;
            QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
            env.remove("DISPLAY");
            env.remove("WAYLAND_DISPLAY");
            env.insert("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1");
            p.setProcessEnvironment(env);
            p.start(qEnvironmentVariable("INERTIALAB_CLI"),
                    {"export-clip", session_, "--range", "5:6", "-o", out});
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitStatus(), QProcess::NormalExit);
            QCOMPARE(p.exitCode(), 1);
            const QByteArray err = p.readAllStandardError();
            QVERIFY2(err.contains("needs a display"), err.constData());
        }
        r = cli({"export-clip", session_, "--annotation", "zz9", "-o", out});
        QVERIFY2(r.err.contains("no annotation zz9"), r.err.constData());
        r = cli({"export-clip", session_, "--range", "5:6", "--view", "top", "-o", out});
        QVERIFY2(r.err.contains("no \"top\" video"), r.err.constData());
        r = cli({"export-clip", session_, "-o", out});
        QVERIFY2(r.err.contains("--annotation ID, --range A:B or --tier"), r.err.constData());
        // A tier whose last annotation runs past the recording fails before any clip is written.
        const std::filesystem::path csv = dir_.filePath("past.csv").toStdString();
        std::ofstream(csv) << "id,tier,label,begin_s,end_s,text,author,created,modified\n"
                              "p1,past,note,1.000000000,2.000000000,,t,,\n"
                              "p2,past,note,95.000000000,900.000000000,,t,,\n";
        QCOMPARE(cli({"annotations", session_, "--import", QString::fromStdString(csv.string())})
                     .exitCode,
                 0);
        const QString folder = dir_.filePath("past");
        r = cli({"export-clip", session_, "--tier", "past", "-o", folder});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("annotation p2 in") && r.err.contains("annotations.json") &&
                     r.err.contains("not within the recording"),
                 r.err.constData());
        // An instant far past the recording: refused before any frame (it rendered until
        // killed, counting to 2^64 frames).
        const std::filesystem::path far = dir_.filePath("far.csv").toStdString();
        std::ofstream(far) << "id,tier,label,begin_s,end_s,text,author,created,modified\n"
                              "f1,far,note,9000.000000000,9000.000000000,,t,,\n";
        QCOMPARE(cli({"annotations", session_, "--import", QString::fromStdString(far.string())})
                     .exitCode,
                 0);
        const QString farClip = dir_.filePath("far.mp4");
        r = cli({"export-clip", session_, "--annotation", "f1", "-o", farClip});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("annotation f1 in") && r.err.contains("not within the recording"),
                 r.err.constData());
        QVERIFY(!QFile::exists(farClip));
        QVERIFY(QDir(folder).entryList(QDir::Files | QDir::Hidden | QDir::System).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TstClipExport)
#include "tst_clip_export.moc"
