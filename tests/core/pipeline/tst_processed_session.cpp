// The pipeline's door (ProcessedSession): opening writes nothing, gives what the synchronizer
// gives by hand, keeps a session whose synchronization fails open with the reason, and stops
// when cancelled.
#include "core/Error.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <map>

using namespace inertialab;

namespace {

/// Every file under `folder` with its size and modification time.
std::map<std::string, std::pair<std::uintmax_t, std::filesystem::file_time_type>>
listing(const std::filesystem::path& folder)
{
    std::map<std::string, std::pair<std::uintmax_t, std::filesystem::file_time_type>> out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(folder)) {
        out[e.path().string()] = {e.is_regular_file() ? e.file_size() : 0, e.last_write_time()};
    }
    return out;
}

} // namespace

class TstProcessedSession : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::filesystem::path session_;

private slots:
    void initTestCase()
    {
        SimulationOptions o;
        o.adl = 6;
        o.seed = 3;
        o.repetitions = 2;
        session_ = dir_.filePath("adl6").toStdString();
        SessionSimulator(o).write(session_);
    }

    void openingWritesNothing()
    {
        const auto before = listing(session_);
        const ProcessedSession p = ProcessedSession::open(session_);
        QVERIFY(p.synced != nullptr);
        QVERIFY(listing(session_) == before);
        QVERIFY(!std::filesystem::exists(session_ / "processing"));
    }

    void givesWhatTheSynchronizerGivesByHand()
    {
        const ProcessedSession p = ProcessedSession::open(session_);
        const Session session = Session::open(session_);
        const SynchronizedSession byHand =
            SessionSynchronizer({}, 50.0).run(SessionSynchronizer::inputsOf(session));
        const SynchronizedSession& synced = p.requireSynced();
        QCOMPARE(synced.nodes.size(), byHand.nodes.size());
        for (std::size_t i = 0; i < synced.nodes.size(); ++i) {
            QCOMPARE(synced.nodes[i].stream.size(), byHand.nodes[i].stream.size());
            QCOMPARE(synced.report.nodes[i].delaySamples, byHand.report.nodes[i].delaySamples);
            for (std::size_t k = 0; k < synced.nodes[i].stream.size(); k += 97) {
                QCOMPARE(synced.nodes[i].stream.gyr[k], byHand.nodes[i].stream.gyr[k]);
                QCOMPARE(synced.nodes[i].stream.acc[k], byHand.nodes[i].stream.acc[k]);
            }
        }
        QVERIFY(p.calibrated.empty()); // the synchronized streams replace them
        QCOMPARE(p.inspections.size(), std::size_t{10});
        QCOMPARE(p.range.begin, synced.nodes.front().stream.time.front());
    }

    void aSessionThatCannotBeSynchronizedStillOpens()
    {
        // Node 8 replaced by a recording of a unit lying still: it never moves while the
        // others do, so it cannot be synchronized. The session opens on its own clocks.
        const std::filesystem::path folder = dir_.filePath("still-node").toStdString();
        std::filesystem::copy(session_, folder, std::filesystem::copy_options::recursive);
        SessionSimulator::writeStaticRecording(folder / "nodes" / "node8.csv", 60.0,
                                               NodeErrorModel::ideal(), 1);
        const ProcessedSession p = ProcessedSession::open(folder);
        QVERIFY(p.synced == nullptr);
        QVERIFY2(p.syncError.find("never moves") != std::string::npos, p.syncError.c_str());
        QCOMPARE(p.calibrated.size(), std::size_t{10});
        QCOMPARE(p.stream(7).size(), p.calibrated[7].size());
        bool named = false;
        for (const std::string& w : p.warnings) {
            named = named || w.rfind("not synchronized: ", 0) == 0;
        }
        QVERIFY(named);
        try {
            p.requireSynced();
            QFAIL("requireSynced returned without a synchronized session");
        } catch (const SyncError& e) {
            QCOMPARE(e.file(), std::filesystem::path("nodes/node8.csv"));
        }
    }

    void cancellingStops()
    {
        std::atomic<bool> cancel{true};
        QVERIFY_THROWS_EXCEPTION(ProcessedSession::Cancelled,
                                 ProcessedSession::open(session_, {}, {}, &cancel));
    }
};

QTEST_GUILESS_MAIN(TstProcessedSession)
#include "tst_processed_session.moc"
