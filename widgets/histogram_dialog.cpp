#include "histogram_dialog.h"

#include "model_runner.h"

#include "common/error.h"
#include "groundtruth/groundtruth.h"
#include "io/recording.h"
#include "metrics/frame_curvature.h"
#include "metrics/histogram_plot.h"
#include "review/project.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QEventLoop>
#include <QMetaObject>
#include <QProgressBar>
#include <QCoreApplication>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QSpinBox>
#include <QSvgGenerator>
#include <QTextStream>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>

namespace tofmpi::gui {

namespace {
constexpr int kBins = 10;
const char* const kSeriesNames[3] = {QT_TRANSLATE_NOOP("HistogramDialog", "raw"),
                                     QT_TRANSLATE_NOOP("HistogramDialog", "ground truth"),
                                     QT_TRANSLATE_NOOP("HistogramDialog", "corrected")};
const char* const kCsvNames[3] = {"raw", "ground_truth", "corrected"};
} // namespace

HistogramDialog::HistogramDialog(const tofmpi::Recording& recording, const tofmpi::ReviewProject* project,
                                 ModelRunner* model, QWidget* parent)
    : QDialog(parent), recording_(recording), project_(project), model_(model)
{
    setWindowTitle(tr("Curvature-gradient histograms"));
    auto* layout = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    which_ = new QComboBox(this);
    which_->addItem(tr("Accepted frames"), int(Frames::Accepted));
    which_->addItem(tr("All frames"), int(Frames::All));
    which_->addItem(tr("Range"), int(Frames::Range));
    if (!project_)
        which_->setCurrentIndex(1);
    first_ = new QSpinBox(this);
    last_ = new QSpinBox(this);
    first_->setRange(0, std::max(0, recording_.frameCount() - 1));
    last_->setRange(0, std::max(0, recording_.frameCount() - 1));
    last_->setValue(recording_.frameCount() - 1);
    computeButton_ = new QPushButton(tr("Compute"), this);
    progress_ = new QProgressBar(this);
    progress_->setMaximumWidth(160);
    progress_->hide();
    cancelButton_ = new QPushButton(tr("Cancel"), this);
    cancelButton_->hide();
    top->addWidget(new QLabel(tr("Frames"), this));
    top->addWidget(which_);
    top->addWidget(first_);
    top->addWidget(new QLabel(QStringLiteral("\u2013"), this));
    top->addWidget(last_);
    top->addWidget(computeButton_);
    top->addWidget(progress_);
    top->addWidget(cancelButton_);
    top->addStretch(1);
    layout->addLayout(top);
    auto* definition = new QLabel(tr("Each frame is measured on its ground truth's floor pixels, the same pixels for "
                                     "raw, ground truth and corrected, in their least-squares plane."),
                                  this);
    definition->setWordWrap(true);
    layout->addWidget(definition);
    chart_ = new QChartView(this);
    chart_->setRenderHint(QPainter::Antialiasing);
    chart_->setMinimumSize(640, 380);
    layout->addWidget(chart_, 1);
    summary_ = new QLabel(this);
    summary_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    summary_->setMinimumHeight(4 * summary_->fontMetrics().height() + 6);
    summary_->setAlignment(Qt::AlignLeft | Qt::AlignTop);
    layout->addWidget(summary_);
    auto* buttons = new QHBoxLayout;
    for (const auto& [label, kind] : {std::pair{tr("Save PNG..."), 0}, std::pair{tr("Save SVG..."), 1},
                                      std::pair{tr("Save CSV..."), 2}}) {
        auto* b = new QPushButton(label, this);
        buttons->addWidget(b);
        connect(b, &QPushButton::clicked, this, [this, kind = kind] {
            const QString filter = kind == 0 ? tr("PNG (*.png)") : kind == 1 ? tr("SVG (*.svg)") : tr("CSV (*.csv)");
            const QString path = QFileDialog::getSaveFileName(this, tr("Save the histograms"), QString(), filter);
            if (!path.isEmpty())
                kind == 0 ? exportPng(path) : kind == 1 ? exportSvg(path) : exportCsv(path);
        });
    }
    buttons->addStretch(1);
    auto* close = new QPushButton(tr("Close"), this);
    connect(close, &QPushButton::clicked, this, &QDialog::accept);
    buttons->addWidget(close);
    layout->addLayout(buttons);
    connect(computeButton_, &QPushButton::clicked, this, &HistogramDialog::start);
    connect(cancelButton_, &QPushButton::clicked, this, &HistogramDialog::cancel);
    rebuildChart();
    resize(760, 560);
}

HistogramDialog::~HistogramDialog()
{
    cancel();
    if (worker_.joinable())
        worker_.join(); // its queued results are dropped with the dialog
}

void HistogramDialog::reject()
{
    cancel(); // closing (Esc, the window's close button) stops a computation
    QDialog::reject();
}

void HistogramDialog::setFrames(Frames which, int first, int last)
{
    which_->setCurrentIndex(which_->findData(int(which)));
    first_->setValue(first);
    last_->setValue(last < 0 ? recording_.frameCount() - 1 : last);
}

std::vector<int> HistogramDialog::chosenFrames() const
{
    std::vector<int> frames;
    const auto which = Frames(which_->currentData().toInt());
    const int n = recording_.frameCount();
    for (int i = 0; i < n; ++i) {
        if (which == Frames::Range && (i < first_->value() || i > last_->value()))
            continue;
        if (which == Frames::Accepted &&
            (!project_ || i >= project_->frameCount() || project_->frame(i).status != tofmpi::FrameStatus::Accepted))
            continue;
        frames.push_back(i);
    }
    return frames;
}

bool HistogramDialog::compute()
{
    start();
    if (running()) {
        QEventLoop loop; // the dialog (and its Cancel) stay responsive while the worker runs
        connect(this, &HistogramDialog::computed, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return lastComplete_;
}

void HistogramDialog::start()
{
    if (running())
        return;
    frames_ = chosenFrames();
    failures_ = 0;
    // Everything the worker needs is taken here, on the GUI thread: the frames, their
    // parameters, and the active model (held by the corrector while it runs).
    struct Job {
        int index;
        tofmpi::GroundTruthParams params;
    };
    std::vector<Job> jobs;
    for (int i : frames_)
        jobs.push_back({i, project_ && i < project_->frameCount() ? project_->paramsFor(i) : tofmpi::GroundTruthParams{}});
    std::vector<std::function<cv::Mat(const tofmpi::Frame&)>> correct;
    modelNames_.clear();
    if (model_)
        for (auto& [path, f] : model_->allCorrectors()) {
            modelNames_ << QFileInfo(path).fileName();
            correct.push_back(std::move(f));
        }
    values_.assign(2 + correct.size(), {});
    cancel_ = std::make_shared<std::atomic<bool>>(false);
    progress_->setRange(0, int(jobs.size()));
    progress_->setValue(0);
    progress_->show();
    cancelButton_->show();
    computeButton_->setEnabled(false);
    const tofmpi::Recording* recording = &recording_;
    worker_ = std::thread([this, jobs = std::move(jobs), correct = std::move(correct), recording, cancel = cancel_] {
        const tofmpi::CurvatureParams cp;
        std::vector<std::vector<double>> values(2 + correct.size());
        int failures = 0;
        bool complete = true;
        for (std::size_t k = 0; k < jobs.size(); ++k) {
            if (cancel->load()) {
                complete = false;
                break;
            }
            try {
                // Raw, ground truth and corrected on the frame's floor pixels (one pixel set),
                // as `tofmpi metrics` and `tofmpi eval` measure them.
                const tofmpi::Frame frame = recording->readFrame(jobs[k].index);
                const auto gt = tofmpi::computeGroundTruth(frame, jobs[k].params);
                std::vector<cv::Mat> corrected; // every model measured on one pixel set
                for (const auto& c : correct)
                    corrected.push_back(c(frame));
                const tofmpi::FrameCurvatures fc = tofmpi::frameCurvatures(frame, &gt, corrected, cp);
                std::vector<double> row = {fc.raw.curvatureGradient, fc.groundTruth.curvatureGradient};
                for (const tofmpi::CurvatureResult& c : fc.correctedAll)
                    row.push_back(c.curvatureGradient);
                for (std::size_t s = 0; s < row.size(); ++s) // a frame counts in every series or none
                    values[s].push_back(row[s]);
            } catch (const std::exception&) {
                ++failures; // reported in the summary
            }
            QMetaObject::invokeMethod(this, [this, done = int(k + 1)] { progress_->setValue(done); }, Qt::QueuedConnection);
        }
        QMetaObject::invokeMethod(
            this,
            [this, values = std::move(values), failures, complete]() mutable {
                finish(std::move(values), failures, complete);
            },
            Qt::QueuedConnection);
    });
}

void HistogramDialog::cancel()
{
    if (cancel_)
        cancel_->store(true);
}

void HistogramDialog::finish(std::vector<std::vector<double>> values, int failures, bool complete)
{
    if (worker_.joinable())
        worker_.join();
    values_ = std::move(values);
    failures_ = failures;
    lastComplete_ = complete;
    progress_->hide();
    cancelButton_->hide();
    computeButton_->setEnabled(true);
    rebuildChart();
    Q_EMIT computed(complete);
}

QString HistogramDialog::seriesName(int series) const
{
    if (series < 2)
        return QCoreApplication::translate("HistogramDialog", kSeriesNames[series]);
    if (modelNames_.size() <= 1)
        return QCoreApplication::translate("HistogramDialog", kSeriesNames[2]);
    return tr("corrected by %1").arg(modelNames_.value(series - 2));
}

tofmpi::Histogram HistogramDialog::histogramOf(int series) const
{
    return tofmpi::histogram(values_[std::size_t(series)], kBins, 0.0, 1.0);
}

QString HistogramDialog::summaryText() const { return summary_->text(); }

void HistogramDialog::rebuildChart()
{
    auto* chart = new QChart;
    auto* series = new QBarSeries;
    QStringList lines;
    std::size_t maxCount = 1;
    for (int s = 0; s < seriesCount(); ++s) {
        if (values_[std::size_t(s)].empty())
            continue;
        const tofmpi::Histogram h = histogramOf(s);
        for (const auto c : h.counts)
            maxCount = std::max(maxCount, c);
        auto* set = new QBarSet(seriesName(s));
        const auto rgb = tofmpi::seriesColor(s); // the colours of `tofmpi eval`'s plots
        set->setColor(QColor(rgb[0], rgb[1], rgb[2]));
        for (const auto c : h.counts)
            *set << double(c);
        series->append(set);
        lines << tr("%1: mean %2, std %3 (%4 frames)")
                     .arg(seriesName(s))
                     .arg(h.mean, 0, 'f', 3)
                     .arg(h.stddev, 0, 'f', 3)
                     .arg(h.n);
    }
    chart->addSeries(series);
    QStringList bins;
    for (int b = 0; b < kBins; ++b)
        bins << QStringLiteral("%1").arg(double(b) / kBins + 0.5 / kBins, 0, 'f', 2);
    auto* x = new QBarCategoryAxis;
    x->append(bins);
    x->setTitleText(tr("curvature gradient (bin centres)"));
    auto* y = new QValueAxis;
    y->setTitleText(tr("frames"));
    y->setLabelFormat(QStringLiteral("%d"));
    y->setRange(0, double(maxCount));
    if (maxCount <= 10)
        y->setTickCount(int(maxCount) + 1); // whole frames
    else
        y->applyNiceNumbers();
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    series->attachAxis(x);
    series->attachAxis(y);
    chart->setTitle(frames_.empty() ? tr("Press Compute") : tr("Curvature gradient, %1 frames").arg(frames_.size()));
    chart->legend()->setAlignment(Qt::AlignBottom);
    QChart* old = chart_->chart();
    chart_->setChart(chart);
    delete old;
    if (failures_)
        lines << tr("%1 frames left out (no plane or no ground truth)").arg(failures_);
    summary_->setText(lines.join(QLatin1Char('\n')));
}

bool HistogramDialog::exportPng(const QString& path) const { return chart_->grab().save(path, "PNG"); }

bool HistogramDialog::exportSvg(const QString& path) const
{
    QSvgGenerator svg;
    svg.setFileName(path);
    svg.setSize(chart_->size());
    svg.setViewBox(QRect(QPoint(0, 0), chart_->size()));
    svg.setTitle(tr("Curvature-gradient histograms"));
    QPainter painter(&svg);
    if (!painter.isActive())
        return false;
    chart_->render(&painter);
    return true;
}

bool HistogramDialog::exportCsv(const QString& path) const
{
    std::vector<tofmpi::HistogramSeries> series;
    for (int s = 0; s < seriesCount(); ++s)
        if (!values_[std::size_t(s)].empty())
            series.push_back({s < 2 || modelNames_.size() <= 1 ? std::string(kCsvNames[std::min(s, 2)])
                                                                : "corrected_" + modelNames_.value(s - 2).toStdString(),
                              histogramOf(s), tofmpi::seriesColor(s)});
    try {
        tofmpi::writeHistogramCsv(path.toStdString(), series);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

} // namespace tofmpi::gui
