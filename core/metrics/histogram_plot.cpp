#include "metrics/histogram_plot.h"

#include "common/error.h"
#include "common/files.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace tofmpi {

namespace {

using Rgb = std::array<unsigned char, 3>;

// The plot as primitives, so that SVG and PNG draw the same picture.
struct Box { double x, y, w, h; Rgb rgb; };
struct Line { double x1, y1, x2, y2; Rgb rgb; };
enum class Anchor { Left, Middle, Right };
struct Text { double x, y; std::string text; double size; Anchor anchor; };
struct Plot {
    int width = 0, height = 0;
    std::vector<Box> boxes;
    std::vector<Line> lines;
    std::vector<Text> texts;
};

void checkSeries(const std::vector<HistogramSeries>& series)
{
    if (series.empty())
        throwUsageError("a histogram plot needs at least one series");
    const Histogram& first = series.front().histogram;
    if (first.counts.empty())
        throwUsageError("histogram '" + series.front().name + "' has no bins");
    for (const auto& s : series)
        if (s.histogram.counts.size() != first.counts.size() || s.histogram.lo != first.lo ||
            s.histogram.hi != first.hi)
            throwUsageError("histogram '" + s.name + "' does not have the bins of '" + series.front().name + "'");
}

std::string number(double v, int digits = 3)
{
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

Plot layout(const std::string& title, const std::vector<HistogramSeries>& series, int width, int height)
{
    checkSeries(series);
    Plot p;
    p.width = width;
    p.height = height;
    const double left = 70, right = 20, top = 64, bottom = 70 + 18.0 * double(series.size());
    const double pw = width - left - right, ph = height - top - bottom;
    const Histogram& h0 = series.front().histogram;
    const std::size_t bins = h0.counts.size();
    std::size_t peak = 1;
    for (const auto& s : series)
        for (std::size_t c : s.histogram.counts)
            peak = std::max(peak, c);
    // A round axis maximum: 1, 2 or 5 times a power of ten.
    const double mag = std::pow(10.0, std::floor(std::log10(double(peak))));
    double ymax = mag;
    for (double f : {1.0, 2.0, 5.0, 10.0})
        if (f * mag >= double(peak)) {
            ymax = f * mag;
            break;
        }
    p.texts.push_back({width / 2.0, 28, title, 16, Anchor::Middle});
    const Rgb axis{60, 60, 60}, grid{220, 220, 220};
    for (int t = 0; t <= 5; ++t) {
        const double y = top + ph - ph * t / 5.0;
        p.lines.push_back({left, y, left + pw, y, t == 0 ? axis : grid});
        p.texts.push_back({left - 8, y + 4, number(ymax * t / 5.0, ymax >= 10 ? 0 : 1), 11, Anchor::Right});
    }
    p.lines.push_back({left, top, left, top + ph, axis});
    const double slot = pw / double(bins), group = slot * 0.8, bar = group / double(series.size());
    for (std::size_t b = 0; b < bins; ++b) {
        const double x0 = left + slot * double(b) + (slot - group) / 2;
        for (std::size_t s = 0; s < series.size(); ++s) {
            const double v = double(series[s].histogram.counts[b]) / ymax * ph;
            if (v > 0)
                p.boxes.push_back({x0 + bar * double(s), top + ph - v, bar * 0.92, v, series[s].rgb});
        }
    }
    const double step = (h0.hi - h0.lo) / double(bins);
    for (std::size_t b = 0; b <= bins; ++b) {
        const double x = left + slot * double(b);
        p.lines.push_back({x, top + ph, x, top + ph + 5, axis});
        if (bins <= 20 || b % (bins / 10) == 0)
            p.texts.push_back({x, top + ph + 18, number(h0.lo + step * double(b), 2), 11, Anchor::Middle});
    }
    p.texts.push_back({left + pw / 2, top + ph + 38, "curvature gradient (0.5: flat, symmetric noise)", 12, Anchor::Middle});
    p.texts.push_back({14, top - 10, "frames", 11, Anchor::Left}); // below a long title
    for (std::size_t s = 0; s < series.size(); ++s) {
        const double y = top + ph + 64 + 18.0 * double(s);
        p.boxes.push_back({left, y - 10, 14, 12, series[s].rgb});
        const Histogram& h = series[s].histogram;
        std::string label = series[s].name + ":  n " + std::to_string(h.n) + ",  mean " + number(h.mean) +
                            ",  std " + number(h.stddev);
        if (h.outside)
            label += ",  " + std::to_string(h.outside) + " outside the range";
        p.texts.push_back({left + 22, y, label, 12, Anchor::Left});
    }
    return p;
}

std::string hex(const Rgb& c)
{
    char buf[8];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
    return buf;
}

std::string xmlEscape(const std::string& s)
{
    std::string out;
    for (char c : s) {
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        default: out += c;
        }
    }
    return out;
}

} // namespace

