// The result cache (docs/cache.md): a pose computed once is read back from processing/cache/
// with identical numbers; a damaged, foreign or stale cache file is a miss, never an error or a
// wrong result; a changed raw file invalidates what was computed from it.
#include "core/pipeline/CacheFile.h"
#include "core/pipeline/ProcessedSession.h"
#include "core/session/ProcessingFolder.h"
#include "core/simulate/SessionSimulator.h"

#include <QTemporaryDir>
#include <QtTest>

#include <fstream>
#include <functional>
#include <sstream>

using namespace inertialab;

namespace {

std::string bytesOf(const std::filesystem::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeBytes(const std::filesystem::path& file, const std::string& bytes)
{
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
}

/// Bit for bit: the same segment orientations, hip, joints and mounts in every frame.
bool identical(const SessionPose& a, const SessionPose& b)
{
    if (a.pose.size() != b.pose.size() || a.mounts.size() != b.mounts.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.pose.size(); ++i) {
        if (a.pose.poses[i].root != b.pose.poses[i].root) {
            return false;
        }
        for (std::size_t s = 0; s < kSegmentCount; ++s) {
            if (a.pose.poses[i].orientation[s].coeffs() !=
                    b.pose.poses[i].orientation[s].coeffs() ||
                a.pose.joints[i][s] != b.pose.joints[i][s]) {
                return false;
            }
        }
    }
    for (std::size_t k = 0; k < a.mounts.size(); ++k) {
        if (a.mounts[k].coeffs() != b.mounts[k].coeffs()) {
            return false;
        }
    }
    return true;
}

} // namespace

class TstResultCache : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    std::filesystem::path original_;
    std::shared_ptr<const SessionPose> reference_; ///< computed without any cache
    int copies_ = 0;

    /// A fresh copy of the simulated session, without a cache.
    std::filesystem::path copy()
    {
        const std::filesystem::path to =
            dir_.filePath(QString("copy%1").arg(++copies_)).toStdString();
        std::filesystem::copy(original_, to, std::filesystem::copy_options::recursive);
        return to;
    }

    static std::filesystem::path smootherFile(const std::filesystem::path& session)
    {
        return ProcessingFolder::cacheIn(session) / "smoother.bin";
    }

    /// Opens `session` and computes the default pose; `from` says where its orientations
    /// came from.
    static std::shared_ptr<const SessionPose> poseOf(const std::filesystem::path& session,
                                                     ResultCache::From& from)
    {
        const ProcessedSession p = ProcessedSession::open(session);
        return p.pose({}, &from);
    }

private slots:
    void initTestCase()
    {
        SimulationOptions o;
        o.adl = 2;
        o.seed = 5;
        o.repetitions = 1;
        original_ = dir_.filePath("adl2").toStdString();
        SessionSimulator(o).write(original_);
        const ProcessedSession p = ProcessedSession::open(original_, {}, {}, nullptr, false);
        reference_ = std::make_shared<const SessionPose>(
            SessionPose::run(p.requireSynced(), p.session.manifest(), {}));
        QVERIFY(!std::filesystem::exists(ProcessingFolder::of(original_)));
    }

    void aPoseIsComputedOnceThenReadBackIdentically()
    {
        const std::filesystem::path session = copy();
        ResultCache::From from{};
        const ProcessedSession p = ProcessedSession::open(session);
        const auto first = p.pose({}, &from);
        QVERIFY(from == ResultCache::From::Computed);
        QVERIFY(identical(*first, *reference_));
        QVERIFY(std::filesystem::exists(smootherFile(session)));
        // Asked again in the same session: the very same object, from memory.
        QVERIFY(p.pose({}, &from) == first);
        QVERIFY(from == ResultCache::From::Memory);
        // Opened again: the orientations from disk, the body step again, the same numbers.
        const auto again = poseOf(session, from);
        QVERIFY(from == ResultCache::From::Disk);
        QVERIFY(identical(*again, *reference_));
    }

    void otherOptionsReuseTheOrientationsOnly()
    {
        const std::filesystem::path session = copy();
        const ProcessedSession p = ProcessedSession::open(session);
        ResultCache::From from{};
        (void)p.pose({}, &from);
        SessionPoseOptions corrected;
        corrected.corrections[3] = MountingCorrection{0.0, 10.0, 0.0};
        corrected.root = RootMotion::FootContact;
        const auto c = p.pose(corrected, &from);
        QVERIFY(from == ResultCache::From::Memory); // the orientations; the body step ran
        const SessionPose direct =
            SessionPose::run(p.requireSynced(), p.session.manifest(), corrected);
        QVERIFY(identical(*c, direct));
        QVERIFY(!identical(*c, *reference_));
    }

    void damagedOrForeignFilesAreIgnoredAndRebuilt_data()
    {
        QTest::addColumn<int>("damage");
        QTest::newRow("empty") << 0;
        QTest::newRow("truncated to a few bytes") << 1;
        QTest::newRow("truncated by half") << 2;
        QTest::newRow("one bit flipped") << 3;
        QTest::newRow("last byte flipped") << 4;
        QTest::newRow("written by another version") << 5;
        QTest::newRow("another session's") << 6;
        QTest::newRow("not a cache file") << 7;
    }

