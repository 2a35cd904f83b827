// TimeAxis: the pixel <-> time mapping the annotation track and the phase strip share.
#include "widgets/TimeAxis.h"

#include <QtTest>

using namespace inertialab;

class TstTimeAxis : public QObject {
    Q_OBJECT
private slots:
    void mapsTheViewOntoTheWidth()
    {
        // 10 s to 20 s across 1000 px: 100 px per second.
        const TimeAxis axis{{10 * kNanosPerSecond, 20 * kNanosPerSecond}, 1000.0};
        QCOMPARE(axis.xOf(10 * kNanosPerSecond), 0.0);
        QCOMPARE(axis.xOf(20 * kNanosPerSecond), 1000.0);
        QCOMPARE(axis.xOf(12'500'000'000), 250.0);
        QCOMPARE(axis.xOf(5 * kNanosPerSecond), -500.0); // left of the view: left of the widget
        QCOMPARE(axis.timeAt(250.0), TimeNs{12'500'000'000});
        // Clicks beyond either edge land on the view's ends.
        QCOMPARE(axis.timeAt(-30.0), 10 * kNanosPerSecond);
        QCOMPARE(axis.timeAt(1e6), 20 * kNanosPerSecond);
    }

    void timeAtUndoesXOfToTheNanosecond()
    {
        const TimeAxis axis{{-1'500'000'000, 98'765'432'109}, 1917.0};
        for (TimeNs t = axis.view.begin; t <= axis.view.end; t += 7'777'777'777) {
            const TimeNs back = axis.timeAt(axis.xOf(t));
            QVERIFY2(std::abs(back - t) <= 1, qPrintable(QString::number(back - t)));
        }
    }

    void anEmptyViewOrWidthIsHarmless()
    {
        const TimeAxis empty{{5, 5}, 800.0};
        QCOMPARE(empty.xOf(123), 0.0);
        QCOMPARE(empty.timeAt(400.0), TimeNs{5});
        const TimeAxis narrow{{0, kNanosPerSecond}, 0.0};
        QCOMPARE(narrow.timeAt(10.0), TimeNs{0});
    }
};

QTEST_APPLESS_MAIN(TstTimeAxis)
#include "tst_time_axis.moc"
