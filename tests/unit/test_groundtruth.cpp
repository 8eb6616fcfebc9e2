// The ground-truth engine on synthetic rooms with known floors (via `tofmpi synth` files),
// determinism, the reference mode, and clear errors for bad parameters and degenerate clouds.

#include "common/error.h"
#include "groundtruth/groundtruth.h"
#include "io/recording.h"
#include "support/test_support.h"
#include "synth/synth.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {

/// The test settings: loose 0.10 m / 20 deg, tight 0.013 m / 15 deg, the rig's nominal
/// pitch of 20 deg as the axis (the floors of the 15-25 deg frames are within 5 deg of it).
GroundTruthParams testParams()
{
    GroundTruthParams p = groundTruthPreset("paper");
    p.looseThresholdM = 0.10;
    p.looseAngleDeg = 20;
    p.tightThresholdM = 0.013;
    p.tightAngleDeg = 15;
    p.axis = axisFromPitch(20);
    p.axisSource = AxisSource::User;
    return p;
}

struct FloorScore {
    double gtRms = 0, rawRms = 0, floorCovered = 0, otherChanged = 0;
};

/// Ground truth vs the true depth on the floor pixels it rectified; coverage of the floor;
/// changed pixels of other surfaces. `labels` and `trueDepth` come from the truth recording.
FloorScore score(const GroundTruthResult& r, const cv::Mat& raw, const cv::Mat& trueDepth, const cv::Mat& labels)
{
    double e2 = 0, r2 = 0;
    std::size_t floor = 0, done = 0, other = 0, otherChanged = 0;
    for (int i = 0; i < int(raw.total()); ++i) {
        const int lab = labels.at<std::uint16_t>(i);
        if (lab == LabelFloor) {
            ++floor;
            const std::uint16_t g = r.depth.at<std::uint16_t>(i);
            if (r.floorMask.at<std::uint8_t>(i) && g && raw.at<float>(i) > 0) {
                ++done;
                const double t = trueDepth.at<float>(i);
                e2 += (g - t) * (g - t);
                r2 += (raw.at<float>(i) - t) * (raw.at<float>(i) - t);
            }
        } else if (lab != LabelNone && raw.at<float>(i) > 0) {
            ++other;
            otherChanged += r.changed.at<std::uint8_t>(i) ? 1 : 0;
        }
    }
    FloorScore s;
    s.gtRms = done ? std::sqrt(e2 / double(done)) : 1e9;
    s.rawRms = done ? std::sqrt(r2 / double(done)) : 0;
    s.floorCovered = floor ? double(done) / double(floor) : 0;
    s.otherChanged = other ? double(otherChanged) / double(other) : 1;
    return s;
}

Frame frameOf(const cv::Mat& depth16, const CameraModel& cam)
{
    Frame f;
    f.index = 0;
    depth16.convertTo(f.depth, CV_32F);
    f.camera = cam;
    return f;
}

} // namespace

