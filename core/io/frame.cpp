#include "io/frame.h"

#include <cstring>

namespace tofmpi {

std::string frameContext(const Frame& f)
{
    const std::string n = "frame " + std::to_string(f.index);
    return f.meta.sourceFile.empty() ? n : f.meta.sourceFile + ": " + n;
}

PointCloud frameCloud(const Frame& frame)
{
    if (!frame.points.empty()) {
        PointCloud c;
        c.width = frame.points.cols;
        c.height = frame.points.rows;
        c.points.resize(frame.points.total());
        std::memcpy(static_cast<void*>(c.points.data()), frame.points.ptr<float>(0), frame.points.total() * 12);
        return c;
    }
    return depthToCloud(frame.depth, frame.camera);
}

} // namespace tofmpi
