#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/NewFolder.h"
#include "core/io/TextFile.h"

#include <QTemporaryDir>
#include <QtTest>

#include <chrono>
#include <fstream>
#include <sys/stat.h>

using namespace inertialab;

class TstAtomicFile : public QObject {
    Q_OBJECT
private slots:
    void replacesWholeFileAndLeavesNoTemporary()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = dir.filePath("cal.json").toStdString();
        AtomicFile::write(file, "first version, longer than the second\n");
        AtomicFile::write(file, "second\n");
        QCOMPARE(TextFile::readAll(file), std::string("second\n"));
        int entries = 0;
        for ([[maybe_unused]] const auto& e :
             std::filesystem::directory_iterator(dir.path().toStdString())) {
            ++entries;
        }
        QCOMPARE(entries, 1);
    }
    void staleTemporariesOfAKilledSaveAreRemoved()
    {
        // Issue 22: a save killed between write and rename left .annotations.json.tmp-* for
        // good. The next save removes those unwritten for 10 minutes, and no others: a fresh
        // one may be another process's save in progress.
        QTemporaryDir dir;
        const std::filesystem::path folder = dir.path().toStdString();
        const auto old = std::filesystem::file_time_type::clock::now() - std::chrono::hours(1);
        for (const char* name :
             {".annotations.json.tmp-1", ".annotations.json.tmp-2", ".mounting.json.tmp-3"}) {
            std::ofstream(folder / name) << "{\"half\": ";
        }
        std::filesystem::last_write_time(folder / ".annotations.json.tmp-1", old);
        std::filesystem::last_write_time(folder / ".mounting.json.tmp-3", old);
        AtomicFile::write(folder / "annotations.json", "{}\n");
        QVERIFY(!std::filesystem::exists(folder / ".annotations.json.tmp-1"));
        QVERIFY(std::filesystem::exists(folder / ".annotations.json.tmp-2"));
        QVERIFY(std::filesystem::exists(folder / ".mounting.json.tmp-3"));
        QCOMPARE(TextFile::readAll(folder / "annotations.json"), std::string("{}\n"));
    }

    void failsWithFileName()
    {
        try {
            AtomicFile::write("/nonexistent-folder/x/cal.json", "x");
            QFAIL("expected an Error");
        } catch (const Error& e) {
            QVERIFY(QString::fromStdString(e.what()).contains("/nonexistent-folder/x/cal.json"));
        }
    }
    void refusesTargetsThatAreNotFiles()
    {
        // Issue 22: as root, `calibrate ... -o /dev/full` replaced the device node with JSON.
        QTemporaryDir dir;
        const std::filesystem::path fifo = dir.filePath("pipe").toStdString();
        QCOMPARE(::mkfifo(fifo.c_str(), 0644), 0);
        const std::filesystem::path folder = dir.filePath("folder").toStdString();
        std::filesystem::create_directory(folder);
        // (Not /dev/null itself: as root, a regression would replace it.)
        for (const std::filesystem::path& target : {fifo, folder}) {
            try {
                AtomicFile::write(target, "x");
                QFAIL(qPrintable(QString::fromStdString(target.string()) + " was replaced"));
            } catch (const Error& e) {
                QVERIFY2(QString::fromStdString(e.what()).contains(
                             QString::fromStdString(target.string())),
                         e.what());
            }
        }
        QVERIFY(std::filesystem::is_fifo(fifo));
        QVERIFY(std::filesystem::is_directory(folder));
        QVERIFY_THROWS_EXCEPTION(Error, AtomicFile::temporaryFor(fifo)); // videos too
    }

    void aNewFolderIsWholeOrNotThere()
    {
        // Issue 22: a failing `simulate --bvh` left a half-written session, and `simulate -o`
        // over an existing session overwrote its files.
        QTemporaryDir dir;
        const std::filesystem::path target = dir.filePath("session").toStdString();
        {
            NewFolder f(target);
            std::ofstream(f.path() / "half.csv") << "1,2\n";
            QVERIFY(!std::filesystem::exists(target));
        } // not committed: an error went past
        QVERIFY(!std::filesystem::exists(target));
        QVERIFY(std::filesystem::is_empty(dir.path().toStdString())); // no temporary left
        {
            NewFolder f(target);
            std::ofstream(f.path() / "whole.csv") << "1,2\n";
            f.commit();
        }
        QVERIFY(std::filesystem::exists(target / "whole.csv"));
        try {
            NewFolder again(target);
            QFAIL("a folder with files in it was taken as a new one");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).contains("not empty"), e.what());
        }
        const std::filesystem::path empty = dir.filePath("empty").toStdString();
        std::filesystem::create_directory(empty);
        NewFolder intoEmpty(empty);
        std::ofstream(intoEmpty.path() / "a.csv") << "x\n";
        intoEmpty.commit();
        QVERIFY(std::filesystem::exists(empty / "a.csv"));
    }
};

QTEST_APPLESS_MAIN(TstAtomicFile)
#include "tst_atomic_file.moc"
