#include "train_dialog.h"

#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLineSeries>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardItemModel>
#include <QThread>
#include <QValueAxis>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace tofmpi::gui {

namespace {

/// The epochs of `tofmpi train --preset quick` (app/model/main.cpp).
constexpr int kQuickEpochs = 90;

QString minutesSeconds(double s)
{
    const int t = int(std::lround(std::max(0.0, s)));
    return QStringLiteral("%1:%2").arg(t / 60).arg(t % 60, 2, 10, QLatin1Char('0'));
}

/// Quotes an argument for the shell when it needs it (the command shown for headless reruns).
QString shellQuoted(const QString& a)
{
    static const QString plain = QStringLiteral("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./=+:,");
    if (!a.isEmpty() && std::all_of(a.begin(), a.end(), [](QChar c) { return plain.contains(c); }))
        return a;
    QString q = a;
    q.replace(QLatin1String("'"), QLatin1String("'\\''"));
    return QLatin1Char('\'') + q + QLatin1Char('\'');
}

} // namespace

TrainDialog::TrainDialog(QWidget* parent) : QDialog(parent), job_(new TrainJob(this))
{
    setWindowTitle(tr("Train on accepted frames"));
    setObjectName(QStringLiteral("trainDialog"));
    auto* layout = new QVBoxLayout(this);
    intro_ = new QLabel(this);
    intro_->setWordWrap(true);
    layout->addWidget(intro_);

    auto* form = new QFormLayout;
    preset_ = new QComboBox(this);
    preset_->addItem(tr("Quick: a useful model in about 10 minutes on 2 cores"), true);
    preset_->addItem(tr("Custom: train's defaults with the epochs below"), false);
    preset_->setToolTip(tr("Quick stands for --preset quick: residual head, 320x256 random crops, lr 1e-4 then "
                           "1e-5 after epoch 60, 90 epochs, gradients clipped at 1"));
    form->addRow(tr("Preset"), preset_);
    epochs_ = new QSpinBox(this);
    epochs_->setRange(1, 100000);
    epochs_->setValue(kQuickEpochs);
    form->addRow(tr("Epochs"), epochs_);
    minutes_ = new QDoubleSpinBox(this);
    minutes_->setRange(0, 100000);
    minutes_->setDecimals(1);
    minutes_->setValue(10);
    minutes_->setSpecialValueText(tr("none"));
    minutes_->setSuffix(tr(" min"));
    minutes_->setToolTip(tr("Training ends after the epoch past which the next would not fit in this time"));
    form->addRow(tr("Time limit"), minutes_);
    input_ = new QComboBox(this);
    input_->addItem(tr("Depth"), QStringLiteral("depth"));
    input_->addItem(tr("Depth and active brightness (AB)"), QStringLiteral("depth+ab"));
    input_->setToolTip(tr("What the model sees; multipath depends on the albedo, which the AB image shows"));
    form->addRow(tr("Input"), input_);
    auto* synthRow = new QHBoxLayout;
    synthetic_ = new QSpinBox(this);
    synthetic_->setRange(0, 100000);
    synthetic_->setSpecialValueText(tr("none"));
    synthetic_->setToolTip(tr("Synthetic rooms rendered through this recording's camera, added to the training "
                              "frames (their exact geometry is the target)"));
    mpi_ = new QComboBox(this);
    mpi_->addItem(tr("physical multipath"), QStringLiteral("physical"));
    mpi_->addItem(tr("heuristic multipath"), QStringLiteral("heuristic"));
    synthRow->addWidget(synthetic_);
    synthRow->addWidget(mpi_, 1);
    form->addRow(tr("Synthetic frames"), synthRow);
    threads_ = new QSpinBox(this);
    threads_->setRange(1, 256);
    threads_->setValue(std::max(1, QThread::idealThreadCount()));
    form->addRow(tr("CPU threads"), threads_);
    auto* modelRow = new QHBoxLayout;
    model_ = new QLineEdit(this);
    auto* browse = new QPushButton(tr("Browse..."), this);
    modelRow->addWidget(model_, 1);
    modelRow->addWidget(browse);
    form->addRow(tr("Model file"), modelRow);
    layout->addLayout(form);

    command_ = new QLabel(this);
    command_->setWordWrap(true);
    command_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    command_->setToolTip(tr("The same run from a shell (after tofmpi export-dataset PROJECT --out MODEL.dataset)"));
    layout->addWidget(command_);

    bar_ = new QProgressBar(this);
    bar_->setRange(0, 1000);
    bar_->setValue(0);
    layout->addWidget(bar_);
    status_ = new QLabel(tr("Not started."), this);
    status_->setWordWrap(true);
    status_->setObjectName(QStringLiteral("trainStatus"));
    layout->addWidget(status_);

    auto* chart = new QChart;
    chart->setTitle(tr("Loss per epoch"));
    trainSeries_ = new QLineSeries;
    trainSeries_->setName(tr("training"));
    validationSeries_ = new QLineSeries;
    validationSeries_->setName(tr("validation (held-out accepted frames)"));
    chart->addSeries(trainSeries_);
    chart->addSeries(validationSeries_);
    auto* x = new QValueAxis;
    x->setTitleText(tr("epoch"));
    x->setLabelFormat(QStringLiteral("%d"));
    x->setRange(1, 2);
    auto* y = new QValueAxis;
    y->setTitleText(tr("loss"));
    y->setLabelFormat(QStringLiteral("%.3g"));
    y->setRange(0, 1);
    chart->addAxis(x, Qt::AlignBottom);
    chart->addAxis(y, Qt::AlignLeft);
    for (auto* s : {trainSeries_, validationSeries_}) {
        s->attachAxis(x);
        s->attachAxis(y);
    }
    chart_ = new QChartView(chart, this);
    chart_->setRenderHint(QPainter::Antialiasing);
    chart_->setMinimumHeight(220);
    layout->addWidget(chart_, 1);

    auto* buttons = new QHBoxLayout;
    train_ = new QPushButton(tr("&Train"), this);
    stop_ = new QPushButton(tr("&Stop and keep"), this);
    stop_->setToolTip(tr("End after the current epoch and write the model as it is then"));
    cancel_ = new QPushButton(tr("&Cancel run"), this);
    cancel_->setToolTip(tr("Abandon the run: no model is written (the weights so far stay in MODEL.ckpt)"));
    close_ = new QPushButton(tr("Close"), this);
    buttons->addWidget(train_);
    buttons->addWidget(stop_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    buttons->addWidget(close_);
    layout->addLayout(buttons);
    resize(640, 640);

    connect(train_, &QPushButton::clicked, this, &TrainDialog::startTraining);
    connect(stop_, &QPushButton::clicked, this, [this] {
        if (job_->stopAndKeep())
            report(tr("Stopping after this epoch..."));
    });
    connect(cancel_, &QPushButton::clicked, this, [this] {
        job_->cancel();
        report(tr("Cancelling..."));
    });
    connect(close_, &QPushButton::clicked, this, &QDialog::close);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Model file"), model_->text(),
                                                          tr("Models (*.model);;All files (*)"));
        if (!path.isEmpty())
            model_->setText(path);
    });
    connect(preset_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
        if (preset_->currentData().toBool()) {
            epochs_->setValue(kQuickEpochs);
            minutes_->setValue(10);
        }
        updateCommand();
    });
    connect(epochs_, qOverload<int>(&QSpinBox::valueChanged), this, &TrainDialog::updateCommand);
    connect(minutes_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, &TrainDialog::updateCommand);
    connect(input_, qOverload<int>(&QComboBox::currentIndexChanged), this, &TrainDialog::updateCommand);
    connect(synthetic_, qOverload<int>(&QSpinBox::valueChanged), this, [this] {
        mpi_->setEnabled(synthetic_->value() > 0);
        updateCommand();
    });
    connect(mpi_, qOverload<int>(&QComboBox::currentIndexChanged), this, &TrainDialog::updateCommand);
    connect(threads_, qOverload<int>(&QSpinBox::valueChanged), this, &TrainDialog::updateCommand);
    connect(model_, &QLineEdit::textChanged, this, &TrainDialog::updateCommand);

    connect(job_, &TrainJob::progress, this, &TrainDialog::showProgress);
    connect(job_, &TrainJob::epochFinished, this, &TrainDialog::addEpoch);
    connect(job_, &TrainJob::finished, this, [this](const QString& model, int epochs) {
        setRunning(false);
        bar_->setValue(bar_->maximum());
        report(tr("Done: %1 written after %2 epochs, and loaded into the model list.").arg(model).arg(epochs));
        Q_EMIT modelReady(model);
    });
    connect(job_, &TrainJob::failed, this, [this](const QString& message) {
        setRunning(false);
        report(message, true);
    });
    connect(job_, &TrainJob::cancelled, this, [this](const QString& message) {
        setRunning(false);
        report(message);
    });
    mpi_->setEnabled(false);
    setRunning(false);
}

