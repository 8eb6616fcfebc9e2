#pragma once
/// @file frame_browser.h
/// The frame list of the review: every frame with its status (colour-coded), whether it has
/// its own parameters, the ground-truth floor RMS and its note; a status filter, the counts
/// per status and "next pending". Reads a tofmpi::ReviewProject; the window calls refresh()
/// after it changed.

#include "review/project.h"

#include <QAbstractTableModel>
#include <QWidget>

class QComboBox;
class QLabel;
class QSortFilterProxyModel;
class QTableView;

namespace tofmpi::gui {

class FrameTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Index, Status, Params, FloorRms, Note, ColumnCount };
    static constexpr int StatusRole = Qt::UserRole + 1;

    using QAbstractTableModel::QAbstractTableModel;
    void setProject(const tofmpi::ReviewProject* project);
    void refreshRow(int frame);
    void refreshAll();

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    const tofmpi::ReviewProject* project_ = nullptr;
};

/// Display name and colour of a status.
QString statusDisplayName(tofmpi::FrameStatus s);
QColor statusColor(tofmpi::FrameStatus s);

class FrameBrowser : public QWidget {
    Q_OBJECT
public:
    explicit FrameBrowser(QWidget* parent = nullptr);

    void setProject(const tofmpi::ReviewProject* project);
    /// Updates one frame's row (or all with -1) and the counts.
    void refresh(int frame = -1);
    /// Selects the row of `frame` without emitting frameActivated.
    void setCurrentFrame(int frame);
    /// Shows only frames of a status (empty = all).
    void setFilter(std::optional<tofmpi::FrameStatus> status);
    /// Frames listed under the current filter.
    int visibleRows() const;
    QString countsText() const;
    QTableView* table() const { return table_; }
    QComboBox* filterCombo() const { return filter_; }

Q_SIGNALS:
    void frameActivated(int frame);
    void nextPendingRequested();

private:
    FrameTableModel* model_ = nullptr;
    QSortFilterProxyModel* proxy_ = nullptr;
    QTableView* table_ = nullptr;
    QComboBox* filter_ = nullptr;
    QLabel* counts_ = nullptr;
    const tofmpi::ReviewProject* project_ = nullptr;
    bool selecting_ = false;
};

} // namespace tofmpi::gui
