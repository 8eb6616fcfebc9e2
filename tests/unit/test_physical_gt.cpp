// The physical ground-truth mode (groundtruth/physical_gt.h) on physically simulated rooms
// the test renders: the floor against the true floor, coverage, walls against their truth,
// and what it says when the model does not fit.

#include "common/error.h"
#include "groundtruth/groundtruth.h"
#include "support/test_support.h"
#include "synth/synth.h"

#include <QTest>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace tofmpi;

namespace {

/// A room of the issue's kind: floor albedo 0.25-0.45, walls 0.55-0.8, camera 0.5-1 m high
/// pitched 15-22 deg, back wall 3.1-3.6 m away, drawn from `seed`.
SynthParams issueRoom(std::uint64_t seed, int w, int h)
{
    std::mt19937_64 g(seed);
    auto uni = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); };
    SynthParams p;
    p.frames = 1;
    p.seed = seed;
    p.width = w;
    p.height = h;
    p.mpiModel = MpiModel::Physical;
    p.physical.floorAlbedo = uni(0.25, 0.45);
    p.physical.wallAlbedo = uni(0.55, 0.8);
    p.physical.boxAlbedo = uni(0.3, 0.7);
    p.cameraHeightM = uni(0.5, 1.0);
    p.pitchDeg = uni(15, 22);
    p.wallDistanceM = uni(3.1, 3.6);
    p.pitchSweepDeg = 0;
    p.yawSweepDeg = 0;
    return p;
}

GroundTruthParams issueParams(double pitchDeg, GtMode mode)
{
    GroundTruthParams p = groundTruthPreset("paper");
    p.looseThresholdM = 0.10;
    p.looseAngleDeg = 20;
    p.tightThresholdM = 0.013;
    p.tightAngleDeg = 15;
    p.axis = axisFromPitch(pitchDeg);
    p.axisSource = AxisSource::User;
    p.mode = mode;
    return p;
}

Frame frameOf(const SynthFrame& sf, const SynthParams& sp)
{
    Frame f;
    f.index = 0;
    sf.depth.convertTo(f.depth, CV_32F);
    f.ab = sf.ab.clone();
    f.camera = sp.camera();
    return f;
}

struct Score {
    double rawRms = 0, gtRms = 0, coverage = 0, wallRaw = 0, wallGt = 0;
};

/// RMS against the true depth: the raw floor (all valid floor pixels), the ground truth's
/// floor pixels, the share of the floor it covers, and the walls raw and in the result.
Score score(const GroundTruthResult& r, const Frame& f, const SynthFrame& sf)
{
    double raw2 = 0, gt2 = 0, wr2 = 0, wg2 = 0;
    std::size_t floor = 0, done = 0, walls = 0;
    for (int i = 0; i < int(f.depth.total()); ++i) {
        const int lab = sf.labels.at<std::uint16_t>(i);
        const double raw = f.depth.at<float>(i), truth = sf.trueDepthF.at<float>(i);
        if (!(raw > 0))
            continue;
        const double gt = r.depth.at<std::uint16_t>(i);
        if (lab == LabelFloor) {
            ++floor;
            raw2 += (raw - truth) * (raw - truth);
            if (r.floorMask.at<std::uint8_t>(i) && gt > 0) {
                ++done;
                gt2 += (gt - truth) * (gt - truth);
            }
        } else if (lab >= LabelBackWall && lab <= LabelRearWall && lab != LabelCeiling && gt > 0) {
            ++walls;
            wr2 += (raw - truth) * (raw - truth);
            wg2 += (gt - truth) * (gt - truth);
        }
    }
    Score s;
    s.rawRms = floor ? std::sqrt(raw2 / double(floor)) : 0;
    s.gtRms = done ? std::sqrt(gt2 / double(done)) : 1e9;
    s.coverage = floor ? double(done) / double(floor) : 0;
    s.wallRaw = walls ? std::sqrt(wr2 / double(walls)) : 0;
    s.wallGt = walls ? std::sqrt(wg2 / double(walls)) : 0;
    return s;
}

/// The robust and the physical ground truth of a room, scored against its truth.
struct Compared {
    Score robust, physical;
    GroundTruthResult result;
};

Compared compare(const SynthParams& sp)
{
    const SynthFrame sf = renderSynthFrame(sp, 0);
    const Frame f = frameOf(sf, sp);
    Compared c;
    c.robust = score(computeGroundTruth(f, issueParams(sp.pitchDeg, GtMode::Robust)), f, sf);
    c.result = computeGroundTruth(f, issueParams(sp.pitchDeg, GtMode::Physical));
    c.physical = score(c.result, f, sf);
    qInfo("seed %llu (floor albedo %.2f, walls %.2f, camera %.2f m, pitch %.1f deg, wall at %.2f m): floor raw %.1f mm, "
          "robust %.1f mm (%.0f%% covered), physical %.1f mm (%.0f%%; scale %.3f, %d rounds, %.0f ms); walls raw "
          "%.1f mm, physical %.1f mm",
          (unsigned long long)sp.seed, sf.floorAlbedo, sf.wallAlbedo, sp.cameraHeightM, sp.pitchDeg, sp.wallDistanceM,
          c.robust.rawRms, c.robust.gtRms, 100 * c.robust.coverage, c.physical.gtRms, 100 * c.physical.coverage,
          c.result.mpi.scale, c.result.mpi.iterations, c.result.ms, c.physical.wallRaw, c.physical.wallGt);
    qInfo("  scale from the AB image %.3f, of the flattest surfaces %.3f", c.result.mpi.scalePhotometric,
          c.result.mpi.scaleFlattest);
    for (const auto& w : c.result.warnings)
        qInfo("  warning: %s", w.c_str());
    return c;
}

} // namespace

