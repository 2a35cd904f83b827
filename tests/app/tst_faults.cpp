// Faults as tests (issue 22): saves killed with SIGKILL at random moments, a read-only session,
// a full disk, and files that change or vanish while open. The disks are real: a read-only
// bind mount and a small tmpfs, made for the test (root only; as another user the read-only
// session is made with permission bits, and the full disk is skipped, saying why).

#include "core/Error.h"
#include "core/annotate/AnnotationFile.h"
#include "core/annotate/AnnotationSet.h"
#include "core/body/MountingSettings.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/video/VideoReader.h"
#include "core/video/VideoSyncSettings.h"
#include "tests/support/CountedVideo.h"
#include "tests/support/ProcessRun.h"
#include "tests/support/TestMount.h"

#include <QCryptographicHash>
#include <QTemporaryDir>
#include <QtTest>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <unistd.h>

using namespace inertialab;

namespace {

test::ProcessRun cli(const QStringList& args)
{
    return test::runProcess(qEnvironmentVariable("INERTIALAB_CLI"), args, false, 300000);
}

std::filesystem::path path(const QTemporaryDir& dir, const char* name)
{
    return std::filesystem::path(dir.path().toStdString()) / name;
}

/// Every file under `folder` by its path relative to it, with its SHA-256.
std::map<std::string, QByteArray> digests(const std::filesystem::path& folder)
{
    std::map<std::string, QByteArray> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
        if (e.is_regular_file()) {
            QFile f(QString::fromStdString(e.path().string()));
            if (f.open(QIODevice::ReadOnly)) {
                out[std::filesystem::relative(e.path(), folder).string()] =
                    QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
            }
        }
    }
    return out;
}

std::vector<std::string> temporariesIn(const std::filesystem::path& folder)
{
    std::vector<std::string> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(folder, ec)) {
        const std::string name = e.path().filename().string();
        if (name.find(".tmp-") != std::string::npos) {
            out.push_back(name);
        }
    }
    return out;
}

QString simulateTrial(const std::filesystem::path& folder)
{
    const test::ProcessRun r = cli({"simulate", "--trial", "near-fall", "--seed", "4", "-o",
                                    QString::fromStdString(folder.string())});
    return r.exitCode == 0 ? QString() : QString::fromUtf8(r.err);
}

} // namespace

