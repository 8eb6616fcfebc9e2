#pragma once
/// @file histogram_dialog.h
/// Curvature-gradient histograms (the paper's equation 5 on the largest plane, Qt Charts) of
/// the raw depth, its ground truth and the output of every loaded correction model (the active
/// one first, the others overlaid for comparison) over the accepted frames,
/// all frames or a range, with mean and standard deviation per series; exportable as PNG, SVG
/// and CSV. The values come from the same functions as `tofmpi metrics` and `tofmpi predict`.

#include "metrics/curvature.h"

#include <QDialog>
#include <QStringList>

#include <array>
#include <atomic>
#include <functional>
#include <memory>
#include <thread>
#include <optional>
#include <vector>

class QChartView;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace tofmpi {
class Recording;
class ReviewProject;
} // namespace tofmpi

namespace tofmpi::gui {

class ModelRunner;

class HistogramDialog : public QDialog {
    Q_OBJECT
public:
    /// `project` and `model` may be null (no accepted-frames choice; no corrected series).
    HistogramDialog(const tofmpi::Recording& recording, const tofmpi::ReviewProject* project,
                    ModelRunner* model, QWidget* parent = nullptr);
    ~HistogramDialog() override;

    enum class Frames { Accepted, All, Range };
    void setFrames(Frames which, int first = 0, int last = -1);
    /// Computes over the chosen frames on a worker thread (progress and Cancel in the dialog)
    /// and waits for it, the dialog staying responsive; false when cancelled.
    bool compute();
    /// Starts the computation and returns; computed() tells when it is done.
    void start();
    /// Stops a running computation after the frame in progress.
    void cancel();
    bool running() const { return worker_.joinable(); } ///< until finish() joins the worker

    /// Values per series: raw, ground truth, then each model's corrected depth (the active model
    /// first; empty when not computed).
    const std::vector<double>& values(int series) const { return values_[std::size_t(series)]; }
    int seriesCount() const { return int(values_.size()); }
    /// "raw", "ground truth", "corrected" (one model) or "corrected by FILE" (several).
    QString seriesName(int series) const;
    tofmpi::Histogram histogramOf(int series) const;
    int failures() const { return failures_; }
    QString summaryText() const;

    bool exportPng(const QString& path) const;
    bool exportSvg(const QString& path) const;
    bool exportCsv(const QString& path) const;

Q_SIGNALS:
    void computed(bool complete);

protected:
    void reject() override;

private:
    void finish(std::vector<std::vector<double>> values, int failures, bool complete);
    void rebuildChart();
    std::vector<int> chosenFrames() const;

    const tofmpi::Recording& recording_;
    const tofmpi::ReviewProject* project_;
    ModelRunner* model_;
    QComboBox* which_ = nullptr;
    QSpinBox* first_ = nullptr;
    QSpinBox* last_ = nullptr;
    QChartView* chart_ = nullptr;
    QLabel* summary_ = nullptr;
    std::vector<std::vector<double>> values_{3};
    QStringList modelNames_; ///< of the corrected series (file names)
    std::vector<int> frames_;
    int failures_ = 0;
    QPushButton* computeButton_ = nullptr;
    QPushButton* cancelButton_ = nullptr;
    QProgressBar* progress_ = nullptr;
    std::thread worker_;
    std::shared_ptr<std::atomic<bool>> cancel_;
    bool lastComplete_ = true;
};

} // namespace tofmpi::gui
