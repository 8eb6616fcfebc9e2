#pragma once
/// @file train_dialog.h
/// Model > Train on accepted frames...: the options of a training run on the review project's
/// accepted frames (the quick preset or custom epochs, a time limit, the input, synthetic
/// frames added), the equivalent command line, and the run itself (TrainJob): progress with
/// epoch, loss and time left, a chart of the losses per epoch, Stop and keep, Cancel. A model
/// written is announced with modelReady (the main window loads it into the model list).
/// Not modal: the curator goes on reviewing while it trains, and closing it only hides it (the
/// run goes on; the menu shows it again).

#include "train_job.h"

#include <QDialog>

class QChartView;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QLineSeries;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace tofmpi::gui {

class TrainDialog : public QDialog {
    Q_OBJECT
public:
    explicit TrainDialog(QWidget* parent = nullptr);

    /// The project to train on: its file, its accepted frames, whether the recording has AB,
    /// how it was opened, and the model file proposed.
    void setProject(const QString& projectPath, int accepted, bool hasAb, const tofmpi::OpenOptions& open,
                    const QString& modelPath);
    /// The run's parameters as the dialog's fields say.
    TrainJobParams params() const;
    /// The tofmpi command (tests: the build's); default beside the studio.
    void setProgram(const QString& program) { program_ = program; }
    TrainJob* job() const { return job_; }

    // Controls (also for the tests).
    QComboBox* presetCombo() const { return preset_; }
    QSpinBox* epochsSpin() const { return epochs_; }
    QDoubleSpinBox* minutesSpin() const { return minutes_; }
    QComboBox* inputCombo() const { return input_; }
    QSpinBox* syntheticSpin() const { return synthetic_; }
    QLineEdit* modelEdit() const { return model_; }
    QPushButton* trainButton() const { return train_; }
    QPushButton* stopButton() const { return stop_; }
    QPushButton* cancelButton() const { return cancel_; }
    QString statusText() const;
    QString commandText() const;
    /// Loss points drawn: (train, validation) series lengths.
    int epochsCharted() const;

public Q_SLOTS:
    /// Starts the run (asks before replacing an existing model).
    void startTraining();

Q_SIGNALS:
    void modelReady(const QString& path);
    /// Before the run starts: the project must be on disk as the curator left it.
    void aboutToTrain();

private:
    void updateCommand();
    void setRunning(bool running);
    void showProgress(const TrainJobProgress& p);
    void addEpoch(int epoch, double trainLoss, double validationLoss);
    void report(const QString& text, bool error = false);

    TrainJob* job_ = nullptr;
    QString program_, project_;
    tofmpi::OpenOptions open_;
    int accepted_ = 0;
    QLabel* intro_ = nullptr;
    QComboBox* preset_ = nullptr;
    QSpinBox* epochs_ = nullptr;
    QDoubleSpinBox* minutes_ = nullptr;
    QComboBox* input_ = nullptr;
    QSpinBox* synthetic_ = nullptr;
    QComboBox* mpi_ = nullptr;
    QSpinBox* threads_ = nullptr;
    QLineEdit* model_ = nullptr;
    QLabel* command_ = nullptr;
    QProgressBar* bar_ = nullptr;
    QLabel* status_ = nullptr;
    QChartView* chart_ = nullptr;
    QLineSeries* trainSeries_ = nullptr;
    QLineSeries* validationSeries_ = nullptr;
    QPushButton* train_ = nullptr;
    QPushButton* stop_ = nullptr;
    QPushButton* cancel_ = nullptr;
    QPushButton* close_ = nullptr;
    double maxLoss_ = 0;
};

} // namespace tofmpi::gui
