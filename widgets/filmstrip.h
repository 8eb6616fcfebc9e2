#pragma once
/// @file filmstrip.h
/// A strip of thumbnails along the frame slider: the frames around the one shown, each its
/// depth (Turbo over its own 2nd-98th percentile) with a bar in its status colour, the shown
/// frame outlined. Thumbnails are made lazily, only for the frames in view, on a background
/// thread at idle priority, and kept (a few hundred) while stepping. A click goes to a frame,
/// the wheel scrolls the strip.

#include "review/project.h"

#include <QImage>
#include <QWidget>

#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <vector>

namespace tofmpi {
class Recording;
}

namespace tofmpi::gui {

class Filmstrip : public QWidget {
    Q_OBJECT
public:
    static constexpr int kThumbHeight = 48;

    explicit Filmstrip(QWidget* parent = nullptr);
    ~Filmstrip() override;

    /// The recording to show and its project (for the statuses; may be null, and must stay
    /// alive until the next call). The worker keeps its own reference to a recording while it
    /// reads from it; the GUI thread never waits for it.
    void setRecording(std::shared_ptr<const tofmpi::Recording> recording, const tofmpi::ReviewProject* project);
    void setCurrentFrame(int frame);
    /// Thumbnails ready, of frames in view or kept.
    int cachedThumbnails() const { return int(cache_.size()); }
    /// The frames laid out now, left to right.
    const std::vector<int>& framesInView() const { return inView_; }
    /// The frame under widget position `pos`, or -1.
    int frameAt(const QPoint& pos) const;
    /// The centre of frame `frame`'s thumbnail, or (-1, -1) when it is not in view.
    QPoint positionOf(int frame) const;
    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

    /// What the worker thread shares with the widget (filmstrip.cpp).
    struct Shared;

    /// A thumbnail the worker made (GUI thread; dropped when of another recording).
    void addThumbnail(int frame, std::uint64_t generation, const QImage& image);

Q_SIGNALS:
    void frameActivated(int frame);

protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    void layoutFrames();
    void requestMissing();
    int thumbWidth() const;

    std::shared_ptr<const tofmpi::Recording> recording_;
    const tofmpi::ReviewProject* project_ = nullptr;
    int current_ = -1, first_ = 0;
    std::vector<int> inView_;
    std::map<int, QImage> cache_;
    std::list<int> age_; ///< cached frames, most recent last

    std::shared_ptr<Shared> shared_;
    std::uint64_t generation_ = 0; ///< of the recording shown (GUI thread)
};

} // namespace tofmpi::gui
