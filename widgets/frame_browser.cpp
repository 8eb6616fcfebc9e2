#include "frame_browser.h"

#include <QColor>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QVBoxLayout>

namespace tofmpi::gui {

QString statusDisplayName(tofmpi::FrameStatus s)
{
    switch (s) {
    case tofmpi::FrameStatus::Pending: return QObject::tr("pending");
    case tofmpi::FrameStatus::Accepted: return QObject::tr("accepted");
    case tofmpi::FrameStatus::Rejected: return QObject::tr("rejected");
    case tofmpi::FrameStatus::Flagged: return QObject::tr("flagged");
    }
    return {};
}

QColor statusColor(tofmpi::FrameStatus s)
{
    switch (s) {
    case tofmpi::FrameStatus::Pending: return QColor(140, 140, 140);
    case tofmpi::FrameStatus::Accepted: return QColor(46, 160, 67);
    case tofmpi::FrameStatus::Rejected: return QColor(207, 34, 46);
    case tofmpi::FrameStatus::Flagged: return QColor(210, 150, 0);
    }
    return {};
}

void FrameTableModel::setProject(const tofmpi::ReviewProject* project)
{
    beginResetModel();
    project_ = project;
    endResetModel();
}

void FrameTableModel::refreshRow(int frame)
{
    if (project_ && frame >= 0 && frame < rowCount())
        Q_EMIT dataChanged(index(frame, 0), index(frame, ColumnCount - 1));
}

void FrameTableModel::refreshAll()
{
    if (project_ && rowCount() > 0)
        Q_EMIT dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

int FrameTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() || !project_ ? 0 : project_->frameCount();
}

int FrameTableModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant FrameTableModel::data(const QModelIndex& index, int role) const
{
    if (!project_ || !index.isValid() || index.row() >= project_->frameCount())
        return {};
    const tofmpi::FrameReview& f = project_->frames()[std::size_t(index.row())];
    if (role == StatusRole)
        return int(f.status);
    switch (index.column()) {
    case Index:
        if (role == Qt::DisplayRole)
            return f.index;
        if (role == Qt::TextAlignmentRole)
            return int(Qt::AlignRight | Qt::AlignVCenter);
        break;
    case Status:
        if (role == Qt::DisplayRole)
            return statusDisplayName(f.status);
        if (role == Qt::ForegroundRole)
            return statusColor(f.status);
        if (role == Qt::DecorationRole)
            return statusColor(f.status);
        if (role == Qt::ToolTipRole && !f.timestamp.empty())
            return tr("%1 by %2 at %3")
                .arg(statusDisplayName(f.status), QString::fromStdString(f.reviewer),
                     QString::fromStdString(f.timestamp));
        break;
    case Params:
        if (role == Qt::DisplayRole)
            return f.params ? tr("own") : QString();
        if (role == Qt::ToolTipRole)
            return f.params ? tr("This frame has its own parameters") : tr("Project defaults");
        break;
    case FloorRms:
        if (role == Qt::DisplayRole && f.summary.valid)
            return QStringLiteral("%1 \u2192 %2")
                .arg(f.summary.floorRmsBeforeMm, 0, 'f', 1)
                .arg(f.summary.floorRmsAfterMm, 0, 'f', 1);
        if (role == Qt::DisplayRole && !f.summary.error.empty())
            return tr("failed");
        if (role == Qt::ToolTipRole && !f.summary.error.empty())
            return QString::fromStdString(f.summary.error);
        break;
    case Note:
        if (role == Qt::DisplayRole || role == Qt::ToolTipRole)
            return QString::fromStdString(f.note);
        break;
    default: break;
    }
    return {};
}

QVariant FrameTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Index: return tr("Frame");
    case Status: return tr("Status");
    case Params: return tr("Params");
    case FloorRms: return tr("Floor RMS mm");
    case Note: return tr("Note");
    default: return {};
    }
}

// ------------------------------------------------------------------------------------------

namespace {
class StatusFilter : public QSortFilterProxyModel {
public:
    using QSortFilterProxyModel::QSortFilterProxyModel;
    void setStatus(std::optional<tofmpi::FrameStatus> s)
    {
        status_ = s;
        invalidateRowsFilter();
    }

protected:
    bool filterAcceptsRow(int row, const QModelIndex& parent) const override
    {
        if (!status_)
            return true;
        const QModelIndex i = sourceModel()->index(row, 0, parent);
        return sourceModel()->data(i, FrameTableModel::StatusRole).toInt() == int(*status_);
    }

private:
    std::optional<tofmpi::FrameStatus> status_;
};
} // namespace

