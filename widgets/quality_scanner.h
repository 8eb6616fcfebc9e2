#pragma once
/// @file quality_scanner.h
/// The studio's quality scan (review/quality_scan.h) in the background (background_scan.h):
/// the ground-truth summary of every frame the project lacks (or holds for other parameters),
/// for the triage table. Its workers run at idle priority, so that the live preview of the
/// frame on screen keeps its cores. Results arrive on the GUI thread, one signal per frame.

#include "background_scan.h"

#include "review/quality_scan.h"

#include <memory>
#include <vector>

namespace tofmpi::gui {

class QualityScanner : public BackgroundScan {
    Q_OBJECT
public:
    explicit QualityScanner(QObject* parent = nullptr);

    /// Scans `items` of `recording`. A running scan is cancelled first.
    void start(std::shared_ptr<const tofmpi::Recording> recording, std::vector<tofmpi::QualityScanItem> items,
               int jobs = 2);

Q_SIGNALS:
    void frameScanned(int frame, const tofmpi::ResultSummary& summary);
    /// The scan ended by itself (not when cancel() was called).
    void finished(const tofmpi::QualityScanReport& report);
};

} // namespace tofmpi::gui