class TstFaults : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QVERIFY2(!qEnvironmentVariable("INERTIALAB_CLI").isEmpty(), "set INERTIALAB_CLI");
        QVERIFY2(!qEnvironmentVariable("INERTIALAB_FAULT_SAVER").isEmpty(),
                 "set INERTIALAB_FAULT_SAVER");
    }

    void savesKilledAtRandomMomentsLeaveTheOldFileOrTheNew()
    {
        // 100 times: start a process saving annotations, mounting corrections and video
        // offsets in a loop (as the workbench does while a user annotates), kill it with
        // SIGKILL after a random few milliseconds, and read what is on disk. Each file must
        // be a whole version the saver wrote, never older than the last one read.
        QTemporaryDir dir;
        const std::filesystem::path session = dir.path().toStdString();
        const std::filesystem::path processing = session / "processing";
        std::mt19937 random(22);
        std::uniform_int_distribution<int> waitMs(2, 40);
        long lastAnnotations = 0;
        long lastOffset = 0;
        int landed = 0;
        int killedMidSave = 0;
        std::size_t temporariesBefore = 0;
        for (int run = 0; run < 100; ++run) {
            QProcess saver;
            saver.start(qEnvironmentVariable("INERTIALAB_FAULT_SAVER"),
                        {dir.path(), QString::number(lastAnnotations + 1)});
            QVERIFY(saver.waitForStarted());
            QVERIFY(saver.waitForReadyRead(60000)); // "saving": past its start-up
            QTest::qSleep(waitMs(random));
            saver.kill();
            QVERIFY(saver.waitForFinished(60000));
            QCOMPARE(saver.exitStatus(), QProcess::CrashExit);

            const std::vector<std::string> temporaries = temporariesIn(processing);
            if (temporaries.size() > temporariesBefore) {
                ++killedMidSave; // this kill left a new one
            }
            temporariesBefore = temporaries.size();
            if (!std::filesystem::exists(AnnotationFile::pathIn(session))) {
                continue; // killed before its first save
            }
            ++landed;
            const AnnotationSet set = AnnotationFile::load(AnnotationFile::pathIn(session));
            QCOMPARE(set.annotations().size(), std::size_t(20));
            const std::string version = set.annotations().front().text;
            for (const Annotation& a : set.annotations()) {
                QCOMPARE(a.text, version); // one version, whole
            }
            const long v = std::stol(version.substr(2));
            QVERIFY(v >= lastAnnotations);
            lastAnnotations = v;
            // The other two files are whole versions too (each may be one save behind).
            if (std::filesystem::exists(MountingSettings::pathIn(session))) {
                const MountingSettings m =
                    MountingSettings::load(MountingSettings::pathIn(session));
                QCOMPARE(m.corrections.size(), std::size_t(1));
                const double roll = m.corrections.at(1).rollDeg;
                QVERIFY(roll == std::floor(roll) && roll >= 1 && roll < 180);
            }
            if (std::filesystem::exists(VideoSyncSettings::pathIn(session))) {
                const VideoSyncSettings s =
                    VideoSyncSettings::load(VideoSyncSettings::pathIn(session));
                QCOMPARE(s.offsets.size(), std::size_t(1));
                const TimeNs offset = s.offsets.at("videos/front.mp4");
                QCOMPARE(offset % 1'000'000, TimeNs{0});
                QVERIFY(offset / 1'000'000 >= lastOffset);
                lastOffset = offset / 1'000'000;
            }
        }
        qInfo("%d of 100 kills came after a save; %d left a temporary (killed mid-save); the "
              "last version read was %ld",
              landed, killedMidSave, lastAnnotations);
        QVERIFY2(landed > 0, "no save completed in 100 runs");
    }

    void aReadOnlySessionIsReadAndSaysItCannotSave()
    {
        QTemporaryDir dir;
        const std::filesystem::path session = path(dir, "s");
        const QString made = simulateTrial(session);
        QVERIFY2(made.isEmpty(), qPrintable(made));
        // Annotations saved while it was writable, so that there is a set to list.
        QCOMPARE(cli({"annotations", QString::fromStdString(session.string()), "--propose",
                      "near-falls"})
                     .exitCode,
                 0);
        const auto before = digests(session);

        std::filesystem::path view = session;
        std::unique_ptr<test::TestMount> mount;
        if (::geteuid() == 0) {
            // Root ignores permission bits: a read-only bind mount it cannot write through.
            view = path(dir, "read-only");
            std::filesystem::create_directory(view);
            QString why;
            mount = test::TestMount::readOnlyView(session, view, why);
            if (!mount) {
                QSKIP(qPrintable("root, but " + why));
            }
        } else {
            for (const auto& e : std::filesystem::recursive_directory_iterator(session)) {
                std::filesystem::permissions(e.path(), std::filesystem::perms::owner_write,
                                             std::filesystem::perm_options::remove);
            }
            std::filesystem::permissions(session, std::filesystem::perms::owner_write,
                                         std::filesystem::perm_options::remove);
        }
        const QString s = QString::fromStdString(view.string());

        QCOMPARE(cli({"inspect", s}).exitCode, 0);
        QCOMPARE(cli({"near-falls", s}).exitCode, 0);
        const test::ProcessRun listed = cli({"annotations", s});
        QCOMPARE(listed.exitCode, 0);
        QVERIFY2(listed.out.contains("near-fall"), listed.out.constData());
        QCOMPARE(cli({"sync", s, "--no-save"}).exitCode, 0);
        // Saving is refused in a sentence that says why and how to do without.
        for (const QStringList& saving :
             {QStringList{"sync", s}, QStringList{"annotations", s, "--propose", "repetitions"}}) {
            const test::ProcessRun r = cli(saving);
            QCOMPARE(r.exitCode, 1);
            const QString err = QString::fromUtf8(r.err);
            QVERIFY2(
                err.contains("error: ") &&
                    (err.contains("Read-only file system") || err.contains("Permission denied")) &&
                    err.contains("add --no-save"),
                r.err.constData());
        }
        mount.reset();
        if (::geteuid() != 0) {
            std::filesystem::permissions(session, std::filesystem::perms::owner_all,
                                         std::filesystem::perm_options::add);
        }
        QVERIFY(digests(session) == before);
    }

    void aFullDiskFailsSavesClearlyAndTruncatesNothing()
    {
        QTemporaryDir dir;
        const std::filesystem::path disk = path(dir, "disk");
        std::filesystem::create_directory(disk);
        QString why;
        const auto mount = test::TestMount::smallDisk(disk, 8u << 20, why);
        if (!mount) {
            QSKIP(qPrintable(why + "; run the suite as root for this test"));
        }
        const std::filesystem::path session = disk / "s";
        const QString made = simulateTrial(session);
        QVERIFY2(made.isEmpty(), qPrintable(made));
        const QString s = QString::fromStdString(session.string());
        QCOMPARE(cli({"annotations", s, "--propose", "near-falls"}).exitCode, 0);
        QCOMPARE(cli({"sync", s}).exitCode, 0);
        const auto before = digests(session);

        // Fill the disk to the last block.
        {
            std::ofstream filler(disk / "filler", std::ios::binary);
            const std::string block(4096, 'x');
            while (filler.write(block.data(), static_cast<std::streamsize>(block.size())) &&
                   filler.flush()) {
            }
        }
        for (const QStringList& saving :
             {QStringList{"annotations", s, "--propose", "repetitions"}, QStringList{"sync", s}}) {
            const test::ProcessRun r = cli(saving);
            QCOMPARE(r.exitCode, 1);
            const QString err = QString::fromUtf8(r.err);
            QVERIFY2(err.contains("No space left on device") && err.contains("add --no-save") &&
                         (err.contains("annotations.json") || err.contains("sync.json")),
                     r.err.constData());
        }
        QVERIFY(digests(session) == before); // nothing truncated, nothing half-written
        QVERIFY(temporariesIn(session / "processing").empty());
        // Space again: saving works again.
        std::filesystem::remove(disk / "filler");
        QCOMPARE(cli({"annotations", s, "--propose", "repetitions"}).exitCode, 0);
    }

    void aVideoTruncatedWhileOpenIsAnErrorNotACrash()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = path(dir, "front.mp4");
        VideoWriter::Settings settings;
        settings.width = 160;
        settings.height = 120;
        test::writeCountedVideo(file, settings, 90);
        VideoReader reader(file);
        QVERIFY(reader.frame(0) != nullptr);
        std::filesystem::resize_file(file, std::filesystem::file_size(file) / 3);
        // Frames past the cut cannot be decoded: an error naming the video, or the last frame
        // that could be, never a crash; and the frames before it still come.
        try {
            (void)reader.frame(reader.frameTimes().size() - 1);
        } catch (const VideoError& e) {
            QVERIFY2(QString::fromStdString(e.what()).contains("front.mp4"), e.what());
        }
        QVERIFY(reader.frame(1) != nullptr);
    }

    void nodeFilesThatVanishAfterOpeningLeaveTheSessionWorking()
    {
        // The session reads its node files once, when it opens: files deleted or replaced
        // afterwards change nothing already read, and processing goes on from memory.
        QTemporaryDir dir;
        const std::filesystem::path session = path(dir, "s");
        const QString made = simulateTrial(session);
        QVERIFY2(made.isEmpty(), qPrintable(made));
        const ProcessedSession processed = ProcessedSession::open(session);
        std::filesystem::remove(session / "nodes" / "node6.csv");
        std::ofstream(session / "nodes" / "node7.csv") << "timestamp,accel_x\n";
        const SynchronizedSession& synced = processed.requireSynced();
        QCOMPARE(synced.report.nodes.size(), std::size_t(10));
        // Opening it again names the file that is gone.
        try {
            ProcessedSession::open(session);
            QFAIL("a session with a node file gone was opened");
        } catch (const Error& e) {
            QVERIFY2(QString::fromStdString(e.what()).contains("node6.csv"), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TstFaults)
#include "tst_faults.moc"