class TestGroundTruth : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private Q_SLOTS:
    void synthFloorsAreRectifiedAccurately()
    {
        // Three recordings (MPI 20, 45, 70 mm), four frames each sweeping the pitch 15..25 deg.
        for (double mpi : {20.0, 45.0, 70.0}) {
            SynthParams sp;
            sp.frames = 4;
            sp.pitchDeg = 20;
            sp.pitchSweepDeg = 10;
            sp.mpiAmplitudeMm = mpi;
            sp.seed = 21;
            const std::string path = dir_.filePath(QString("room_%1.bin").arg(mpi)).toStdString();
            const SynthOutput out = synthesizeRecording(path, sp);
            const auto rec = openRecording(out.recording);
            const auto truth = openRecording(out.truthBin);
            for (int k = 0; k < rec->frameCount(); ++k) {
                const Frame f = rec->readFrame(k);
                const Frame t = truth->readFrame(k);
                cv::Mat trueDepth;
                t.depth.convertTo(trueDepth, CV_32F);
                const GroundTruthResult r = computeGroundTruth(f, testParams());
                const FloorScore s = score(r, f.depth, trueDepth, t.ab);
                qInfo("MPI %2.0f mm frame %d: ground truth %.2f mm RMS vs raw %.2f mm, floor covered %.1f%%, "
                      "other surfaces changed %.2f%%, %.1f ms",
                      mpi, k, s.gtRms, s.rawRms, 100 * s.floorCovered, 100 * s.otherChanged, r.ms);
                QVERIFY2(s.gtRms <= 2.5, "ground-truth floor more than 2.5 mm RMS off the true floor");
                QVERIFY2(s.gtRms <= 0.5 * s.rawRms, "ground truth not at most half the raw error");
                QVERIFY2(s.floorCovered >= 0.80, "less than 80% of the floor rectified");
                QVERIFY2(s.otherChanged <= 0.02, "more than 2% of walls/boxes changed");
                QVERIFY(r.normalsAgree);
                QCOMPARE(r.fillRate, 1.0);
                QVERIFY(r.floorRmsAfterMm < 0.5); // mm rounding only
                QVERIFY(r.floorRmsBeforeMm > r.floorRmsAfterMm);
            }
        }
    }

    void resultIsReproducibleAndComplete()
    {
        SynthParams sp;
        sp.frames = 1;
        sp.mpiAmplitudeMm = 40;
        const SynthFrame sf = renderSynthFrame(sp, 0);
        const Frame f = frameOf(sf.depth, sp.camera());
        const GroundTruthResult a = computeGroundTruth(f, testParams());
        const GroundTruthResult b = computeGroundTruth(f, testParams());
        QCOMPARE(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(a.changed, b.changed, cv::NORM_INF), 0.0);
        QCOMPARE(a.tight.plane.normal, b.tight.plane.normal);
        QCOMPARE(a.tight.plane.d, b.tight.plane.d);
        QCOMPARE(a.loose.inliers, b.loose.inliers);
        // Every part of the result is there and consistent.
        QCOMPARE(a.depth.type(), CV_16UC1);
        QCOMPARE(a.depth.size(), f.depth.size());
        QCOMPARE(std::size_t(cv::countNonZero(a.changed)), a.changedPixels);
        QVERIFY(a.changedPixels > 0 && a.changedPixels <= a.floorPixels);
        QVERIFY(a.tight.inliers > 0 && a.loose.inliers >= a.tight.inliers / 2);
        QVERIFY(a.tight.plane.d > 0); // normal towards the camera
        QCOMPARE(a.seed, std::uint64_t(1));
        QVERIFY(QString::fromStdString(a.libraries).contains("PCL"));
        QVERIFY(a.ms > 0);
        const int i = cv::countNonZero(a.changed) ? [&] {
            cv::Point p;
            cv::minMaxLoc(a.changed, nullptr, nullptr, nullptr, &p);
            return p.y * f.depth.cols + p.x;
        }() : 0;
        QVERIFY(std::abs(a.correctionMm.at<float>(i) - (a.depth.at<std::uint16_t>(i) - f.depth.at<float>(i))) < 1e-3);
        const QJsonObject j = groundTruthSummary(a);
        for (const char* key : {"loose", "tight", "changed_pixels", "floor_rms_before_mm", "floor_rms_after_mm", "ms"})
            QVERIFY2(j.contains(key), key);
        QCOMPARE(j["tight"].toObject()["normal"].toArray().size(), 3);
        // Parameters survive JSON.
        const GroundTruthParams back = paramsFromJson(paramsToJson(testParams()), "test");
        QCOMPARE(back.looseThresholdM, 0.10);
        QCOMPARE(back.axis, testParams().axis);
        QCOMPARE(back.mode, GtMode::Robust);
    }

    void referenceModeReproducesTheReferenceCode()
    {
        SynthParams sp;
        sp.frames = 1;
        sp.pitchDeg = 15;
        sp.pitchSweepDeg = 0;
        sp.yawSweepDeg = 0;
        sp.mpiAmplitudeMm = 50;
        const SynthFrame sf = renderSynthFrame(sp, 0);
        const Frame f = frameOf(sf.depth, sp.camera());
        GroundTruthParams ref = groundTruthPreset("reference");
        QCOMPARE(ref.mode, GtMode::Reference);
        QCOMPARE(ref.projection, ProjectionMode::OrthogonalTruncating);
        QVERIFY(!ref.tightOnLooseInliers);
        const GroundTruthResult r = computeGroundTruth(f, ref);
        // Truncating re-projection without a z-buffer leaves holes on the floor.
        QVERIFY2(r.fillRate < 0.99, qPrintable(QString::number(r.fillRate)));
        QVERIFY(r.fillRate > 0.3);
        QVERIFY(r.tight.iterations > 0);
        // Same seed: bit-identical (PCL's generators are seeded by us).
        const GroundTruthResult again = computeGroundTruth(f, ref);
        QCOMPARE(cv::norm(r.depth, again.depth, cv::NORM_INF), 0.0);
        // The robust mode leaves no holes and is closer to the truth on the floor.
        const GroundTruthResult robust = computeGroundTruth(f, testParams());
        QCOMPARE(robust.fillRate, 1.0);
        const FloorScore sr = score(robust, f.depth, sf.trueDepthF, sf.labels);
        const FloorScore sref = score(r, f.depth, sf.trueDepthF, sf.labels);
        qInfo("reference mode %.2f mm RMS (fill %.1f%%), robust %.2f mm", sref.gtRms, 100 * r.fillRate, sr.gtRms);
        QVERIFY(sr.gtRms < sref.gtRms);
        // Plain mode: ray projection, tight plane from the loose inliers.
        GroundTruthParams plain = testParams();
        plain.mode = GtMode::Plain;
        const GroundTruthResult pr = computeGroundTruth(f, plain);
        QCOMPARE(pr.fillRate, 1.0);
        QCOMPARE(pr.droppedByNormals, std::size_t(0));
    }

    void disagreeingNormalsAreReported()
    {
        SynthParams sp;
        sp.frames = 1;
        const SynthFrame sf = renderSynthFrame(sp, 0);
        GroundTruthParams p = testParams();
        p.maxNormalDisagreementDeg = 0; // any difference is too much
        // The robust and plain modes cannot stand behind stages that disagree: no floor.
        ErrorCode code{};
        const std::string e = errorOf([&] { computeGroundTruth(frameOf(sf.depth, sp.camera()), p); }, &code);
        QVERIFY2(QString::fromStdString(e).contains("no floor") && QString::fromStdString(e).contains("normals differ"),
                 e.c_str());
        QCOMPARE(code, ErrorCode::InvalidInput);
        // The reference mode reproduces the reference code, which went on: a warning.
        GroundTruthParams ref = groundTruthPreset("reference");
        ref.axisSource = AxisSource::User;
        ref.axis = axisFromPitch(20);
        ref.maxNormalDisagreementDeg = 0;
        const GroundTruthResult r = computeGroundTruth(frameOf(sf.depth, sp.camera()), ref);
        QVERIFY(!r.normalsAgree);
        QCOMPARE(int(r.warnings.size()), 1);
        QVERIFY(QString::fromStdString(r.warnings[0]).contains("normals differ"));
    }

    void badParametersAreClearErrors()
    {
        struct Case {
            const char* expect;
            std::function<void(GroundTruthParams&)> mutate;
        };
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const std::vector<Case> cases = {
            {"loose threshold", [](GroundTruthParams& p) { p.looseThresholdM = -0.1; }},
            {"loose threshold", [nan](GroundTruthParams& p) { p.looseThresholdM = nan; }},
            {"tight threshold", [](GroundTruthParams& p) { p.tightThresholdM = 0; }},
            {"loose angle", [](GroundTruthParams& p) { p.looseAngleDeg = 90; }},
            {"tight angle", [](GroundTruthParams& p) { p.tightAngleDeg = 0; }},
            {"axis", [](GroundTruthParams& p) { p.axis = Eigen::Vector3d::Zero(); }},
            {"iterations", [](GroundTruthParams& p) { p.maxIterations = 0; }},
            {"probability", [](GroundTruthParams& p) { p.probability = 1; }},
            {"minimum inliers", [](GroundTruthParams& p) { p.minInliers = 2; }},
        };
        for (const Case& c : cases) {
            GroundTruthParams p = testParams();
            c.mutate(p);
            ErrorCode code{};
            const std::string e = errorOf([&] { p.validate(); }, &code);
            QVERIFY2(QString::fromStdString(e).contains(c.expect), e.c_str());
            QCOMPARE(code, ErrorCode::Usage);
        }
        QVERIFY_THROWS_EXCEPTION(Error, groundTruthPreset("fancy"));
        QVERIFY_THROWS_EXCEPTION(Error, paramsFromJson(QJsonObject{{"tight_angle_deg", 120}}, "p.json"));
    }

    void degenerateCloudsAreClearErrors()
    {
        const CameraModel cam = SynthParams{}.camera();
        ErrorCode code{};
        // All invalid.
        Frame empty = frameOf(cv::Mat::zeros(480, 640, CV_16UC1), cam);
        std::string e = errorOf([&] { computeGroundTruth(empty, testParams()); }, &code);
        QVERIFY2(QString::fromStdString(e).contains("valid points"), e.c_str());
        QCOMPARE(code, ErrorCode::InvalidInput);
        // NaN depth everywhere.
        Frame nan = empty;
        nan.depth.setTo(std::numeric_limits<float>::quiet_NaN());
        QVERIFY(!errorOf([&] { computeGroundTruth(nan, testParams()); }).empty());
        // Three points.
        Frame three = empty;
        three.depth.at<float>(10, 10) = three.depth.at<float>(300, 20) = three.depth.at<float>(200, 500) = 1500;
        GroundTruthParams p3 = testParams();
        p3.minInliers = 3;
        e = errorOf([&] { computeGroundTruth(three, p3); });
        QVERIFY2(!e.empty(), "three points made a floor");
        // No horizontal plane: a wall facing the camera. (A loose band still cuts a strip out of
        // the wall; its local normals give it away.)
        CameraModel zcam = cam;
        zcam.depthKind = DepthKind::Z;
        Frame wall = frameOf(cv::Mat(480, 640, CV_16UC1, cv::Scalar(2000)), zcam);
        e = errorOf([&] { computeGroundTruth(wall, testParams()); }, &code);
        QVERIFY2(QString::fromStdString(e).contains("plane") && QString::fromStdString(e).contains("deg of the axis"),
                 e.c_str());
        QCOMPARE(code, ErrorCode::InvalidInput);
    }
};

QTEST_GUILESS_MAIN(TestGroundTruth)
#include "test_groundtruth.moc"
