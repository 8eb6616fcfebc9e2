// The curvature gradient against closed forms on analytic surfaces, its invariances, the
// paper's FPN output cloud, and histograms.

#include "common/error.h"
#include "geometry/cloud.h"
#include "io/recording.h"
#include "metrics/curvature.h"
#include "metrics/frame_curvature.h"
#include "groundtruth/groundtruth.h"
#include "io/frame.h"
#include "synth/synth.h"
#include "metrics/histogram_plot.h"
#include "support/test_support.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <random>
#include <set>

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

/// Equation 5's closed form in the least-squares definition, from the analytic heights: the
/// orthogonal-regression plane of (x, y, z) in the surface's own coordinates (z towards the
/// camera), z measured from it. Independent of the pose and of float rounding.
double leastSquaresClosedForm(const Surface& s, int n, double half)
{
    std::vector<Eigen::Vector3d> q;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            q.emplace_back(-half + 2 * half * i / (n - 1), -half + 2 * half * j / (n - 1), s.z[std::size_t(j * n + i)]);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const auto& v : q)
        c += v;
    c /= double(q.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& v : q)
        C += (v - c) * (v - c).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    Eigen::Vector3d nrm = es.eigenvectors().col(0);
    if (nrm.z() < 0)
        nrm = -nrm;
    std::vector<double> z;
    for (const auto& v : q)
        z.push_back(nrm.dot(v - c));
    const auto [mn, mx] = std::minmax_element(z.begin(), z.end());
    return *mx - *mn > 1e-12 ? *mx / (*mx - *mn) : 0.5; // the mean of z is 0
}

using SurfaceFn = std::function<double(double, double)>;

/// The analytic test surfaces, over a square of side 2: heights of a few centimetres.
std::vector<std::pair<const char*, SurfaceFn>> analyticSurfaces(double scale)
{
    const double a = 0.03 * scale, w = 0.25 * scale;
    return {
        {"tilted plane", [](double, double) { return 0.0; }},
        {"paraboloid bowl", [=](double x, double y) { return a * (x * x + y * y) / (2 * scale * scale); }},
        {"bump", [=](double x, double y) { return a * std::exp(-(x * x + y * y) / (2 * w * w)); }},
        {"saddle", [=](double x, double y) { return a * (x * x - y * y) / (scale * scale); }},
    };
}