void TrainDialog::setProject(const QString& projectPath, int accepted, bool hasAb, const tofmpi::OpenOptions& open,
                             const QString& modelPath)
{
    project_ = projectPath;
    accepted_ = accepted;
    open_ = open;
    if (projectPath.isEmpty())
        intro_->setText(tr("This recording has no review project (it could not be opened), so there are no "
                           "accepted frames to train on."));
    else if (accepted == 0)
        intro_->setText(tr("No frame of this project is accepted yet. Accept the frames whose ground truth is "
                           "right (A), then train on them here."));
    else
        intro_->setText(tr("Trains a correction model on the accepted frames of this project (%1), with their "
                           "ground truth as the target; one frame in three is held out for validation. It runs "
                           "as its own process: go on reviewing meanwhile.")
                            .arg(accepted));
    const int abRow = input_->findData(QStringLiteral("depth+ab"));
    if (!hasAb && input_->currentIndex() == abRow)
        input_->setCurrentIndex(0);
    if (auto* items = qobject_cast<QStandardItemModel*>(input_->model()))
        items->item(abRow)->setEnabled(hasAb); // a recording without AB cannot feed a depth+ab model
    if (!job_->running() && !modelPath.isEmpty())
        model_->setText(modelPath);
    setRunning(job_->running());
    updateCommand();
}

