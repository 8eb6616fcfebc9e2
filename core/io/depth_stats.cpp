#include "io/depth_stats.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tofmpi {

DepthStats depthStats(const cv::Mat& depthMm)
{
    DepthStats s;
    cv::Mat d;
    depthMm.convertTo(d, CV_32F);
    s.pixels = d.total();
    std::vector<float> v;
    v.reserve(s.pixels);
    double sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < s.pixels; ++i) {
        const float x = d.at<float>(int(i));
        if (x > 0 && std::isfinite(x)) {
            v.push_back(x);
            sum += x;
            sum2 += double(x) * x;
        }
    }
    s.valid = v.size();
    if (v.empty())
        return s;
    const auto [mn, mx] = std::minmax_element(v.begin(), v.end());
    s.minMm = *mn;
    s.maxMm = *mx;
    s.meanMm = sum / double(v.size());
    s.stdMm = std::sqrt(std::max(0.0, sum2 / double(v.size()) - s.meanMm * s.meanMm));
    std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
    s.medianMm = v[v.size() / 2];
    return s;
}

} // namespace tofmpi
