#include "core/io/CounterClock.h"
#include "tests/support/SyntheticRecording.h"

#include <QtTest>

using namespace inertialab;

class TstCounterClock : public QObject {
    Q_OBJECT
private slots:
    void unwrapsAcrossWrap()
    {
        const std::vector<std::uint16_t> c = {65000, 65535, 120, 775};
        const std::vector<std::int64_t> t = CounterClock::unwrap(c);
        QCOMPARE(t, (std::vector<std::int64_t>{0, 535, 656, 1311}));
    }
    void ticksToNs()
    {
        QCOMPARE(CounterClock::ticksToNs(32768), kNanosPerSecond);
        QCOMPARE(CounterClock::ticksToNs(1), TimeNs(30518)); // 30517.578 rounded
        QCOMPARE(CounterClock::ticksToNs(32768LL * 86400), 86400 * kNanosPerSecond);
    }
    void findsDroppedSamples()
    {
        test::SyntheticRecording rec(50.0, 3, 65000);
        rec.hold({2048, 2048, 2048, 1843, 1843, 1843}, 2.0);
        rec.drop(7);
        rec.hold({2048, 2048, 2048, 1843, 1843, 1843}, 3.0);
        rec.drop(1);
        rec.hold({2048, 2048, 2048, 1843, 1843, 1843}, 1.0);
        const auto gaps = CounterClock::findGaps(rec.stream().counter, 50.0);
        QCOMPARE(gaps.size(), std::size_t(2));
        QCOMPARE(gaps[0].afterSample, std::size_t(99));
        QCOMPARE(gaps[0].missingSamples, std::int64_t(7));
        QCOMPARE(gaps[1].afterSample, std::size_t(249));
        QCOMPARE(gaps[1].missingSamples, std::int64_t(1));
        QVERIFY(std::abs(toSeconds(gaps[0].duration) - 0.16) < 1e-3);
        QCOMPARE(CounterClock::countRepeats(rec.stream().counter), std::size_t(0));
        QCOMPARE(CounterClock::countRepeats({5, 5, 6, 6, 6}), std::size_t(3));
    }
};

QTEST_APPLESS_MAIN(TstCounterClock)
#include "tst_counter_clock.moc"