    void damagedOrForeignFilesAreIgnoredAndRebuilt()
    {
        QFETCH(int, damage);
        const std::filesystem::path session = copy();
        ResultCache::From from{};
        (void)poseOf(session, from);
        const std::filesystem::path file = smootherFile(session);
        std::string bytes = bytesOf(file);
        QVERIFY(bytes.size() > 1000);
        const ProcessedSession p = ProcessedSession::open(session, {}, {}, nullptr, false);
        const std::string key = p.orientationKey("smoother");
        switch (damage) {
        case 0: bytes.clear(); break;
        case 1: bytes.resize(5); break;
        case 2: bytes.resize(bytes.size() / 2); break;
        case 3: bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x10); break;
        case 4: bytes.back() = static_cast<char>(bytes.back() ^ 0x01); break;
        case 5:
        case 6: {
            // Well formed, checksum and all, but for another key: what another version of
            // the code, or a cache copied from another session, leaves.
            std::string other = key;
            const std::string part = damage == 5 ? "code=" : "input=";
            other.insert(other.find(part) + part.size(), "x");
            CacheFile::write(file, other, p.pose({})->orientations);
            bytes = bytesOf(file);
            break;
        }
        default: bytes = std::string(bytes.size(), 'z');
        }
        writeBytes(file, bytes);
        QVERIFY(!CacheFile::read(file, key).has_value());
        const auto rebuilt = poseOf(session, from);
        QVERIFY(from == ResultCache::From::Computed);
        QVERIFY(identical(*rebuilt, *reference_));
        // ... and written again, whole: the next opening reads it.
        QVERIFY(CacheFile::read(file, key).has_value());
        (void)poseOf(session, from);
        QVERIFY(from == ResultCache::From::Disk);
    }

    void aChangedRawFileInvalidatesTheCache()
    {
        const std::filesystem::path session = copy();
        ResultCache::From from{};
        (void)poseOf(session, from);
        // One gyroscope reading of node 3, a little past the middle, changed by one count.
        const std::filesystem::path csv = session / "nodes" / "node3.csv";
        std::string text = bytesOf(csv);
        std::size_t line = text.find('\n', text.size() / 2) + 1;
        const std::size_t end = text.find('\n', line);
        std::string row = text.substr(line, end - line);
        const std::size_t lastComma = row.rfind(',');
        const long value = std::stol(row.substr(lastComma + 1));
        row = row.substr(0, lastComma + 1) + std::to_string(value + 1);
        text.replace(line, end - line, row);
        writeBytes(csv, text);
        const auto changed = poseOf(session, from);
        QVERIFY(from == ResultCache::From::Computed);
        const ProcessedSession p = ProcessedSession::open(session, {}, {}, nullptr, false);
        QVERIFY(identical(*changed, SessionPose::run(p.requireSynced(), p.session.manifest(), {})));
    }

    void deletingTheCacheLosesNothing()
    {
        const std::filesystem::path session = copy();
        ResultCache::From from{};
        (void)poseOf(session, from);
        std::filesystem::remove_all(ProcessingFolder::cacheIn(session));
        const auto again = poseOf(session, from);
        QVERIFY(from == ResultCache::From::Computed);
        QVERIFY(identical(*again, *reference_));
    }

    void withoutTheDiskCacheNothingIsWritten()
    {
        const std::filesystem::path session = copy();
        const ProcessedSession p = ProcessedSession::open(session, {}, {}, nullptr, false);
        QVERIFY(identical(*p.pose({}), *reference_));
        QVERIFY(!std::filesystem::exists(ProcessingFolder::of(session)));
    }

    void aCacheThatCannotBeWrittenIsNotAnError()
    {
        // processing/cache is a file here, so no cache file can be written under it.
        const std::filesystem::path session = copy();
        std::filesystem::create_directories(ProcessingFolder::of(session));
        writeBytes(ProcessingFolder::cacheIn(session), "in the way");
        const ProcessedSession p = ProcessedSession::open(session);
        ResultCache::From from{};
        QVERIFY(identical(*p.pose({}, &from), *reference_));
        QVERIFY(from == ResultCache::From::Computed);
        QVERIFY(!p.cache->writeError().empty());
    }

    void aCacheFileRoundTrips()
    {
        CacheFile::Tracks tracks(3);
        for (std::size_t k = 0; k < tracks.size(); ++k) {
            for (int i = 0; i < 7 * static_cast<int>(k + 1); ++i) {
                tracks[k].push_back(Eigen::Quaterniond(Eigen::AngleAxisd(
                    0.1 * i + static_cast<double>(k), Eigen::Vector3d(1, 2, 3).normalized())));
            }
        }
        const std::filesystem::path file = dir_.filePath("round/trip.bin").toStdString();
        CacheFile::write(file, "the key", tracks);
        const auto back = CacheFile::read(file, "the key");
        QVERIFY(back.has_value());
        QCOMPARE(back->size(), tracks.size());
        for (std::size_t k = 0; k < tracks.size(); ++k) {
            QCOMPARE((*back)[k].size(), tracks[k].size());
            for (std::size_t i = 0; i < tracks[k].size(); ++i) {
                QVERIFY((*back)[k][i].coeffs() == tracks[k][i].coeffs());
            }
        }
        QVERIFY(!CacheFile::read(file, "the ke").has_value());
        QVERIFY(!CacheFile::read(file, "another key").has_value());
        QVERIFY(!CacheFile::read(dir_.filePath("round/none.bin").toStdString(), "the key"));
    }
};

QTEST_GUILESS_MAIN(TstResultCache)
#include "tst_result_cache.moc"