/// An organized floor seen from above at 2.5 m: a plane with noise whose far side (x > 0.3)
/// is pushed away from the camera by up to `mpi` metres, as multipath does.
PointSet floorWithTail(int n, double mpi, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0, 0.002);
    PointSet p;
    p.width = p.height = n;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const double x = -1 + 2.0 * i / (n - 1), y = -1 + 2.0 * j / (n - 1);
            const double push = x > 0.3 ? mpi * (x - 0.3) / 0.7 : 0.0;
            p.x.push_back(float(x));
            p.y.push_back(float(y));
            p.z.push_back(float(2.5 + push + g(rng)));
            p.pixel.push_back(std::uint32_t(j * n + i));
        }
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

    void leastSquaresClosedForms()
    {
        // Every surface in the band (the threshold is twice its height range): the metric's
        // plane is the least-squares plane of all its points, and equation 5 in its coordinates
        // is computed here from the analytic heights.
        int checked = 0;
        for (const double half : {0.5, 2.0})
            for (const double noise : {0.0, 0.003})
                for (const auto& [name, f] : analyticSurfaces(half))
                    for (const auto& T : {pose(0.4, -0.2, 2.5), pose(-0.7, 0.5, 4.0), pose(1.1, 0.3, 1.5)}) {
                        const int n = 121;
                        const Surface s = makeSurface(f, half, n, T, noise, unsigned(7 + checked));
                        const auto [mn, mx] = std::minmax_element(s.z.begin(), s.z.end());
                        const CurvatureResult c = curvatureGradient(s.pts, absolute(2 * (*mx - *mn) + 1e-3), name);
                        const double expect = leastSquaresClosedForm(s, n, half);
                        QVERIFY2(c.converged, name);
                        QCOMPARE(c.inliers, s.pts.size());
                        QVERIFY2(std::abs(c.curvatureGradient - expect) <= 0.005,
                                 qPrintable(QString("%1 (half %2, noise %3): cg %4, closed form %5")
                                                .arg(name).arg(half).arg(noise).arg(c.curvatureGradient).arg(expect)));
                        // Off the plane by less than float resolution is flat: one half.
                        if (noise == 0 && std::string(name) == "tilted plane")
                            QCOMPARE(c.curvatureGradient, 0.5);
                        ++checked;
                    }
        QCOMPARE(checked, 2 * 2 * 4 * 3);
    }

    void independentOfTheSeed_data()
    {
        QTest::addColumn<int>("surface");
        QTest::addColumn<double>("height");
        QTest::addColumn<double>("noise");
        // The default relative band (0.02 of the median depth: 5 cm at 2.5 m): surfaces whose
        // height is near the band, where many RANSAC planes tie, and one taller than it.
        for (int k = 0; k < 4; ++k)
            for (const double h : {0.03, 0.045, 0.08})
                for (const double noise : {0.0, 0.002})
                    QTest::newRow(qPrintable(QString("%1 %2 m noise %3").arg(analyticSurfaces(1)[std::size_t(k)].first).arg(h).arg(noise)))
                        << k << h << noise;
    }

    void independentOfTheSeed()
    {
        QFETCH(int, surface);
        QFETCH(double, height);
        QFETCH(double, noise);
        const SurfaceFn f0 = analyticSurfaces(1.0)[std::size_t(surface)].second;
        const SurfaceFn f = [&](double x, double y) { return f0(x, y) / 0.03 * height; };
        const Surface s = makeSurface(f, 1.0, 201, pose(0.5, -0.3, 2.5), noise, 11);
        double lo = 1, hi = 0;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            CurvatureParams p;
            p.seed = seed;
            const double cg = curvatureGradient(s.pts, p, "surface").curvatureGradient;
            lo = std::min(lo, cg);
            hi = std::max(hi, cg);
        }
        qInfo("over 10 seeds: %.5f .. %.5f", lo, hi);
        QVERIFY2(hi - lo <= 0.005, qPrintable(QString("spread %1").arg(hi - lo)));
    }

    void realCloudIndependentOfTheSeed()
    {
        TOFMPI_REQUIRE_SHARED("data/real/paper_fpn_output_640x360.pcd");
        const Frame f = openRecording(test::sharedPath("data/real/paper_fpn_output_640x360.pcd"))->readFrame(0);
        const PointSet pts = PointSet::fromFrame(f);
        double lo = 1, hi = 0;
        std::size_t inliersLo = pts.size(), inliersHi = 0;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            CurvatureParams p;
            p.seed = seed;
            const CurvatureResult c = curvatureGradient(pts, p, "paper FPN output");
            lo = std::min(lo, c.curvatureGradient);
            hi = std::max(hi, c.curvatureGradient);
            inliersLo = std::min(inliersLo, c.inliers);
            inliersHi = std::max(inliersHi, c.inliers);
        }
        qInfo("paper FPN output over 10 seeds: cg %.5f .. %.5f, inliers %zu .. %zu", lo, hi, inliersLo, inliersHi);
        QVERIFY2(hi - lo <= 0.005, qPrintable(QString("spread %1").arg(hi - lo)));
    }

    void twoPlanesOfASizeTheLargerWins()
    {
        // A floor and a wall of nearly one size (51 : 49), noisy: the RANSAC draws of some seeds
        // meet the wall first. Every seed measures the floor, the larger.
        std::mt19937 rng(21);
        std::normal_distribution<double> g(0, 0.003);
        PointSet pts;
        pts.width = 200;
        pts.height = 200;
        for (int v = 0; v < 200; ++v)
            for (int u = 0; u < 200; ++u) {
                const double x = -1 + 2.0 * u / 199;
                Eigen::Vector3d q;
                if (v < 98) // the wall: z = 3
                    q = {x, -1 + 1.0 * v / 97, 3.0 + g(rng)};
                else // the floor: y = 0.8, from z = 1.5 to 3
                    q = {x, 0.8 + g(rng), 1.5 + 1.5 * (v - 98) / 101.0};
                pts.x.push_back(float(q.x()));
                pts.y.push_back(float(q.y()));
                pts.z.push_back(float(q.z()));
                pts.pixel.push_back(std::uint32_t(v * 200 + u));
            }
        std::set<std::size_t> inliers;
        std::set<double> values;
        for (std::uint64_t seed = 1; seed <= 10; ++seed) {
            CurvatureParams p;
            p.seed = seed;
            p.thresholdM = 0.02;
            const CurvatureResult c = curvatureGradient(pts, p, "floor and wall");
            QVERIFY2(std::abs(c.plane.normal.y()) > 0.99, qPrintable(QString("seed %1 measured the wall").arg(seed)));
            inliers.insert(c.inliers);
            values.insert(c.curvatureGradient);
        }
        QCOMPARE(int(inliers.size()), 1);
        QCOMPARE(int(values.size()), 1);
    }

    void rawGroundTruthAndCorrectedOnOnePixelSet()
    {
        // The corrected cloud is the raw one without its most displaced pixels (a correction
        // that left holes where multipath was strongest). On one pixel set the two are the
        // same points and measure the same; each on its own plane they do not.
        const PointSet raw = floorWithTail(160, 0.04, 5);
        PointSet truth = raw, corrected;
        corrected.width = corrected.height = raw.width;
        for (std::size_t i = 0; i < raw.size(); ++i) {
            truth.z[i] = 2.5f;
            if (raw.x[i] > 0.85f && (i % 3)) // two thirds of the far strip missing
                continue;
            corrected.x.push_back(raw.x[i]);
            corrected.y.push_back(raw.y[i]);
            corrected.z.push_back(raw.z[i]);
            corrected.pixel.push_back(raw.pixel[i]);
        }
        cv::Mat floorMask(160, 160, CV_8UC1, cv::Scalar(255));
        floorMask.rowRange(0, 10).setTo(0); // not floor
        CurvatureParams p;
        const auto onOne = curvatureGradients({&raw, &truth, &corrected}, floorMask, p, {"raw", "gt", "corrected"});
        QCOMPARE(int(onOne.size()), 3);
        const std::size_t common = std::size_t(cv::countNonZero(floorMask)) - (raw.size() - corrected.size()) * 150 / 160;
        for (const CurvatureResult& c : onOne) {
            QCOMPARE(c.region, MetricRegion::Floor);
            QCOMPARE(c.inliers, onOne[0].inliers);
        }
        QVERIFY(onOne[0].inliers < corrected.size() && onOne[0].inliers >= common - 200);
        QCOMPARE(onOne[0].curvatureGradient, onOne[2].curvatureGradient);
        QCOMPARE(onOne[1].curvatureGradient, 0.5); // the ground truth is flat
        // Each on its own plane the corrected cloud lacks the raw one's tail and measures
        // differently: the comparison would be of different pixels.
        p.region = MetricRegion::LargestPlane;
        const auto apart = curvatureGradients({&raw, &corrected}, floorMask, p, {"raw", "corrected"});
        qInfo("one pixel set: raw %.4f corrected %.4f; own planes: raw %.4f corrected %.4f", onOne[0].curvatureGradient,
              onOne[2].curvatureGradient, apart[0].curvatureGradient, apart[1].curvatureGradient);
        QVERIFY(std::abs(apart[0].curvatureGradient - apart[1].curvatureGradient) > 0.01);
        QVERIFY(apart[0].inliers != apart[1].inliers);
        // A region with too few pixels valid in all clouds is an error naming the cloud.
        cv::Mat tiny = cv::Mat::zeros(160, 160, CV_8UC1);
        tiny.at<std::uint8_t>(50, 50) = 255;
        p.region = MetricRegion::Floor;
        try {
            curvatureGradients({&raw, &corrected}, tiny, p, {"raw of frame 3", "corrected of frame 3"});
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(QString(e.what()).contains("raw of frame 3") && QString(e.what()).contains("1 valid pixels"), e.what());
        }
    }

    void referenceDefinition()
    {
        // point2plane.py: the threshold is 0.175 of the largest coordinate of the third point;
        // the largest plane whatever region is asked.
        Surface s = makeSurface(analyticSurfaces(1.0)[1].second, 1.0, 101, pose(0.3, 0.2, 2.5), 0.002, 3);
        CurvatureParams p;
        p.definition = CurvatureDefinition::Reference;
        const auto r = curvatureGradients({&s.pts}, cv::Mat(101, 101, CV_8UC1, cv::Scalar(255)), p, {"bowl"});
        const double third = s.pts.point(2).maxCoeff();
        QCOMPARE(r[0].region, MetricRegion::LargestPlane);
        QCOMPARE(r[0].definition, CurvatureDefinition::Reference);
        QVERIFY(std::abs(r[0].threshold - 0.175 * third) < 1e-9);
        QVERIFY(r[0].curvatureGradient > 0 && r[0].curvatureGradient < 1);
        // The bug: moving that one point moves the threshold (the least-squares metric is not
        // moved by one point of 10,000 beyond noise).
        s.pts.z[2] *= 2;
        const CurvatureResult moved = curvatureGradient(s.pts, p, "bowl");
        QVERIFY(std::abs(moved.threshold - 0.175 * s.pts.point(2).maxCoeff()) < 1e-9);
        QVERIFY(moved.threshold > 1.5 * r[0].threshold);
        const QJsonObject j = curvatureToJson(moved);
        QCOMPARE(j["definition"].toString(), QString("reference"));
        QCOMPARE(j["region"].toString(), QString("largest-plane"));
        QVERIFY_THROWS_EXCEPTION(Error, parseCurvatureDefinition("open3d"));
        QVERIFY_THROWS_EXCEPTION(Error, parseMetricRegion("wall"));
        QCOMPARE(parseMetricRegion("largest-plane"), MetricRegion::LargestPlane);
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

    void severalCorrectionsOnOnePixelSet()
    {
        // Two models' corrections of a synthetic frame: one is the ground truth itself, the
        // other the raw depth with a hole. Measured together, all four share the hole-free
        // pixel set; the raw depth measures what it measures beside the second correction alone.
        SynthParams sp;
        sp.frames = 1;
        sp.width = 160;
        sp.height = 120;
        sp.mpiAmplitudeMm = 30;
        const SynthFrame sf = renderSynthFrame(sp, 0);
        Frame f;
        sf.depth.convertTo(f.depth, CV_32F);
        f.camera = sp.camera();
        GroundTruthParams gp = groundTruthPreset("paper");
        gp.axis = axisFromPitch(sp.pitchDeg);
        gp.axisSource = AxisSource::User;
        const GroundTruthResult gt = computeGroundTruth(f, gp);
        cv::Mat asTruth = gt.depth.clone(), holed = f.depth.clone();
        holed(cv::Rect(40, 80, 60, 30)).setTo(0);
        const CurvatureParams cp;
        const FrameCurvatures both = frameCurvatures(f, &gt, {asTruth, holed}, cp);
        QCOMPARE(int(both.correctedAll.size()), 2);
        QCOMPARE(both.corrected.curvatureGradient, both.correctedAll[1].curvatureGradient);
        for (const CurvatureResult& c : {both.groundTruth, both.correctedAll[0], both.correctedAll[1]})
            QCOMPARE(c.inliers, both.raw.inliers);
        QCOMPARE(both.correctedAll[0].curvatureGradient, both.groundTruth.curvatureGradient);
        QCOMPARE(both.correctedAll[1].curvatureGradient, both.raw.curvatureGradient);
        const FrameCurvature alone = frameCurvature(f, &gt, &holed, cp);
        QCOMPARE(alone.raw.curvatureGradient, both.raw.curvatureGradient);
        const FrameCurvature first = frameCurvature(f, &gt, &asTruth, cp);
        QVERIFY(first.raw.inliers > both.raw.inliers); // without the hole: more pixels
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
