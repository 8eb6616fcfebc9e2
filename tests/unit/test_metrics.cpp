// The curvature gradient against closed forms on analytic surfaces, its invariances, the
// paper's FPN output cloud, and histograms.

#include "common/error.h"
#include "geometry/cloud.h"
#include "io/recording.h"
#include "metrics/curvature.h"
#include "metrics/histogram_plot.h"
#include "support/test_support.h"

#include <Eigen/Geometry>

#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <random>

using namespace tofmpi;

namespace {

/// Points of a surface z = f(x, y) over a square of side 2 * half, in plane coordinates
/// (z towards the camera), moved by a rigid pose to lie about `distance` in front of it.
struct Surface {
    PointSet pts;
    std::vector<double> z; ///< analytic height of every point
};

Surface makeSurface(const std::function<double(double, double)>& f, double half, int n,
                    const Eigen::Isometry3d& pose, double noise = 0, unsigned seed = 1)
{
    Surface s;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-noise, noise);
    s.pts.width = n;
    s.pts.height = n;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = -half + 2 * half * i / (n - 1), y = -half + 2 * half * j / (n - 1);
            const double z = f(x, y) + (noise > 0 ? u(rng) : 0.0);
            s.z.push_back(z);
            // Plane coordinates: z along the normal that faces the camera (-Z of the camera).
            const Eigen::Vector3d p = pose * Eigen::Vector3d(x, y, -z);
            s.pts.x.push_back(float(p.x()));
            s.pts.y.push_back(float(p.y()));
            s.pts.z.push_back(float(p.z()));
            s.pts.pixel.push_back(std::uint32_t(j * n + i));
        }
    return s;
}

double closedForm(const std::vector<double>& z)
{
    const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
    double mean = 0;
    for (double v : z)
        mean += v;
    mean /= double(z.size());
    return (*mx - mean) / (*mx - *mn);
}

Eigen::Isometry3d pose(double rx, double ry, double distance)
{
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translate(Eigen::Vector3d(0.1, -0.2, distance));
    T.rotate(Eigen::AngleAxisd(rx, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(ry, Eigen::Vector3d::UnitY()));
    return T;
}

CurvatureParams absolute(double t)
{
    CurvatureParams p;
    p.thresholdM = t;
    return p;
}

} // namespace

