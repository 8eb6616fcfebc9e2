#include "model_bar.h"

#include "model_runner.h"

#include <QAction>
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QToolButton>

namespace tofmpi::gui {

ModelBar::ModelBar(ModelRunner* runner, QWidget* parent) : QToolBar(tr("Model"), parent), runner_(runner)
{
    setObjectName(QStringLiteral("modelToolBar"));
    addWidget(new QLabel(tr(" Model "), this));
    combo_ = new QComboBox(this);
    combo_->setMinimumContentsLength(22);
    combo_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo_->setToolTip(tr("The active correction model (the 2D corrected views, the corrected cloud and the "
                          "histograms use it); results are kept per frame and model"));
    addWidget(combo_);
    const auto button = [this](const QString& text, const QString& tip) {
        auto* b = new QToolButton(this);
        b->setText(text);
        b->setToolTip(tip);
        addWidget(b);
        return b;
    };
    QToolButton* load = button(tr("Load..."), tr("Load another model: a tofmpi model, a training checkpoint or "
                                                 "TorchScript (Ctrl+M)"));
    remove_ = button(tr("Remove"), tr("Unload the active model"));
    run_ = button(tr("Run"), tr("Run the active model on this frame (M)"));
    cancel_ = button(tr("Cancel"), tr("Cancel the run in progress (its result is dropped)"));
    busy_ = new QProgressBar(this);
    busy_->setRange(0, 0); // busy: a forward pass reports no progress of its own
    busy_->setMaximumWidth(90);
    busy_->setTextVisible(false);
    busyAction_ = addWidget(busy_); // a toolbar widget is shown and hidden through its action
    last_ = new QLabel(this);
    addWidget(last_);
    busyAction_->setVisible(false);
    cancel_->setEnabled(false);

    connect(load, &QToolButton::clicked, this, &ModelBar::loadRequested);
    connect(run_, &QToolButton::clicked, this, &ModelBar::runRequested);
    connect(cancel_, &QToolButton::clicked, this, [this] {
        runner_->cancelAll();
        Q_EMIT cancelled();
    });
    connect(remove_, &QToolButton::clicked, this, [this] {
        runner_->unload();
        Q_EMIT activeModelChanged();
    });
    connect(combo_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
        if (runner_->setActive(combo_->itemData(i).toString()))
            Q_EMIT activeModelChanged();
    });
    connect(runner_, &ModelRunner::modelsChanged, this, &ModelBar::refill);
    connect(runner_, &ModelRunner::busyChanged, this, [this](bool busy) {
        busyAction_->setVisible(busy);
        cancel_->setEnabled(busy);
    });
    refill();
}

void ModelBar::refill()
{
    combo_->clear();
    for (const QString& path : runner_->modelPaths())
        combo_->addItem(QFileInfo(path).fileName() + QStringLiteral(" \u2014 ") + runner_->descriptionOf(path), path);
    combo_->setCurrentIndex(combo_->findData(runner_->modelPath()));
    if (combo_->count() == 0)
        combo_->addItem(tr("(no model: Load...)"));
    const bool any = runner_->hasModel();
    combo_->setEnabled(any);
    remove_->setEnabled(any);
    run_->setEnabled(any);
}

void ModelBar::setLastRun(const QString& text) { last_->setText(text); }

} // namespace tofmpi::gui
