#pragma once
/// @file model_scanner.h
/// The studio's model scan (review/model_scan.h) on a background thread: the active model's
/// error against the ground truth of every frame the project holds none for (or one made
/// with other parameters), for the triage table's "Model" column. The thread, and the
/// model's thread team it starts, run at idle priority and beside the preview's forward
/// passes, never holding them up. Results arrive on the GUI thread, one signal per frame; a
/// scan that was cancelled or replaced delivers nothing more, and the GUI thread never waits
/// for it (a cancelled scan ends after its forward pass in progress, holding its own
/// references to the recording and the model).

#include "review/model_scan.h"

#include <QObject>
#include <QString>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace tofmpi::gui {

class ModelScanner : public QObject {
    Q_OBJECT
public:
    explicit ModelScanner(QObject* parent = nullptr);
    ~ModelScanner() override;

    /// Measures `items` of `recording` with `correct`, the model of fingerprint `model`. A
    /// running scan is cancelled first.
    void start(std::shared_ptr<const tofmpi::Recording> recording, std::vector<tofmpi::QualityScanItem> items,
               tofmpi::FrameCorrector correct, const std::string& model);
    /// Stops the scan (nothing is delivered after this returns).
    void cancel();
    bool running() const { return running_; }
    int total() const { return total_; }
    int done() const { return done_; }
    /// The fingerprint of the model being measured ("" when none).
    const std::string& model() const { return model_; }

    struct Channel;

Q_SIGNALS:
    void frameMeasured(int frame, const tofmpi::ModelError& error);
    void progress(int done, int total);
    /// The scan ended by itself (not when cancel() was called).
    void finished(const tofmpi::ModelScanReport& report);
    void runningChanged(bool running);

private:
    std::shared_ptr<Channel> channel_;
    std::shared_ptr<std::atomic<bool>> stop_;
    std::uint64_t generation_ = 0;
    bool running_ = false;
    int total_ = 0, done_ = 0;
    std::string model_;
};

} // namespace tofmpi::gui
