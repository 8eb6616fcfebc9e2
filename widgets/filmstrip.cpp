#include "filmstrip.h"

#include "color_maps.h"
#include "frame_browser.h"

#include "io/recording.h"

#include <QMouseEvent>
#include <QPainter>
#include <QPointer>
#include <QWheelEvent>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <exception>

#ifdef __linux__
#include <sched.h>
#endif

namespace tofmpi::gui {

namespace {
constexpr int kGap = 3, kBar = 5, kMargin = 2;
constexpr std::size_t kKeep = 400;

/// The depth of `frame` as a Turbo thumbnail `height` pixels high.
QImage thumbnail(const tofmpi::Frame& frame, int height)
{
    const cv::Mat& depth = frame.depth;
    if (depth.empty())
        return {};
    const int width = std::max(1, int(std::lround(double(depth.cols) * height / std::max(1, depth.rows))));
    cv::Mat small;
    cv::resize(depth, small, cv::Size(width, height), 0, 0, cv::INTER_NEAREST);
    std::vector<float> valid;
    for (int y = 0; y < small.rows; ++y)
        for (int x = 0; x < small.cols; ++x)
            if (small.at<float>(y, x) > 0)
                valid.push_back(small.at<float>(y, x));
    float lo = 0, hi = 1;
    if (!valid.empty()) {
        auto at = [&](double q) {
            auto it = valid.begin() + std::ptrdiff_t(q * double(valid.size() - 1));
            std::nth_element(valid.begin(), it, valid.end());
            return *it;
        };
        lo = at(0.02), hi = std::max(lo + 1.f, at(0.98));
    }
    QImage image(width, height, QImage::Format_RGB32);
    for (int y = 0; y < height; ++y) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(y));
        for (int x = 0; x < width; ++x) {
            const float d = small.at<float>(y, x);
            line[x] = d > 0 ? mapColor(ColorMap::Turbo, (d - lo) / (hi - lo)) : invalidDepthColor();
        }
    }
    return image;
}
} // namespace

Filmstrip::Filmstrip(QWidget* parent) : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    setToolTip(tr("The frames around the one shown (a bar in each status's colour); click to go to one, "
                  "the wheel scrolls"));
    thread_ = std::thread([this] { work(); });
}

Filmstrip::~Filmstrip() { stopWorker(); }

void Filmstrip::stopWorker()
{
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        quit_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable())
        thread_.join();
}

QSize Filmstrip::sizeHint() const { return {600, kThumbHeight + kBar + 2 * kMargin + 2}; }
QSize Filmstrip::minimumSizeHint() const { return {100, sizeHint().height()}; }

int Filmstrip::thumbWidth() const
{
    if (!recording_ || recording_->info().height <= 0)
        return kThumbHeight * 4 / 3;
    return std::max(8, int(std::lround(double(recording_->info().width) * kThumbHeight / recording_->info().height)));
}

void Filmstrip::setRecording(const tofmpi::Recording* recording, const tofmpi::ReviewProject* project)
{
    {
        // Waits for a frame the worker is reading from the previous recording; what it made
        // of it is dropped (another generation).
        const std::lock_guard<std::mutex> reading(readMutex_);
        const std::lock_guard<std::mutex> lock(mutex_);
        ++generation_;
        wanted_.clear();
        recording_ = recording;
    }
    project_ = project;
    cache_.clear();
    age_.clear();
    current_ = -1;
    first_ = 0;
    layoutFrames();
    update();
}

void Filmstrip::setCurrentFrame(int frame)
{
    current_ = frame;
    const int slots = std::max(1, (width() - 2 * kMargin + kGap) / (thumbWidth() + kGap));
    first_ = std::max(0, frame - slots / 2);
    layoutFrames();
    update();
}

void Filmstrip::layoutFrames()
{
    inView_.clear();
    if (!recording_)
        return;
    const int n = recording_->frameCount();
    const int slots = std::max(1, (width() - 2 * kMargin + kGap) / (thumbWidth() + kGap));
    first_ = std::clamp(first_, 0, std::max(0, n - slots));
    for (int k = 0; k < slots && first_ + k < n; ++k)
        inView_.push_back(first_ + k);
    requestMissing();
}