class TestMetrics : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void equationFiveEqualsTheClosedForm()
    {
        std::mt19937 rng(3);
        std::normal_distribution<double> g(0, 1);
        std::vector<double> z(5000);
        for (auto& v : z)
            v = g(rng) + (v > 2 ? 3 : 0);
        QVERIFY(std::abs(curvatureGradientLiteral(z) - closedForm(z)) < 1e-12);
    }

    void bumpAndDentMatchTheirClosedForms()
    {
        const double h = 0.03, r = 0.25;
        auto bump = [&](double x, double y) { return h * std::exp(-(x * x + y * y) / (2 * 0.05 * 0.05)); };
        auto dent = [&](double x, double y) {
            const double q = (x * x + y * y) / (r * r);
            return q < 1 ? -h * (1 - q) : 0.0; // a paraboloid bowl pressed into the plane
        };
        for (auto [name, f] : {std::pair{"bump", std::function<double(double, double)>(bump)},
                               std::pair{"paraboloid dent", std::function<double(double, double)>(dent)}}) {
            const Surface s = makeSurface(f, 1.0, 201, pose(0.4, -0.2, 2.5));
            const CurvatureResult c = curvatureGradient(s.pts, absolute(h * 1.2), "surface");
            const double expect = closedForm(s.z);
            qInfo("%s: cg %.5f, closed form %.5f", name, c.curvatureGradient, expect);
            QVERIFY2(std::abs(c.curvatureGradient - expect) < 2e-3, name);
            QCOMPARE(c.inliers, s.pts.size());
            QVERIFY(c.plane.d > 0);
        }
    }

    void tiltedNoisyPlaneIsOneHalf()
    {
        const Surface s = makeSurface([](double, double) { return 0.0; }, 1.5, 151, pose(1.1, 0.3, 3.0), 0.004);
        const CurvatureResult c = curvatureGradient(s.pts, CurvatureParams{}, "plane");
        QVERIFY2(std::abs(c.curvatureGradient - 0.5) < 0.03, qPrintable(QString::number(c.curvatureGradient)));
        QVERIFY(std::abs(c.robustGradient - 0.5) < 0.03);
        // Uniform noise of +-4 mm: RMS 4 / sqrt(3) mm.
        QVERIFY(std::abs(c.planeRms - 0.004 / std::sqrt(3.0)) < 3e-4);
    }

    void invariantToScaleAndPose()
    {
        auto f = [](double x, double y) { return 0.02 * std::exp(-((x - 0.3) * (x - 0.3) + y * y) / 0.02); };
        const Surface a = makeSurface(f, 1.0, 151, pose(0.5, 0.1, 2.0), 0.002, 7);
        const Surface b = makeSurface(f, 1.0, 151, pose(-0.3, 0.6, 4.0), 0.002, 7);
        PointSet scaled = a.pts;
        for (std::size_t i = 0; i < scaled.size(); ++i) {
            scaled.x[i] *= 1000;
            scaled.y[i] *= 1000;
            scaled.z[i] *= 1000;
        }
        const double ca = curvatureGradient(a.pts, CurvatureParams{}, "a").curvatureGradient;
        const double cb = curvatureGradient(b.pts, CurvatureParams{}, "b").curvatureGradient;
        const double cs = curvatureGradient(scaled, CurvatureParams{}, "scaled").curvatureGradient;
        qInfo("cg pose A %.5f, pose B %.5f, x1000 %.5f", ca, cb, cs);
        QVERIFY(std::abs(ca - cs) < 1e-3);
        QVERIFY(std::abs(ca - cb) < 0.01);
    }

    void paperFpnOutputCloud()
    {
        TOFMPI_REQUIRE_SHARED("data/real/paper_fpn_output_640x360.pcd");
        const auto rec = openRecording(test::sharedPath("data/real/paper_fpn_output_640x360.pcd"));
        const Frame f = rec->readFrame(0);
        const CurvatureResult c = curvatureGradient(f, CurvatureParams{});
        qInfo("paper FPN output: cg %.4f robust %.4f, %zu of %zu points on the largest plane, rms %.5f",
              c.curvatureGradient, c.robustGradient, c.inliers, c.points, c.planeRms);
        QVERIFY(c.curvatureGradient > 0 && c.curvatureGradient < 1);
        QVERIFY(c.robustGradient >= 0 && c.robustGradient <= 1);
        QVERIFY(c.inliers > c.points / 4); // the floor fills the lower part of the image
        QVERIFY(c.plane.normal.y() < -0.8); // ... and it is the floor (normal up, -Y)
        // Same cloud in millimetres: same value.
        OpenOptions mm;
        mm.pcdUnitMetres = 1000;
        const CurvatureResult cm = curvatureGradient(openRecording(test::sharedPath("data/real/paper_fpn_output_640x360.pcd"), mm)->readFrame(0), CurvatureParams{});
        QVERIFY(std::abs(cm.curvatureGradient - c.curvatureGradient) < 1e-3);
    }

    void degenerateInputIsAnError()
    {
        PointSet few;
        few.x = {0, 1, 0};
        few.y = {0, 0, 1};
        few.z = {1, 1, 1};
        few.pixel = {0, 1, 2};
        QVERIFY_THROWS_EXCEPTION(Error, curvatureGradient(few, CurvatureParams{}, "few"));
        CurvatureParams bad;
        bad.thresholdRelative = 0;
        QVERIFY_THROWS_EXCEPTION(Error, bad.validate());
        bad = CurvatureParams{};
        bad.lowPercentile = 60;
        bad.highPercentile = 40;
        QVERIFY_THROWS_EXCEPTION(Error, bad.validate());
    }

    void histograms()
    {
        const Histogram h = histogram({0.0, 0.05, 0.1, 0.55, 1.0, 1.5, -0.1, std::nan("")}, 10);
        QCOMPARE(int(h.counts.size()), 10);
        QCOMPARE(h.counts[0], std::size_t(2));
        QCOMPARE(h.counts[1], std::size_t(1));
        QCOMPARE(h.counts[5], std::size_t(1));
        QCOMPARE(h.counts[9], std::size_t(1)); // 1.0 falls in the last bin
        QCOMPARE(h.n, std::size_t(7));
        QCOMPARE(h.outside, std::size_t(2));
        QVERIFY(std::abs(h.mean - (0.0 + 0.05 + 0.1 + 0.55 + 1.0 + 1.5 - 0.1) / 7) < 1e-12);
        QVERIFY(h.stddev > 0);
        QCOMPARE(int(histogram({0.5}, 4).counts[2]), 1);
        QVERIFY_THROWS_EXCEPTION(Error, histogram({0.5}, 0));
        QVERIFY_THROWS_EXCEPTION(Error, histogram({0.5}, 10, 1, 1));
    }

    void histogramFiles()
    {
        QTemporaryDir tmp;
        const std::vector<HistogramSeries> series = {
            {"raw", histogram({0.42, 0.45, 0.61}, 10), seriesColor(0)},
            {"corrected & <gt>", histogram({0.5, 0.52, 0.55}, 10), seriesColor(2)}};
        const std::string csv = tmp.filePath("h.csv").toStdString(), svg = tmp.filePath("h.svg").toStdString(),
                          png = tmp.filePath("h.png").toStdString();
        writeHistogramCsv(csv, series);
        const QStringList lines = QString::fromUtf8(test::readBytes(csv)).split('\n', Qt::SkipEmptyParts);
        QCOMPARE(lines.size(), 1 + 10 + 4);
        QCOMPARE(lines[0], QString("bin_lo,bin_hi,raw,corrected & <gt>"));
        QCOMPARE(lines[5], QString("0.4000,0.5000,2,0"));
        QCOMPARE(lines[6], QString("0.5000,0.6000,0,3"));
        QCOMPARE(lines[11], QString("n,,3,3"));
        writeHistogramSvg(svg, "title", series);
        QXmlStreamReader xml(test::readBytes(svg));
        int rects = 0;
        QStringList texts;
        while (!xml.atEnd()) {
            if (xml.readNext() == QXmlStreamReader::StartElement) {
                rects += xml.name() == QLatin1String("rect");
                if (xml.name() == QLatin1String("text"))
                    texts << xml.readElementText();
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QCOMPARE(rects, 1 + 3 + 2); // background, the 3 non-empty bars, legend swatches
        QVERIFY(texts.contains("title"));
        QVERIFY(texts.filter("corrected & <gt>:  n 3,  mean 0.523").size() == 1);
        writeHistogramPng(png, "title", series, 640, 400);
        const cv::Mat img = cv::imread(png, cv::IMREAD_COLOR);
        QCOMPARE(img.cols, 640);
        QCOMPARE(img.rows, 400);
        // Some pixels have the corrected series' colour (orange: B 30, G 120, R 230).
        cv::Mat orange;
        cv::inRange(img, cv::Scalar(30, 120, 230), cv::Scalar(30, 120, 230), orange);
        QVERIFY(cv::countNonZero(orange) > 1000);
        // Series with other bins, and an unwritable file, are errors.
        const std::vector<HistogramSeries> mixed = {series[0], {"x", histogram({0.5}, 5), seriesColor(1)}};
        QVERIFY_THROWS_EXCEPTION(Error, writeHistogramCsv(csv, mixed));
        QVERIFY_THROWS_EXCEPTION(Error, writeHistogramPng(tmp.filePath("no/such/dir/h.png").toStdString(), "t", series));
    }
};

QTEST_GUILESS_MAIN(TestMetrics)
#include "test_metrics.moc"
