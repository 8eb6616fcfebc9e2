#pragma once
/// @file model_bar.h
/// The studio's model toolbar: the loaded correction models (choose the active one, load
/// another, remove one), run the active model on the shown frame, cancel a run, and a busy
/// indicator with the last run's time. It drives a ModelRunner; the main window does the rest
/// (what is shown, the cache per frame and model).

#include <QToolBar>

class QComboBox;
class QLabel;
class QProgressBar;
class QToolButton;

namespace tofmpi::gui {

class ModelRunner;

class ModelBar : public QToolBar {
    Q_OBJECT
public:
    explicit ModelBar(ModelRunner* runner, QWidget* parent = nullptr);
    QComboBox* modelCombo() const { return combo_; }
    QToolButton* cancelButton() const { return cancel_; }
    QProgressBar* busyBar() const { return busy_; }
    /// Shows the time of the last run ("" clears it).
    void setLastRun(const QString& text);

Q_SIGNALS:
    void loadRequested();
    void runRequested();
    /// The user chose another loaded model or removed one.
    void activeModelChanged();
    void cancelled();

private:
    void refill();
    ModelRunner* runner_;
    QComboBox* combo_ = nullptr;
    QToolButton* run_ = nullptr;
    QToolButton* cancel_ = nullptr;
    QToolButton* remove_ = nullptr;
    QProgressBar* busy_ = nullptr;
    QAction* busyAction_ = nullptr;
    QLabel* last_ = nullptr;
    bool refilling_ = false;
};

} // namespace tofmpi::gui