void Filmstrip::requestMissing()
{
    std::vector<int> missing;
    for (int f : inView_)
        if (!cache_.count(f))
            missing.push_back(f);
    // The shown frame's neighbours first.
    std::sort(missing.begin(), missing.end(),
              [this](int a, int b) { return std::abs(a - current_) < std::abs(b - current_); });
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        wanted_ = std::move(missing);
    }
    wake_.notify_all();
}

void Filmstrip::work()
{
#ifdef __linux__
    sched_param none{};
    (void)sched_setscheduler(0, SCHED_IDLE, &none); // only when a core would idle
#endif
    QPointer<Filmstrip> self(this);
    for (;;) {
        int frame = -1;
        const tofmpi::Recording* recording = nullptr;
        std::uint64_t generation = 0;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [this] { return quit_ || !wanted_.empty(); });
            if (quit_)
                return;
            frame = wanted_.front();
            wanted_.erase(wanted_.begin());
            recording = recording_;
            generation = generation_;
        }
        QImage image;
        {
            const std::lock_guard<std::mutex> reading(readMutex_);
            {
                // Still the same recording? setRecording() changes it only while holding readMutex_.
                const std::lock_guard<std::mutex> lock(mutex_);
                if (generation != generation_ || quit_ || !recording)
                    continue;
            }
            try {
                image = thumbnail(recording->readFrame(frame), kThumbHeight);
            } catch (const std::exception&) {
                image = QImage(); // an unreadable frame stays a placeholder
            }
        }
        QMetaObject::invokeMethod(
            this,
            [self, frame, generation, image] {
                if (!self || generation != self->generation_)
                    return;
                self->cache_[frame] = image;
                self->age_.push_back(frame);
                while (self->cache_.size() > kKeep && !self->age_.empty()) {
                    const int old = self->age_.front();
                    self->age_.pop_front();
                    if (std::find(self->inView_.begin(), self->inView_.end(), old) == self->inView_.end())
                        self->cache_.erase(old);
                }
                self->update();
            },
            Qt::QueuedConnection);
    }
}

int Filmstrip::frameAt(const QPoint& pos) const
{
    const int w = thumbWidth() + kGap;
    if (pos.x() < kMargin)
        return -1;
    const int k = (pos.x() - kMargin) / w;
    return k >= 0 && k < int(inView_.size()) ? inView_[std::size_t(k)] : -1;
}

QPoint Filmstrip::positionOf(int frame) const
{
    const auto it = std::find(inView_.begin(), inView_.end(), frame);
    if (it == inView_.end())
        return {-1, -1};
    const int tw = thumbWidth();
    return {kMargin + int(it - inView_.begin()) * (tw + kGap) + tw / 2, kMargin + kThumbHeight / 2};
}

void Filmstrip::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.fillRect(rect(), palette().window());
    const int tw = thumbWidth();
    for (std::size_t k = 0; k < inView_.size(); ++k) {
        const int f = inView_[k];
        const QRect box(kMargin + int(k) * (tw + kGap), kMargin, tw, kThumbHeight);
        const auto it = cache_.find(f);
        if (it != cache_.end() && !it->second.isNull())
            p.drawImage(box, it->second);
        else
            p.fillRect(box, QColor(70, 70, 70));
        tofmpi::FrameStatus status = tofmpi::FrameStatus::Pending;
        if (project_ && f < project_->frameCount())
            status = project_->frame(f).status;
        p.fillRect(QRect(box.left(), box.bottom() + 2, tw, kBar), statusColor(status));
        p.setPen(Qt::white);
        p.drawText(box.adjusted(3, 1, -2, -1), Qt::AlignLeft | Qt::AlignTop, QString::number(f));
        if (f == current_) {
            p.setPen(QPen(QColor(30, 110, 220), 2));
            p.drawRect(box.adjusted(0, 0, -1, kBar + 1));
        }
    }
}

void Filmstrip::mousePressEvent(QMouseEvent* event)
{
    const int f = frameAt(event->position().toPoint());
    if (f >= 0 && event->button() == Qt::LeftButton)
        Q_EMIT frameActivated(f);
}

void Filmstrip::wheelEvent(QWheelEvent* event)
{
    const int steps = event->angleDelta().y() / 120 + event->angleDelta().x() / 120;
    first_ -= steps * std::max(1, int(inView_.size()) / 4);
    layoutFrames();
    update();
}

void Filmstrip::resizeEvent(QResizeEvent*)
{
    if (current_ >= 0)
        setCurrentFrame(current_);
    else
        layoutFrames();
}

} // namespace tofmpi::gui