TrainJobParams TrainDialog::params() const
{
    TrainJobParams p;
    p.program = program_;
    p.project = project_;
    p.open = open_;
    p.model = model_->text().trimmed();
    p.quick = preset_->currentData().toBool();
    // --epochs only when it differs from the preset's (the command line shown stays the preset).
    p.epochs = p.quick && epochs_->value() == kQuickEpochs ? 0 : epochs_->value();
    p.maxMinutes = minutes_->value();
    p.input = input_->currentData().toString();
    p.synthetic = synthetic_->value();
    p.mpiModel = mpi_->currentData().toString();
    p.threads = threads_->value();
    return p;
}

QString TrainDialog::statusText() const { return status_->text(); }
QString TrainDialog::commandText() const { return command_->text(); }
int TrainDialog::epochsCharted() const { return int(validationSeries_->count()); }

void TrainDialog::updateCommand()
{
    QStringList parts{QStringLiteral("tofmpi")};
    for (const QString& a : params().trainArguments())
        parts << shellQuoted(a);
    command_->setText(parts.join(QLatin1Char(' ')));
}

void TrainDialog::setRunning(bool running)
{
    for (QWidget* w : std::initializer_list<QWidget*>{preset_, epochs_, minutes_, input_, synthetic_, threads_, model_})
        w->setEnabled(!running);
    mpi_->setEnabled(!running && synthetic_->value() > 0);
    train_->setEnabled(!running && accepted_ > 0 && !project_.isEmpty());
    stop_->setEnabled(running);
    cancel_->setEnabled(running);
}

void TrainDialog::startTraining()
{
    if (job_->running())
        return;
    const TrainJobParams p = params();
    // (An existing MODEL.dataset is refused by the job below, without asking.)
    if (!QFileInfo::exists(p.datasetDir()) && QFileInfo::exists(p.model) &&
        QMessageBox::question(this, windowTitle(), tr("%1 exists. Replace it?").arg(p.model)) != QMessageBox::Yes)
        return;
    Q_EMIT aboutToTrain();
    trainSeries_->clear();
    validationSeries_->clear();
    maxLoss_ = 0;
    bar_->setValue(0);
    QString error;
    if (!job_->start(p, &error)) {
        report(error, true);
        return;
    }
    setRunning(true);
    report(tr("Exporting the accepted frames to %1...").arg(p.datasetDir()));
}

void TrainDialog::showProgress(const TrainJobProgress& p)
{
    if (p.stage == QLatin1String("export")) {
        bar_->setValue(p.total > 0 ? 100 * p.done / p.total : 0); // the first 10 % of the bar
        status_->setText(tr("Exporting the accepted frames: %1 of %2").arg(p.done).arg(p.total));
    } else if (p.stage == QLatin1String("data")) {
        status_->setText(tr("Reading the training frames: %1 of %2").arg(p.done).arg(p.total));
    } else {
        const double total = double(std::max(1, p.epochs)) * std::max(1, p.steps);
        double fraction = ((p.epoch - 1) * double(std::max(1, p.steps)) + p.step) / total;
        double left = p.remainingS;
        const double limit = minutes_->value() * 60.0;
        if (limit > 0) { // the time limit may end it first
            left = std::min(left, std::max(0.0, limit - p.elapsedS));
            fraction = std::max(fraction, std::min(1.0, p.elapsedS / limit));
        }
        bar_->setValue(100 + int(900 * std::min(1.0, fraction)));
        status_->setText(tr("Epoch %1 of %2, step %3 of %4: loss %5, %6 elapsed, about %7 left")
                             .arg(p.epoch)
                             .arg(p.epochs)
                             .arg(p.step)
                             .arg(p.steps)
                             .arg(p.loss, 0, 'g', 4)
                             .arg(minutesSeconds(p.elapsedS), minutesSeconds(left)));
    }
}

void TrainDialog::addEpoch(int epoch, double trainLoss, double validationLoss)
{
    trainSeries_->append(epoch, trainLoss);
    validationSeries_->append(epoch, validationLoss);
    maxLoss_ = std::max({maxLoss_, trainLoss, validationLoss});
    const auto axes = chart_->chart()->axes();
    for (QAbstractAxis* a : axes) {
        auto* v = qobject_cast<QValueAxis*>(a);
        if (!v)
            continue;
        if (a->alignment() == Qt::AlignBottom) { // whole epochs, at most about 8 labels
            v->setTickType(QValueAxis::TicksDynamic);
            v->setTickAnchor(1);
            v->setTickInterval(std::max(1, int(std::ceil(epoch / 8.0))));
            v->setRange(1, std::max(2, epoch));
        } else {
            v->setRange(0, maxLoss_ > 0 ? maxLoss_ * 1.05 : 1);
        }
    }
}

void TrainDialog::report(const QString& text, bool error)
{
    status_->setText(text);
    status_->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

} // namespace tofmpi::gui
