// The workbench's document without a window: the settings a session opens with, their undoable
// edits, the unsaved flag, and saving them (issue 20).
#include "app/WorkbenchDocument.h"
#include "core/body/MountingSettings.h"
#include "core/video/VideoSyncSettings.h"
#include "tests/support/TestSessionWriter.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <fstream>

using namespace inertialab;

namespace {

/// A three-node session with a front and a side video (the files need not exist: the document
/// only keeps their offsets).
void writeSession(const std::filesystem::path& folder)
{
    nlohmann::json manifest = test::TestSessionWriter::write(folder, 3, 12.0);
    manifest["videos"] = nlohmann::json::array(
        {{{"view", "front"}, {"file", "videos/front.mp4"}, {"offset_s", -1.5}},
         {{"view", "side"}, {"file", "videos/side.mp4"}, {"offset_s", 0.25}}});
    test::TestSessionWriter::writeManifest(folder, manifest);
}

std::shared_ptr<const SessionDocument> processed(const std::filesystem::path& folder)
{
    return std::make_shared<const SessionDocument>(
        ProcessedSession::open(folder, SyncParams{}, {}, nullptr, false));
}

constexpr TimeNs kMs = kNanosPerMilli;

} // namespace

class TstWorkbenchDocument : public QObject {
    Q_OBJECT
private slots:
    void opensWithTheSessionsSavedSettingsAndWritesNothing()
    {
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        writeSession(folder);
        MountingSettings{{{2, MountingCorrection{0.0, -12.5, 3.0}}}}.save(
            MountingSettings::pathIn(folder));
        VideoSyncSettings{{{"videos/front.mp4", -1200 * kMs}}}.save(
            VideoSyncSettings::pathIn(folder));
        const auto before = std::filesystem::last_write_time(MountingSettings::pathIn(folder));

        WorkbenchDocument doc;
        QSignalSpy opened(&doc, &WorkbenchDocument::opened);
        const QStringList problems = doc.open(processed(folder), dir.path());
        QVERIFY2(problems.isEmpty(), qPrintable(problems.join('\n')));
        QCOMPARE(opened.count(), 1);
        QCOMPARE(doc.folder(), dir.path());
        QCOMPARE(doc.settings().corrections.size(), std::size_t{1});
        QCOMPARE(doc.settings().corrections.at(2).pitchDeg, -12.5);
        // The saved offset where there is one, the manifest's for the other camera.
        QCOMPARE(doc.settings().videoOffsets.at("videos/front.mp4"), -1200 * kMs);
        QCOMPARE(doc.settings().videoOffsets.at("videos/side.mp4"), 250 * kMs);
        QVERIFY(!doc.isModified());
        QCOMPARE(std::filesystem::last_write_time(MountingSettings::pathIn(folder)), before);
        QVERIFY(!std::filesystem::exists(folder / "processing" / "cache"));
    }

    void editsAreUndoableAndMarkTheDocumentModified()
    {
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        writeSession(folder);
        WorkbenchDocument doc;
        doc.open(processed(folder), dir.path());
        QSignalSpy changed(&doc, &WorkbenchDocument::correctionsChanged);

        // One slider drag: three values, one step.
        doc.editCorrection(1, {0.0, 5.0, 0.0}, false);
        doc.editCorrection(1, {0.0, 8.0, 0.0}, false);
        doc.editCorrection(1, {0.0, 10.0, 0.0}, true);
        QCOMPARE(doc.undoStack()->count(), 1);
        QCOMPARE(changed.count(), 3);
        QCOMPARE(doc.settings().corrections.at(1).pitchDeg, 10.0);
        QVERIFY(doc.isModified());
        // The same value again is no edit.
        doc.editCorrection(1, {0.0, 10.0, 0.0}, true);
        QCOMPARE(doc.undoStack()->count(), 1);

        doc.undoStack()->undo();
        QVERIFY(doc.settings().corrections.empty());
        QVERIFY(!doc.isModified()); // back where it was read
        doc.undoStack()->redo();
        QCOMPARE(doc.settings().corrections.at(1).pitchDeg, 10.0);

        doc.editCorrection(3, {4.0, 0.0, 0.0}, true);
        doc.resetCorrections();
        QVERIFY(doc.settings().corrections.empty());
        QCOMPARE(doc.undoStack()->count(), 3);
        doc.undoStack()->undo();
        QCOMPARE(doc.settings().corrections.size(), std::size_t{2});

        doc.setVideoOffset("videos/side.mp4", 300 * kMs);
        QCOMPARE(doc.settings().videoOffsets.at("videos/side.mp4"), 300 * kMs);

        // Another session: its own settings, nothing to undo.
        QTemporaryDir other;
        writeSession(other.path().toStdString());
        doc.open(processed(other.path().toStdString()), other.path());
        QCOMPARE(doc.undoStack()->count(), 0);
        QVERIFY(doc.settings().corrections.empty());
        QVERIFY(!doc.isModified());
    }

    void savingKeepsTheSettingsInTheProcessingFolder()
    {
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        writeSession(folder);
        WorkbenchDocument doc;
        doc.open(processed(folder), dir.path());
        doc.editCorrection(2, {1.0, 2.0, 3.0}, true);
        doc.setVideoOffset("videos/front.mp4", -1400 * kMs);
        QVERIFY(doc.isModified());
        QSignalSpy modified(&doc, &WorkbenchDocument::modifiedChanged);
        doc.save();
        QVERIFY(!doc.isModified());
        QVERIFY(modified.count() >= 1);
        QCOMPARE(MountingSettings::load(MountingSettings::pathIn(folder)).corrections,
                 doc.settings().corrections);
        const auto offsets = VideoSyncSettings::load(VideoSyncSettings::pathIn(folder)).offsets;
        QCOMPARE(offsets.at("videos/front.mp4"), -1400 * kMs);
        QCOMPARE(offsets.at("videos/side.mp4"), 250 * kMs);

        // Read back as the next session opens it.
        WorkbenchDocument again;
        again.open(processed(folder), dir.path());
        QCOMPARE(again.settings().corrections, doc.settings().corrections);
        QCOMPARE(again.settings().videoOffsets, doc.settings().videoOffsets);
    }

    void unreadableSettingsAreSentencesAndTheSessionStillOpens()
    {
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        writeSession(folder);
        std::filesystem::create_directories(folder / "processing");
        std::ofstream(MountingSettings::pathIn(folder)) << R"({"schema_version": 1, "nodes": [)";
        std::ofstream(VideoSyncSettings::pathIn(folder)) << "not json";
        WorkbenchDocument doc;
        const QStringList problems = doc.open(processed(folder), dir.path());
        QCOMPARE(problems.size(), 2);
        QVERIFY2(problems[0].contains("mounting.json"), qPrintable(problems[0]));
        QVERIFY2(problems[1].contains("video-sync.json"), qPrintable(problems[1]));
        QVERIFY(doc.processed() != nullptr);
        QVERIFY(doc.settings().corrections.empty());
        QCOMPARE(doc.settings().videoOffsets.at("videos/front.mp4"), -1500 * kMs);
        QVERIFY(!doc.isModified());
    }
};

QTEST_GUILESS_MAIN(TstWorkbenchDocument)
#include "tst_workbench_document.moc"
