#pragma once

#include "app/SessionDocument.h"

#include <QTableWidget>

namespace inertialab {

/// The Nodes dock: one row per node of the open session with what inspecting its recording
/// found (samples, duration, measured rate, missing and clipped samples) and where its
/// calibration comes from (factory defaults stand out: values may be off by several percent).
class NodeTable : public QTableWidget {
    Q_OBJECT
public:
    explicit NodeTable(QWidget* parent = nullptr);

    void showSession(const SessionDocument& document);
};

} // namespace inertialab