FrameBrowser::FrameBrowser(QWidget* parent) : QWidget(parent)
{
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* top = new QHBoxLayout;
    filter_ = new QComboBox(this);
    filter_->addItem(tr("All frames"), -1);
    for (const auto s : {tofmpi::FrameStatus::Pending, tofmpi::FrameStatus::Accepted,
                         tofmpi::FrameStatus::Rejected, tofmpi::FrameStatus::Flagged})
        filter_->addItem(statusDisplayName(s), int(s));
    auto* next = new QPushButton(tr("Next pending"), this);
    next->setToolTip(tr("Jump to the next pending frame (Shift+Right)"));
    top->addWidget(filter_, 1);
    top->addWidget(next);
    layout->addLayout(top);

    model_ = new FrameTableModel(this);
    proxy_ = new StatusFilter(this);
    proxy_->setSourceModel(model_);
    table_ = new QTableView(this);
    table_->setModel(proxy_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->verticalHeader()->setDefaultSectionSize(20);
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->horizontalHeader()->setSectionResizeMode(FrameTableModel::Note, QHeaderView::Stretch);
    table_->setMinimumWidth(260);
    table_->setFocusPolicy(Qt::NoFocus); // the window's keys (A, R, F, arrows) stay in charge
    layout->addWidget(table_, 1);
    counts_ = new QLabel(this);
    counts_->setWordWrap(true);
    layout->addWidget(counts_);

    connect(next, &QPushButton::clicked, this, &FrameBrowser::nextPendingRequested);
    connect(filter_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int i) {
        const int s = filter_->itemData(i).toInt();
        selecting_ = true;
        static_cast<StatusFilter*>(proxy_)->setStatus(
            s < 0 ? std::nullopt : std::optional<tofmpi::FrameStatus>(tofmpi::FrameStatus(s)));
        selecting_ = false;
    });
    connect(table_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (selecting_ || !current.isValid())
                    return;
                Q_EMIT frameActivated(proxy_->mapToSource(current).row());
            });
}

void FrameBrowser::setProject(const tofmpi::ReviewProject* project)
{
    project_ = project;
    model_->setProject(project);
    refresh();
}

void FrameBrowser::refresh(int frame)
{
    // Re-filtering may hide the current row, and Qt then moves the current index: that is not
    // the user choosing a frame.
    const bool wasSelecting = selecting_;
    selecting_ = true;
    if (frame >= 0)
        model_->refreshRow(frame);
    else
        model_->refreshAll();
    // A status change can move a row in or out of a status filter (the proxy does not watch
    // the role it filters on); without a filter there is nothing to redo.
    const int status = filter_->currentData().toInt();
    if (status >= 0)
        static_cast<StatusFilter*>(proxy_)->setStatus(tofmpi::FrameStatus(status));
    selecting_ = wasSelecting;
    if (!project_) {
        counts_->setText(tr("No review project"));
        return;
    }
    const tofmpi::StatusCounts c = project_->counts();
    counts_->setText(tr("<b>%1</b> frames: <span style='color:%6'>%2 pending</span>, "
                        "<span style='color:%7'>%3 accepted</span>, "
                        "<span style='color:%8'>%4 rejected</span>, "
                        "<span style='color:%9'>%5 flagged</span>")
                         .arg(c.total())
                         .arg(c.pending)
                         .arg(c.accepted)
                         .arg(c.rejected)
                         .arg(c.flagged)
                         .arg(statusColor(tofmpi::FrameStatus::Pending).name(),
                              statusColor(tofmpi::FrameStatus::Accepted).name(),
                              statusColor(tofmpi::FrameStatus::Rejected).name(),
                              statusColor(tofmpi::FrameStatus::Flagged).name()));
}

void FrameBrowser::setFilter(std::optional<tofmpi::FrameStatus> status)
{
    filter_->setCurrentIndex(status ? filter_->findData(int(*status)) : 0);
}

int FrameBrowser::visibleRows() const { return proxy_->rowCount(); }

QString FrameBrowser::countsText() const { return counts_->text(); }

void FrameBrowser::setCurrentFrame(int frame)
{
    selecting_ = true;
    const QModelIndex i = proxy_->mapFromSource(model_->index(frame, 0));
    if (i.isValid()) {
        table_->selectionModel()->setCurrentIndex(
            i, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        table_->scrollTo(i);
    } else {
        table_->selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::Clear);
    }
    selecting_ = false;
}

} // namespace tofmpi::gui
