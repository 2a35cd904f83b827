// IsolatedCall: work in a child process, whose crash is the caller's error, not its end.
#include "core/io/IsolatedCall.h"

#include <QtTest>

#include <csignal>
#include <string>

using namespace inertialab;

class TstIsolatedCall : public QObject {
    Q_OBJECT
private slots:
    void theChildsBytesReachTheParent()
    {
        const std::string big(3'000'000, 'x'); // larger than a pipe holds at once
        const IsolatedCall::Outcome out = IsolatedCall::run([&] { return big + "end"; });
        QVERIFY(out.completed);
        QCOMPARE(out.signal, 0);
        QCOMPARE(out.bytes.size(), big.size() + 3);
        QCOMPARE(out.bytes.substr(big.size()), std::string("end"));
    }

    void aCrashInTheChildIsAnOutcome()
    {
        const IsolatedCall::Outcome out = IsolatedCall::run([]() -> std::string {
            std::signal(SIGSEGV, SIG_DFL); // (sanitizers catch it otherwise, and exit)
            std::raise(SIGSEGV);
            return "never";
        });
        QVERIFY(!out.completed);
        QCOMPARE(out.signal, SIGSEGV);
        QVERIFY(out.bytes.empty());
    }

    void aChildThatDiesMidMessageIsNotCompleted()
    {
        // It exits before its work returns: nothing, or too little, was sent.
        const IsolatedCall::Outcome out = IsolatedCall::run([]() -> std::string { std::_Exit(0); });
        QVERIFY(!out.completed);
        QCOMPARE(out.signal, 0);
    }
};

QTEST_GUILESS_MAIN(TstIsolatedCall)
#include "tst_isolated_call.moc"
