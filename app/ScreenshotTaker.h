#pragma once

#include <QObject>
#include <QString>

#include <optional>

namespace inertialab {

class MainWindow;

/// `--screenshot FILE [--time SECONDS]`: waits until the window has painted (and the session,
/// if one was given, has loaded or failed and its body has been computed), puts the cursor at
/// the time (seconds from the session's start), renders the whole window to a PNG and quits
/// the application with exit code 0, or 1 when the session failed or the file could not be
/// written.
class ScreenshotTaker : public QObject {
    Q_OBJECT
public:
    ScreenshotTaker(MainWindow* window, QString file, bool waitForSession,
                    std::optional<double> timeS = std::nullopt);

private:
    void settle();
    void capture();

    MainWindow* window_;
    QString file_;
    std::optional<double> timeS_;
    bool sessionFailed_ = false;
    int videoWaitMs_ = 0;
};

} // namespace inertialab
