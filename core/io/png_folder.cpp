// 16-bit PNG depth images: one file, or a folder of them (sorted by name). Single-channel depth
// in mm, or the reference dataset's 3-channel layout ("DDD": depth in every channel).

#include "common/error.h"
#include "common/files.h"
#include "io/readers.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cstring>

namespace tofmpi::detail {

namespace {

/// "f2.png" < "f10.png": digit runs compare by value, the rest by character (locale-free, so
/// the frame order is the same on every machine).
bool naturalLess(const QString& a, const QString& b)
{
    int i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (a[i].isDigit() && b[j].isDigit()) {
            int ie = i, je = j;
            while (ie < a.size() && a[ie].isDigit())
                ++ie;
            while (je < b.size() && b[je].isDigit())
                ++je;
            const QString da = a.mid(i, ie - i).remove(QRegularExpression("^0+(?=.)"));
            const QString db = b.mid(j, je - j).remove(QRegularExpression("^0+(?=.)"));
            if (da.size() != db.size())
                return da.size() < db.size();
            if (da != db)
                return da < db;
            i = ie;
            j = je;
        } else {
            if (a[i] != b[j])
                return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

class PngRecording final : public Recording {
public:
    PngRecording(const std::string& path, const OpenOptions& options)
    {
        info_.path = path;
        info_.format = Format::PngFolder;
        const QFileInfo fi(QString::fromStdString(path));
        if (fi.isDir()) {
            QDir dir(fi.absoluteFilePath());
            QStringList names = dir.entryList({"*.png", "*.PNG"}, QDir::Files);
            std::sort(names.begin(), names.end(), naturalLess);
            for (const QString& n : names)
                files_.push_back(dir.filePath(n).toStdString());
            info_.formatDetail = "folder of 16-bit PNG depth images";
        } else {
            files_.push_back(path);
            info_.formatDetail = "16-bit PNG depth image";
        }
        if (files_.empty())
            throwInputError(path, "folder holds no PNG depth images");
        const cv::Mat first = load(files_.front());
        info_.frames = int(files_.size());
        info_.width = first.cols;
        info_.height = first.rows;
        channels_ = first.channels();
        info_.planes = {"depth"};
        info_.header["channels"] = std::to_string(channels_);
        if (channels_ == 3)
            info_.header["layout"] = "3-channel (reference dataset DDD); depth from channel 0";
        for (const auto& f : files_)
            info_.bytes += std::uint64_t(QFileInfo(QString::fromStdString(f)).size());
        resolveCamera(options, std::nullopt, DepthKind::Z);
    }

protected:
    Frame readFrameImpl(int index) const override
    {
        const std::string& file = files_[std::size_t(index)];
        const cv::Mat img = load(file);
        if (img.cols != info_.width || img.rows != info_.height || img.channels() != channels_)
            throwInputError(file, "frame " + std::to_string(index) + " is " +
                                      std::to_string(img.cols) + "x" + std::to_string(img.rows) +
                                      "x" + std::to_string(img.channels()) +
                                      ", the first image is " + std::to_string(info_.width) + "x" +
                                      std::to_string(info_.height) + "x" +
                                      std::to_string(channels_));
        Frame f;
        cv::Mat plane;
        if (img.channels() == 1)
            plane = img;
        else
            cv::extractChannel(img, plane, 0);
        plane.convertTo(f.depth, CV_32F);
        f.meta.sourceFile = file;
        f.meta.frameNumber = std::uint32_t(index);
        f.camera = info_.camera;
        return f;
    }

private:
    static cv::Mat load(const std::string& file)
    {
        if (!QFileInfo::exists(QString::fromStdString(file)))
            throwInputError(file, "no such file");
        // Only PNG reaches the decoder (OpenCV would try every format it knows: JPEG 2000,
        // TIFF...), and only with a plausible size (a small file must not claim a huge image).
        QByteArray bytes = readWholeFile(file, std::int64_t(1) << 30);
        const auto* d = reinterpret_cast<const std::uint8_t*>(bytes.constData());
        if (!probePng(d, std::uint64_t(bytes.size())))
            throwInputError(file, "not a PNG file (no PNG signature)");
        if (bytes.size() < 33 || std::memcmp(d + 12, "IHDR", 4) != 0)
            throwInputError(file, "truncated PNG (no image header)");
        const std::uint64_t w = (std::uint64_t(d[16]) << 24) | (d[17] << 16) | (d[18] << 8) | d[19];
        const std::uint64_t h = (std::uint64_t(d[20]) << 24) | (d[21] << 16) | (d[22] << 8) | d[23];
        if (w == 0 || h == 0 || w > 16384 || h > 16384)
            throwInputError(file, "PNG header claims an implausible size " + std::to_string(w) + "x" +
                                      std::to_string(h) + " (at most 16384x16384)");
        cv::Mat img;
        try {
            img = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, bytes.data()), cv::IMREAD_UNCHANGED);
        } catch (const cv::Exception& e) {
            throwInputError(file, std::string("cannot decode PNG: ") + e.what());
        }
        if (img.empty())
            throwInputError(file, "cannot decode PNG (corrupt or unreadable)");
        if (img.depth() != CV_16U)
            throwInputError(file, "PNG is not 16-bit; depth images must be 16-bit millimetres");
        if (img.channels() != 1 && img.channels() != 3)
            throwInputError(file, "PNG has " + std::to_string(img.channels()) +
                                      " channels; expected 1 (depth) or 3 (reference layout)");
        return img;
    }

    std::vector<std::string> files_;
    int channels_ = 1;
};

} // namespace

bool probePng(const std::uint8_t* d, std::uint64_t size)
{
    static const std::uint8_t magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    return size >= 8 && std::equal(magic, magic + 8, d);
}

std::unique_ptr<Recording> openPngFolder(const std::string& path, const OpenOptions& options)
{
    return std::make_unique<PngRecording>(path, options);
}

} // namespace tofmpi::detail
