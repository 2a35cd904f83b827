// inertialab-cli render-video, end to end: a simulated session filmed by the lab's cameras,
// read back frame-exact through the burned-in counter, and aligned again on an event.
#include "core/pipeline/ProcessedSession.h"
#include "core/session/Session.h"
#include "core/session/SessionManifest.h"
#include "core/sync/SessionSynchronizer.h"
#include "core/video/FrameCounterStamp.h"
#include "core/video/VideoClock.h"
#include "core/video/VideoMotionOnset.h"
#include "core/video/VideoReader.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QtTest>

#include <random>

using namespace inertialab;

namespace {

int cli(const QStringList& args)
{
    QProcess p;
    p.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    // render-video draws with Mesa, whose allocations LeakSanitizer cannot attribute (see
    // tests/CMakeLists.txt); the checks on this test process stay whole.
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1");
    p.setProcessEnvironment(env);
    p.start(qEnvironmentVariable("INERTIALAB_CLI"), args);
    if (!p.waitForFinished(600000)) {
        p.kill();
        return -1;
    }
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

constexpr TimeNs kFrontOffset = -1'250'000'000; // the front camera starts 1.25 s early
constexpr TimeNs kSideOffset = -610'000'000;    // not a whole number of frames

} // namespace

class TstLabVideo : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString session_;

private slots:
    void initTestCase()
    {
        QVERIFY2(!qEnvironmentVariable("INERTIALAB_CLI").isEmpty(), "set INERTIALAB_CLI");
        session_ = dir_.filePath("s");
        QCOMPARE(
            cli({"simulate", "--adl", "5", "--repetitions", "1", "--seed", "4", "-o", session_}),
            0);
        QCOMPARE(cli({"render-video", session_, "--width", "1280", "--height", "720",
                      "--front-offset", "-1.25", "--side-offset", "-0.61"}),
                 0);
    }

    void manifestNamesBothVideosWithTheirOffsets()
    {
        const SessionManifest m =
            SessionManifest::load(std::filesystem::path(session_.toStdString()) / "session.json");
        QCOMPARE(m.videos.size(), std::size_t{2});
        QCOMPARE(QString::fromStdString(m.videos[0].view), QString("front"));
        QCOMPARE(m.videos[0].offset, kFrontOffset);
        QCOMPARE(QString::fromStdString(m.videos[1].view), QString("side"));
        QCOMPARE(m.videos[1].offset, kSideOffset);
    }

    void randomSessionTimesShowTheirFrame_data()
    {
        QTest::addColumn<QString>("file");
        QTest::addColumn<qint64>("offset");
        QTest::newRow("front") << "videos/front.mp4" << qint64(kFrontOffset);
        QTest::newRow("side") << "videos/side.mp4" << qint64(kSideOffset);
    }
    void randomSessionTimesShowTheirFrame()
    {
        QFETCH(QString, file);
        QFETCH(qint64, offset);
        VideoReader reader(std::filesystem::path(session_.toStdString()) / file.toStdString());
        QCOMPARE(reader.info().width, 1280);
        QCOMPARE(QString::fromStdString(reader.info().codec), QString("h264"));
        QVERIFY(std::abs(reader.info().frameRate - 30.0) < 1e-6);
        QVERIFY(reader.warnings().empty());
        const VideoClock clock{offset};
        std::mt19937 random(5);
        std::uniform_int_distribution<TimeNs> anyTime(offset, offset + reader.endTime() - 1);
        for (int k = 0; k < 40; ++k) {
            const TimeNs t = anyTime(random);
            const auto index = reader.frameAt(clock.videoTime(t));
            QVERIFY(index);
            const auto expected =
                static_cast<std::size_t>(std::floor(toSeconds(clock.videoTime(t)) * 30.0 + 1e-9));
            QCOMPARE(*index, expected);
            QCOMPARE(FrameCounterStamp::read(*reader.frame(*index)),
                     std::optional<int>(static_cast<int>(expected)));
        }
    }

    void alignOnEventRecoversTheOffset_data() { randomSessionTimesShowTheirFrame_data(); }
    void alignOnEventRecoversTheOffset()
    {
        QFETCH(QString, file);
        QFETCH(qint64, offset);
        // The data's event: the first motion start the synchronizer found (eq 6.1).
        const ProcessedSession processed = ProcessedSession::open(session_.toStdString());
        const SynchronizedSession& synced = processed.requireSynced();
        TimeNs event = std::numeric_limits<TimeNs>::max();
        for (const NodeSyncReport& n : synced.report.nodes) {
            event = std::min(event, synced.report.motionStartTime(n));
        }
        // The video's: the first frame where the mannequin moves, as a person would mark it.
        VideoReader reader(std::filesystem::path(session_.toStdString()) / file.toStdString());
        const auto moved = VideoMotionOnset::find(reader);
        QVERIFY(moved);
        const VideoClock aligned = VideoClock::alignedOn(event, reader.frameTimes()[*moved]);
        const double errorFrames = toSeconds(aligned.offset - offset) * 30.0;
        qInfo("%s: event at %.3f s, first movement in frame %zu, aligned offset %.3f s (true "
              "%.3f s): %.2f frames off",
              qPrintable(file), toSeconds(event), *moved, toSeconds(aligned.offset),
              toSeconds(offset), errorFrames);
        QVERIFY2(std::abs(errorFrames) <= 1.0, qPrintable(QString::number(errorFrames)));
    }
};

QTEST_GUILESS_MAIN(TstLabVideo)
#include "tst_lab_video.moc"
