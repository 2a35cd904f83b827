#include "core/Time.h"

#include <QtTest>

using namespace inertialab;

class TstTime : public QObject {
    Q_OBJECT
private slots:
    void format_data()
    {
        QTest::addColumn<qint64>("ns");
        QTest::addColumn<QString>("text");
        QTest::newRow("zero") << qint64(0) << "0:00.000";
        QTest::newRow("rounds half up") << qint64(1'500'000) << "0:00.002";
        QTest::newRow("rounds down") << qint64(1'499'600) << "0:00.001";
        QTest::newRow("minutes") << qint64(83'456'000'000) << "1:23.456";
        QTest::newRow("hours") << qint64(3'723'004'000'000) << "1:02:03.004";
        QTest::newRow("negative") << qint64(-1'500'000'000) << "-0:01.500";
        QTest::newRow("24 h") << qint64(86'400) * kNanosPerSecond << "24:00:00.000";
    }
    void format()
    {
        QFETCH(qint64, ns);
        QFETCH(QString, text);
        QCOMPARE(QString::fromStdString(formatTime(ns)), text);
    }
    void range()
    {
        const TimeRange r{10, 20};
        QCOMPARE(r.duration(), TimeNs(10));
        QVERIFY(r.contains(10));
        QVERIFY(!r.contains(20));
        QVERIFY(TimeRange{}.isEmpty());
    }
};

QTEST_APPLESS_MAIN(TstTime)
#include "tst_time.moc"
