#pragma once
/// @file model_scanner.h
/// The studio's model scan (review/model_scan.h) in the background (background_scan.h): the
/// active model's error against the ground truth of every frame the project holds none for
/// (or one made with other parameters), for the triage table's "Model" column. The thread,
/// and the model's thread team it starts, run at idle priority and beside the preview's
/// forward passes, never holding them up. Results arrive on the GUI thread, one signal per
/// frame. A cancelled scan ends after its forward pass in progress, holding its own
/// references to the recording and the model.

#include "background_scan.h"

#include "review/model_scan.h"

#include <memory>
#include <string>
#include <vector>

namespace tofmpi::gui {

class ModelScanner : public BackgroundScan {
    Q_OBJECT
public:
    explicit ModelScanner(QObject* parent = nullptr);

    /// Measures `items` of `recording` with `correct`, the model kept under `model`
    /// (ModelRunner::modelKey). A running scan is cancelled first.
    void start(std::shared_ptr<const tofmpi::Recording> recording, std::vector<tofmpi::QualityScanItem> items,
               tofmpi::FrameCorrector correct, const std::string& model);

Q_SIGNALS:
    void frameMeasured(int frame, const tofmpi::ModelError& error);
    /// The scan ended by itself (not when cancel() was called).
    void finished(const tofmpi::ModelScanReport& report);
};

} // namespace tofmpi::gui
