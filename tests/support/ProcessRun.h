#pragma once

#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace inertialab::test {

/// What a program run by a test said and returned (-1: it crashed or timed out).
struct ProcessRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
};

/// Runs `program` to its end (at most `timeoutMs`). `mesaDraws`: it renders with Mesa, whose
/// allocations LeakSanitizer cannot attribute (tests/CMakeLists.txt), so its leak checks are
/// off; the test process keeps its own.
inline ProcessRun runProcess(const QString& program, const QStringList& args, bool mesaDraws,
                             int timeoutMs = 600000)
{
    QProcess p;
    if (mesaDraws) {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert("ASAN_OPTIONS", "detect_leaks=0:abort_on_error=1");
        p.setProcessEnvironment(env);
    }
    p.start(program, args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        return {};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

} // namespace inertialab::test
