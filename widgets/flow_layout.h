#pragma once
/// @file flow_layout.h
/// A layout that places its items left to right and wraps to a new row when the width runs
/// out (the views' tool rows on a narrow screen). Its minimum width is that of its widest
/// item; its height follows the width (heightForWidth).

#include <QLayout>
#include <QList>

namespace tofmpi::gui {

class FlowLayout : public QLayout {
public:
    explicit FlowLayout(QWidget* parent = nullptr, int spacing = 6);
    ~FlowLayout() override;

    void addItem(QLayoutItem* item) override;
    int count() const override { return int(items_.size()); }
    QLayoutItem* itemAt(int index) const override;
    QLayoutItem* takeAt(int index) override;
    Qt::Orientations expandingDirections() const override { return {}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override;
    QSize minimumSize() const override;
    QSize sizeHint() const override;
    void setGeometry(const QRect& rect) override;
    /// The rows the items take at the current width.
    int rows() const { return rows_; }

private:
    /// Lays the items out in `rect` (only measures when `apply` is false); returns the height.
    int arrange(const QRect& rect, bool apply) const;

    QList<QLayoutItem*> items_;
    int spacing_;
    mutable int rows_ = 1;
};

} // namespace tofmpi::gui