class TestPhysicalGt : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void removesPhysicalMultipath()
    {
        // Rooms drawn from seeds never used while the mode was built.
        for (const std::uint64_t seed : {9401ull, 9502ull, 9603ull}) {
            const Compared c = compare(issueRoom(seed, 320, 240));
            QVERIFY(c.result.mpi.used);
            QVERIFY2(c.physical.gtRms <= 15, "physical floor more than 15 mm RMS from the true floor");
            QVERIFY2(c.physical.gtRms <= 0.25 * c.physical.rawRms, "physical floor error not at most a quarter of raw");
            QVERIFY2(c.physical.gtRms < c.robust.gtRms, "physical floor not better than the robust one");
            QVERIFY2(c.physical.coverage >= 0.80, "less than 80% of the floor covered");
            QVERIFY2(c.physical.wallGt <= c.physical.wallRaw, "walls worse than raw");
            QVERIFY(c.result.mpi.scale > 0.1 && c.result.mpi.scale < 1.5);
            QCOMPARE(c.result.mpi.surfaces.front().kind, std::string("floor"));
            QVERIFY(c.result.mpi.surfaces.front().medianBiasMm > 5);
            QVERIFY(c.result.mpiBiasMm.size() == c.result.depth.size());
        }
    }

    void heuristicFramesStayRobust()
    {
        // tofmpi's heuristic multipath has no indirect light in its AB image: the physical mode
        // finds (almost) none and must not be worse than the robust mode by more than 1 mm.
        for (const std::uint64_t seed : {7404ull, 7505ull}) {
            SynthParams sp = issueRoom(seed, 320, 240);
            sp.mpiModel = MpiModel::Heuristic;
            sp.mpiAmplitudeMm = 45;
            const Compared c = compare(sp);
            QVERIFY2(c.physical.gtRms <= c.robust.gtRms + 1.0, "physical worse than robust by more than 1 mm");
            QVERIFY(c.physical.coverage >= 0.80);
        }
    }

    void needsTheAbImage()
    {
        const SynthParams sp = issueRoom(7606, 160, 120);
        Frame f = frameOf(renderSynthFrame(sp, 0), sp);
        f.ab = cv::Mat();
        try {
            computeGroundTruth(f, issueParams(sp.pitchDeg, GtMode::Physical));
            QFAIL("no error without the AB image");
        } catch (const Error& e) {
            QCOMPARE(e.code(), ErrorCode::InvalidInput);
            QVERIFY2(QString(e.what()).contains("frame 0") && QString(e.what()).contains("AB"), e.what());
        }
    }

    void aTexturedFloorIsReported()
    {
        // A floor whose AB varies by a factor of 3 from block to block (texture, not albedo):
        // the albedo estimate is unstable and the result says so.
        const SynthParams sp = issueRoom(7707, 320, 240);
        const SynthFrame sf = renderSynthFrame(sp, 0);
        Frame f = frameOf(sf, sp);
        std::mt19937 g(3);
        for (int v = 0; v < f.ab.rows; v += 8)
            for (int u = 0; u < f.ab.cols; u += 8) {
                const double k = std::uniform_real_distribution<double>(0.5, 1.5)(g);
                for (int y = v; y < std::min(f.ab.rows, v + 8); ++y)
                    for (int x = u; x < std::min(f.ab.cols, u + 8); ++x)
                        f.ab.at<std::uint16_t>(y, x) = cv::saturate_cast<std::uint16_t>(f.ab.at<std::uint16_t>(y, x) * k);
            }
        const GroundTruthResult r = computeGroundTruth(f, issueParams(sp.pitchDeg, GtMode::Physical));
        bool said = false;
        for (const auto& w : r.warnings)
            said = said || QString::fromStdString(w).contains("albedo estimate");
        QVERIFY2(said, "no warning about the unstable albedo estimate");
    }

    void isDeterministic()
    {
        const SynthParams sp = issueRoom(7808, 160, 120);
        const Frame f = frameOf(renderSynthFrame(sp, 0), sp);
        const GroundTruthResult a = computeGroundTruth(f, issueParams(sp.pitchDeg, GtMode::Physical));
        const GroundTruthResult b = computeGroundTruth(f, issueParams(sp.pitchDeg, GtMode::Physical));
        QCOMPARE(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
        QCOMPARE(a.mpi.scale, b.mpi.scale);
    }
};

QTEST_GUILESS_MAIN(TestPhysicalGt)
#include "test_physical_gt.moc"
