// ADL repetitions proposed from the rests between them (RepetitionSegmenter,
// AnnotationProposals), against the simulated ground truth's repetitions.
#include "core/annotate/AnnotationProposals.h"
#include "core/annotate/AnnotationSet.h"
#include "core/simulate/GroundTruth.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/Session.h"
#include "core/simulate/SessionSimulator.h"
#include "core/sync/SessionSynchronizer.h"

#include <QTemporaryDir>
#include <QtTest>

using namespace inertialab;

class TstRepetitions : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;

private slots:
    void oneProposalPerRepetition_data()
    {
        QTest::addColumn<int>("adl");
        for (int adl = 1; adl <= 9; ++adl) {
            QTest::newRow(qPrintable(QString("ADL %1").arg(adl))) << adl;
        }
    }
    void oneProposalPerRepetition()
    {
        QFETCH(int, adl);
        SimulationOptions o;
        o.adl = adl;
        o.seed = 6;
        const std::filesystem::path folder = dir_.filePath(QString("adl%1").arg(adl)).toStdString();
        SessionSimulator(o).write(folder);
        const ProcessedSession processed = ProcessedSession::open(folder);
        const Session& session = processed.session;
        const SynchronizedSession& synced = processed.requireSynced();
        const std::vector<Annotation> proposed = AnnotationProposals::repetitions(session, synced);

        // The truth: what lies between the phases labelled "still" (lead-in, end) and "rest".
        const GroundTruth truth = GroundTruth::load(folder);
        const TimeNs origin = synced.report.commonBeginTime();
        std::vector<TimeRange> reps;
        bool inRep = false;
        for (const GroundTruthPhase& p : truth.phases()) {
            const bool pause = p.label == "still" || p.label == "rest";
            const TimeNs b = std::llround(p.beginS * 1e9) - origin;
            const TimeNs e = std::llround(p.endS * 1e9) - origin;
            if (!pause && !inRep) {
                reps.push_back({b, e});
            } else if (!pause) {
                reps.back().end = e;
            }
            inRep = !pause;
        }
        QCOMPARE(reps.size(), std::size_t{5});
        QCOMPARE(proposed.size(), reps.size());
        for (std::size_t k = 0; k < reps.size(); ++k) {
            // Stillness is judged at 10 deg/s, so a proposal starts a little after the true
            // movement and ends a little before it.
            const double beginOff = toSeconds(proposed[k].begin - reps[k].begin);
            const double endOff = toSeconds(proposed[k].end - reps[k].end);
            QVERIFY2(std::abs(beginOff) < 0.6 && std::abs(endOff) < 0.6,
                     qPrintable(QString("repetition %1: begin %2 s, end %3 s off")
                                    .arg(k + 1)
                                    .arg(beginOff)
                                    .arg(endOff)));
            QCOMPARE(QString::fromStdString(proposed[k].label), QString("ADL %1").arg(adl));
        }
        // They are annotations a set accepts as they are.
        AnnotationSet set;
        for (const Annotation& a : proposed) {
            set.add(a);
        }
        QCOMPARE(set.tiers(), std::vector<std::string>{AnnotationProposals::kRepetitionTier});
    }
};

QTEST_GUILESS_MAIN(TstRepetitions)
#include "tst_repetitions.moc"