std::array<unsigned char, 3> seriesColor(int index)
{
    static const Rgb colors[] = {{90, 110, 140}, {60, 160, 80}, {230, 120, 30}, {150, 80, 170}, {200, 60, 60}};
    return colors[std::size_t(index) % (sizeof colors / sizeof colors[0])];
}

void writeHistogramCsv(const std::string& path, const std::vector<HistogramSeries>& series)
{
    checkSeries(series);
    const Histogram& h0 = series.front().histogram;
    std::ostringstream out;
    out << "bin_lo,bin_hi";
    for (const auto& s : series)
        out << ',' << s.name;
    out << '\n';
    const double step = (h0.hi - h0.lo) / double(h0.counts.size());
    for (std::size_t b = 0; b < h0.counts.size(); ++b) {
        out << number(h0.lo + step * double(b), 4) << ',' << number(h0.lo + step * double(b + 1), 4);
        for (const auto& s : series)
            out << ',' << s.histogram.counts[b];
        out << '\n';
    }
    const auto row = [&](const char* name, auto value) {
        out << name << ',';
        for (const auto& s : series)
            out << ',' << value(s.histogram);
        out << '\n';
    };
    row("n", [](const Histogram& h) { return std::to_string(h.n); });
    row("outside", [](const Histogram& h) { return std::to_string(h.outside); });
    row("mean", [](const Histogram& h) { return number(h.mean, 6); });
    row("std", [](const Histogram& h) { return number(h.stddev, 6); });
    const std::string s = out.str();
    writeFileAtomically(path, QByteArray(s.data(), qsizetype(s.size())));
}

void writeHistogramSvg(const std::string& path, const std::string& title, const std::vector<HistogramSeries>& series)
{
    const Plot p = layout(title, series, 900, 520);
    std::ostringstream out;
    out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
        << p.width << "\" height=\"" << p.height << "\" viewBox=\"0 0 " << p.width << ' ' << p.height
        << "\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    for (const auto& l : p.lines)
        out << "<line x1=\"" << l.x1 << "\" y1=\"" << l.y1 << "\" x2=\"" << l.x2 << "\" y2=\"" << l.y2
            << "\" stroke=\"" << hex(l.rgb) << "\"/>\n";
    for (const auto& b : p.boxes)
        out << "<rect x=\"" << b.x << "\" y=\"" << b.y << "\" width=\"" << b.w << "\" height=\"" << b.h
            << "\" fill=\"" << hex(b.rgb) << "\"/>\n";
    for (const auto& t : p.texts) {
        const char* anchor = t.anchor == Anchor::Left ? "start" : t.anchor == Anchor::Middle ? "middle" : "end";
        out << "<text x=\"" << t.x << "\" y=\"" << t.y << "\" font-size=\"" << t.size << "\" text-anchor=\""
            << anchor << "\">" << xmlEscape(t.text) << "</text>\n";
    }
    out << "</svg>\n";
    const std::string s = out.str();
    writeFileAtomically(path, QByteArray(s.data(), qsizetype(s.size())));
}

void writeHistogramPng(const std::string& path, const std::string& title, const std::vector<HistogramSeries>& series,
                       int width, int height)
{
    if (width < 300 || height < 200 || width > 8000 || height > 8000)
        throwUsageError("histogram images must be 300..8000 x 200..8000 pixels");
    const Plot p = layout(title, series, width, height);
    cv::Mat img(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
    const auto bgr = [](const Rgb& c) { return cv::Scalar(c[2], c[1], c[0]); };
    for (const auto& l : p.lines)
        cv::line(img, {int(std::lround(l.x1)), int(std::lround(l.y1))}, {int(std::lround(l.x2)), int(std::lround(l.y2))},
                 bgr(l.rgb), 1, cv::LINE_AA);
    for (const auto& b : p.boxes)
        cv::rectangle(img, cv::Rect(int(std::lround(b.x)), int(std::lround(b.y)), std::max(1, int(std::lround(b.w))),
                                    std::max(1, int(std::lround(b.h)))),
                      bgr(b.rgb), cv::FILLED);
    for (const auto& t : p.texts) {
        const double scale = t.size / 24.0;
        int baseline = 0;
        const cv::Size sz = cv::getTextSize(t.text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
        const double x = t.anchor == Anchor::Left ? t.x : t.anchor == Anchor::Middle ? t.x - sz.width / 2.0 : t.x - sz.width;
        cv::putText(img, t.text, {int(std::lround(x)), int(std::lround(t.y))}, cv::FONT_HERSHEY_SIMPLEX, scale,
                    cv::Scalar(30, 30, 30), 1, cv::LINE_AA);
    }
    std::vector<unsigned char> bytes;
    if (!cv::imencode(".png", img, bytes))
        throwOutputError(path, "the PNG encoder failed");
    writeFileAtomically(path, QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size())));
}

} // namespace tofmpi
