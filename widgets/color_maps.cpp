#include "color_maps.h"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace tofmpi::gui {

namespace {

using Table = std::array<QRgb, 256>;

/// Piecewise-linear table through evenly spaced anchor colours.
template <std::size_t N>
Table tableThrough(const int (&anchors)[N][3])
{
    Table t{};
    for (int i = 0; i < 256; ++i) {
        const double x = double(i) / 255.0 * double(N - 1);
        const auto k = std::min<std::size_t>(N - 2, std::size_t(x));
        const double f = x - double(k);
        int c[3];
        for (int j = 0; j < 3; ++j)
            c[j] = int(std::lround(anchors[k][j] * (1.0 - f) + anchors[k + 1][j] * f));
        t[std::size_t(i)] = qRgb(c[0], c[1], c[2]);
    }
    return t;
}

// Viridis (matplotlib) at t = 0, 1/8, ..., 1.
constexpr int kViridis[9][3] = {{68, 1, 84},    {72, 40, 120},  {62, 73, 137},
                                {49, 104, 142}, {38, 130, 142}, {31, 158, 137},
                                {53, 183, 121}, {110, 206, 88}, {253, 231, 37}};
// Cool-warm diverging map: blue (negative) - light grey (0) - red (positive).
constexpr int kDiverging[5][3] = {
    {59, 76, 192}, {141, 176, 254}, {221, 221, 221}, {244, 154, 123}, {180, 4, 38}};

} // namespace

QString colorMapName(ColorMap map)
{
    switch (map) {
    case ColorMap::Turbo: return QCoreApplication::translate("ColorMap", "Turbo");
    case ColorMap::Viridis: return QCoreApplication::translate("ColorMap", "Viridis");
    case ColorMap::Grey: return QCoreApplication::translate("ColorMap", "Grey");
    case ColorMap::Diverging: return QCoreApplication::translate("ColorMap", "Diverging");
    }
    return {};
}

QStringList depthColorMapNames()
{
    return {colorMapName(ColorMap::Turbo), colorMapName(ColorMap::Viridis),
            colorMapName(ColorMap::Grey)};
}

QRgb turboColor(float t)
{
    // Published polynomial approximation of Turbo (coefficients of 1, t, ..., t^5).
    static constexpr double r[6] = {0.13572138, 4.61539260, -42.66032258, 132.13108234,
                                    -152.94239396, 59.28637943};
    static constexpr double g[6] = {0.09140261, 2.19418839, 4.84296658, -14.18503333,
                                    4.27729857, 2.82956604};
    static constexpr double b[6] = {0.10667330, 12.64194608, -60.58204836, 110.36276771,
                                    -89.90310912, 27.34824973};
    const double x = std::isfinite(t) ? std::clamp(double(t), 0.0, 1.0) : 0.0;
    auto poly = [x](const double* c) {
        const double v = c[0] + x * (c[1] + x * (c[2] + x * (c[3] + x * (c[4] + x * c[5]))));
        return int(std::lround(std::clamp(v, 0.0, 1.0) * 255.0));
    };
    return qRgb(poly(r), poly(g), poly(b));
}

const QRgb* colorTable(ColorMap map)
{
    static const Table turbo = [] {
        Table t{};
        for (int i = 0; i < 256; ++i)
            t[std::size_t(i)] = turboColor(float(i) / 255.f);
        return t;
    }();
    static const Table viridis = tableThrough(kViridis);
    static const Table diverging = tableThrough(kDiverging);
    static const Table grey = [] {
        Table t{};
        for (int i = 0; i < 256; ++i)
            t[std::size_t(i)] = qRgb(i, i, i);
        return t;
    }();
    switch (map) {
    case ColorMap::Turbo: return turbo.data();
    case ColorMap::Viridis: return viridis.data();
    case ColorMap::Grey: return grey.data();
    case ColorMap::Diverging: return diverging.data();
    }
    return turbo.data();
}

QRgb mapColor(ColorMap map, float t)
{
    const float x = std::isfinite(t) ? std::clamp(t, 0.f, 1.f) : 0.f;
    return colorTable(map)[int(x * 255.f + 0.5f)];
}

float positiveQuantile(const cv::Mat& values, double q, float otherwise)
{
    std::vector<float> v;
    if (values.type() == CV_32FC1)
        for (int i = 0; i < int(values.total()); ++i)
            if (values.at<float>(i) > 0)
                v.push_back(values.at<float>(i));
    if (v.empty())
        return otherwise;
    const std::size_t k = std::min(v.size() - 1, std::size_t(q * double(v.size())));
    std::nth_element(v.begin(), v.begin() + long(k), v.end());
    return v[k];
}

} // namespace tofmpi::gui
