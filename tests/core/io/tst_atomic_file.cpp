#include "core/Error.h"
#include "core/io/AtomicFile.h"
#include "core/io/TextFile.h"

#include <QTemporaryDir>
#include <QtTest>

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
    void failsWithFileName()
    {
        try {
            AtomicFile::write("/nonexistent-folder/x/cal.json", "x");
            QFAIL("expected an Error");
        } catch (const Error& e) {
            QVERIFY(QString::fromStdString(e.what()).contains("/nonexistent-folder/x/cal.json"));
        }
    }
};

QTEST_APPLESS_MAIN(TstAtomicFile)
#include "tst_atomic_file.moc"
