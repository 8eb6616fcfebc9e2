// Ground truth without being told the pitch: the floor axis estimated from the frame, on
// ray-cast rooms (tests/support/scene.h, not `tofmpi synth`) at pitch 0-50 deg and roll -20..20
// deg, with desks above the floor; frames without a floor fail with the reason; the real
// ADSD3500 interleaved frame's floor strip is the plane chosen, not the desk.
//
// The scenes' seeds are TOFMPI_FLOOR_SEED (default 7001) + the row number. 7001 was among the
// seeds the engine's thresholds were chosen on; the README reports a set of fresh seeds
// (TOFMPI_FLOOR_SEED=101001..115001 by 1000), all of which pass.

#include "common/error.h"
#include "geometry/cloud.h"
#include "geometry/presets.h"
#include "geometry/sidecar.h"
#include "groundtruth/recording_axis.h"
#include "groundtruth/robust.h"
#include "io/adi_bin_writer.h"
#include "io/recording.h"
#include "groundtruth/floor_axis.h"
#include "groundtruth/groundtruth.h"
#include "support/scene.h"
#include "support/scene_score.h"
#include "support/test_support.h"

#include <QJsonObject>
#include <QTemporaryDir>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>

using namespace tofmpi;
using namespace tofmpi::test;

namespace {

/// The issue's settings: loose 0.10 m / 20 deg, tight 0.013 m / 15 deg, no axis given.
GroundTruthParams issueParams()
{
    GroundTruthParams p = groundTruthPreset("paper");
    p.looseThresholdM = 0.10;
    p.looseAngleDeg = 20;
    p.tightThresholdM = 0.013;
    p.tightAngleDeg = 15;
    return p;
}

std::uint64_t seedBase()
{
    const QByteArray env = qgetenv("TOFMPI_FLOOR_SEED");
    return env.isEmpty() ? 7001 : env.toULongLong();
}

Frame frameOf(const SceneFrame& s, int index)
{
    Frame f;
    f.index = index;
    f.depth = s.depth.clone();
    f.camera = s.camera;
    return f;
}

/// A 320 x 240 room of the camera pitched and rolled so (seed: the test's base + `seedOffset`).
SceneParams smallRoom(double pitchDeg, double rollDeg, std::uint64_t seedOffset)
{
    SceneParams sp;
    sp.pitchDeg = pitchDeg;
    sp.rollDeg = rollDeg;
    sp.width = 320;
    sp.height = 240;
    sp.seed = seedBase() + seedOffset;
    return sp;
}

/// Whether a result carries a warning containing `text`.
bool warns(const GroundTruthResult& r, const char* text)
{
    return std::any_of(r.warnings.begin(), r.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
    return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180.0 / M_PI;
}

} // namespace

class TestFloorAxis : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void pitchRollConventions()
    {
        for (double pitch : {0.0, 17.0, 45.0, 60.0})
            for (double roll : {-25.0, -3.0, 0.0, 12.0, 25.0}) {
                double p2 = 0, r2 = 0;
                pitchRollOfAxis(axisFromPitchRoll(pitch, roll), p2, r2);
                QVERIFY(std::abs(p2 - pitch) < 1e-9 && std::abs(r2 - roll) < 1e-9);
                pitchRollOfAxis(-axisFromPitchRoll(pitch, roll), p2, r2); // sign free
                QVERIFY(std::abs(p2 - pitch) < 1e-9 && std::abs(r2 - roll) < 1e-9);
                // The test scenes' camera follows the same convention.
                SceneParams sp;
                sp.width = 64;
                sp.height = 48;
                sp.pitchDeg = pitch;
                sp.rollDeg = roll;
                const SceneFrame s = renderScene(sp);
                QVERIFY(angleDeg(s.floorNormal, axisFromPitchRoll(pitch, roll)) < 1e-6);
            }
        QVERIFY(angleDeg(axisFromPitchRoll(20, 0), axisFromPitch(20)) < 1e-9);
        // Roll positive = the camera's right side up: the floor normal leans to +x.
        QVERIFY(axisFromPitchRoll(10, 15).x() > 0);
    }

    void floorFoundAtAnyPitchAndRoll_data()
    {
        QTest::addColumn<double>("pitch");
        QTest::addColumn<double>("roll");
        QTest::addColumn<int>("desks");
        QTest::addColumn<double>("mpi");
        QTest::addColumn<int>("row");
        int row = 0;
        for (double pitch : {0.0, 10.0, 20.0, 30.0, 40.0, 50.0})
            for (double roll : {-20.0, -10.0, 0.0, 12.0, 20.0}) {
                const int desks = row % 3 == 1 ? 1 : 0;
                const double mpi = 30 + 40 * double((row * 7) % 5) / 4; // 30-70 mm
                QTest::newRow(qPrintable(QString("pitch %1 roll %2%3").arg(pitch).arg(roll).arg(desks ? " desk" : "")))
                    << pitch << roll << desks << mpi << row;
                ++row;
            }
    }
    void floorFoundAtAnyPitchAndRoll()
    {
        QFETCH(double, pitch);
        QFETCH(double, roll);
        QFETCH(int, desks);
        QFETCH(double, mpi);
        QFETCH(int, row);
        SceneParams sp;
        sp.pitchDeg = pitch;
        sp.rollDeg = roll;
        sp.desks = desks;
        sp.mpiAmplitudeMm = mpi;
        sp.yawDeg = double((row * 5) % 11) - 5; // -5..5 deg
        sp.cameraHeightM = 1.0 + 0.05 * (row % 5);
        sp.depthKind = row % 2 ? DepthKind::Radial : DepthKind::Z;
        sp.seed = seedBase() + std::uint64_t(row);
        const SceneFrame s = renderScene(sp);
        GroundTruthResult r;
        try {
            r = computeGroundTruth(frameOf(s, row), issueParams());
        } catch (const std::exception& e) {
            QFAIL(e.what());
        }
        const Score sc = score(r, s, sp.noiseRelative);
        double truePitch = 0, trueRoll = 0;
        pitchRollOfAxis(s.floorNormal, truePitch, trueRoll);
        qInfo("pitch %.0f roll %.0f desk %d mpi %.0f: estimated pitch %.2f roll %.2f (%s); floor RMS raw %.2f -> "
              "gt %.2f mm over %.1f%% of the floor; other changed %.2f%%, desk (above 2 cm) %.2f%%; %d walls",
              pitch, roll, desks, mpi, r.axis.pitchDeg, r.axis.rollDeg, r.axis.source.c_str(), sc.rawRms,
              sc.gtRms, 100 * sc.covered, 100 * sc.otherChanged, 100 * sc.deskChanged, r.axis.walls);
        QCOMPARE(QString::fromStdString(r.axis.source), QString("auto-frame"));
        QVERIFY2(std::abs(r.axis.pitchDeg - truePitch) <= 1.0, "pitch off by more than 1 deg");
        QVERIFY2(std::abs(r.axis.rollDeg - trueRoll) <= 1.0, "roll off by more than 1 deg");
        // A ground truth off the floor must say so (a warning), never look right.
        const bool accurate = sc.gtRms <= 2.5 && sc.gtRms <= 0.5 * sc.rawRms;
        const bool warned = warns(r, "MPI-aware refinement rests on");
        QVERIFY2(accurate || warned, "an inaccurate ground truth without a warning");
        QVERIFY2(sc.gtRms <= 0.5 * sc.rawRms, "ground-truth floor not half the raw error");
        if (sc.gtRms > 2.5) {
            // Beyond the issue's 2.5 mm only where no planar floor can meet it: a level camera
            // sees the floor from 2 m on, and with boxes and a desk on it every part of it may
            // lie near some corner and carry multipath. Then even the plane of the true
            // orientation through the least displaced part of the floor is more than 2.5 mm
            // off; the engine may not be worse than that plane, and must warn (above).
            const double best = bestPlanarFloorRms(sp, r, s);
            qInfo("beyond 2.5 mm: the best planar floor resting on the least displaced window is %.2f mm", best);
            QVERIFY2(best > 2.5, "ground-truth floor more than 2.5 mm RMS from the true floor");
            QVERIFY2(sc.gtRms <= best, "ground-truth floor further from the true floor than the best planar floor");
        }
        QVERIFY2(sc.covered >= 0.80, "less than 80% of the floor rectified");
        QVERIFY2(sc.otherChanged <= 0.02, "more than 2% of other surfaces changed");
        QVERIFY2(sc.deskChanged <= 0.001, "the desk was rectified");
        QVERIFY(std::abs(r.axis.floorHeightM - s.floorD) < 0.02);
    }

    void wallsFixTheFloorOfLevelCameras()
    {
        // A level camera sees the floor at grazing angles, every part of it near a wall or a
        // box: multipath displaces nearly all of it, and its own envelope tilts. The two walls
        // of the corner, seen from 0.5 m to the ceiling, are fitted to a few hundredths of a
        // degree and fix its orientation.
        for (std::uint64_t k = 0; k < 3; ++k) {
            SceneParams sp;
            sp.pitchDeg = 0;
            sp.rollDeg = 0;
            sp.mpiAmplitudeMm = 70;
            sp.yawDeg = 4.0 - 4.0 * double(k);
            sp.cameraHeightM = 1.1;
            sp.seed = seedBase() + 600 + k;
            const SceneFrame s = renderScene(sp);
            const Frame f = frameOf(s, int(k));
            const PointSet pts = PointSet::fromDepth(f.depth, *rayTableFor(f.camera));
            const FloorEstimate e = estimateFloor(pts);
            QVERIFY(e.found);
            QVERIFY(e.walls.size() >= 2);
            for (std::size_t w = 0; w < 2; ++w) {
                const double offPlumb = 90.0 - angleDeg(e.walls[w].plane.normal, s.floorNormal);
                qInfo("room %d wall %d: %.3f deg off plumb, seen %.2f-%.2f m above the floor", int(k), int(w),
                      offPlumb, e.walls[w].lowM, e.walls[w].highM);
                QVERIFY(std::abs(offPlumb) < 0.05);
                QVERIFY(e.walls[w].lowM >= 0.5 && e.walls[w].highM - e.walls[w].lowM >= kWallMinSpanM);
            }
            const GroundTruthResult r = computeGroundTruth(f, issueParams());
            const Score sc = score(r, s);
            qInfo("room %d: %d walls, floor RMS raw %.2f -> gt %.2f mm, %.3f deg from the true floor", int(k),
                  r.axis.walls, sc.rawRms, sc.gtRms, angleDeg(r.tight.plane.normal, s.floorNormal));
            QCOMPARE(r.axis.walls, 2);
            QVERIFY(warns(r, "walls, assumed plumb"));
            QVERIFY(angleDeg(r.tight.plane.normal, s.floorNormal) < 0.05);
            // The walls fix the orientation, not the offset: where the whole floor carries
            // multipath, the envelope's offset keeps the least of it (floorFoundAtAnyPitchAndRoll
            // checks the 2.5 mm, and the best planar floor where none can meet it).
            QVERIFY(sc.gtRms <= 0.2 * sc.rawRms);
        }
    }

    void onlyPlumbWallsHoldTheFloor()
    {
        const Eigen::Vector3d up(0, -1, 0);
        auto wall = [](double yawDeg, double tiltDeg, double low = 0.5, double high = 2.5) {
            const double y = yawDeg * M_PI / 180, t = tiltDeg * M_PI / 180;
            VerticalPlane w;
            w.plane.normal = Eigen::Vector3d(std::sin(y) * std::cos(t), -std::sin(t), -std::cos(y) * std::cos(t));
            w.plane.d = 3;
            w.support = 10000;
            w.lowM = low;
            w.highM = high;
            return w;
        };
        // A floor 0.5 deg off: two plumb walls 90 deg apart set it right.
        const Eigen::Vector3d tilted = axisFromPitchRoll(0.5, 0);
        auto two = plumbWallNormals({wall(45, 0), wall(-45, 0)}, tilted); // their cross product points down
        QCOMPARE(int(two.size()), 2);
        QVERIFY(angleDeg(perpendicularToWalls(tilted, two), up) < 1e-9);
        QVERIFY(perpendicularToWalls(tilted, two).dot(up) > 0); // the sign is kept
        // One wall facing the camera fixes the pitch, not the roll.
        const Eigen::Vector3d both = axisFromPitchRoll(0.5, 0.4);
        auto one = plumbWallNormals({wall(0, 0)}, both);
        QCOMPARE(int(one.size()), 1);
        double pitch = 0, roll = 0;
        pitchRollOfAxis(perpendicularToWalls(both, one), pitch, roll);
        QVERIFY(std::abs(pitch) < 1e-9 && std::abs(roll - 0.4) < 0.01);
        // A floor that multipath does not displace is corrected by a quarter of a degree at most.
        QVERIFY(plumbWallNormals({wall(45, 0), wall(-45, 0)}, tilted, kWallCorrectionUndisplacedDeg).empty());
        QCOMPARE(int(plumbWallNormals({wall(45, 0), wall(-45, 0)}, axisFromPitchRoll(0.2, 0),
                                      kWallCorrectionUndisplacedDeg).size()),
                 2);
        // Parallel walls are one direction.
        QCOMPARE(int(plumbWallNormals({wall(0, 0), wall(5, 0)}, up).size()), 1);
        // Not used: a surface 3 deg off plumb; one that would move the floor by 1 deg; a wall
        // seen only 1 m high.
        QVERIFY(plumbWallNormals({wall(0, 3)}, up).empty());
        QVERIFY(plumbWallNormals({wall(0, 1)}, up).empty());
        QVERIFY(plumbWallNormals({wall(0, 0, 0.5, 1.5)}, up).empty());
        // A wall that qualifies next to one that does not: the good one alone.
        QCOMPARE(int(plumbWallNormals({wall(0, 3), wall(45, 0)}, up).size()), 1);
        // Parallel walls give no direction; the refinement leaves the plane as given then.
        QVERIFY(!perpendicularToWalls(up, {wall(0, 0).plane.normal, wall(0, 0).plane.normal}).allFinite());

        // The held fit: points of a plane tilted 0.3 deg along `t` (perpendicular to the held
        // normal) give back that tilt, and nothing across it.
        const Eigen::Vector3d n(0, -1, 0), t(0, 0, 1);
        const Eigen::Vector3d truth = (n - std::tan(0.3 * M_PI / 180) * t).normalized();
        Moments m;
        for (int i = 0; i < 50; ++i)
            for (int j = 0; j < 50; ++j) {
                const Eigen::Vector3d q(-1 + 0.04 * i, 0, 1 + 0.06 * j);
                const Eigen::Vector3d onPlane = q - (truth.dot(q) + 1.2) * truth; // 1.2 m below
                m.add(onPlane.x(), onPlane.y(), onPlane.z());
            }
        Plane fitted;
        QVERIFY(m.heldPlane(n, &t, fitted));
        QVERIFY(angleDeg(fitted.normal, truth) < 1e-6);
        QVERIFY(std::abs(std::abs(fitted.d) - 1.2) < 1e-9);
        QVERIFY(m.heldPlane(n, nullptr, fitted));
        QVERIFY(angleDeg(fitted.normal, n) < 1e-12);
    }

    void feetOfWallsAreNotFloor()
    {
        // A column picture: rows 0-9 a wall rising 6 mm a row from the floor's level at row 10,
        // rows 10-29 floor; the floor of columns 20-39 dips into multipath towards the wall
        // (3 mm a row lower, rows 10-14). Noise: +-1 mm, sigma 1 mm. In the band (heights under
        // 13 mm): the wall's first two rows and the floor's two rows right under the foot rise
        // up their column and are dropped; the rest of the floor, dipping or level, stays.
        const int w = 40, h = 30;
        PointSet pts;
        pts.width = w;
        pts.height = h;
        std::vector<float> height(std::size_t(w * h));
        for (int v = 0; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                double up = v < 10 ? 0.006 * (10 - v) : 0.0;
                if (v >= 10 && v < 15 && u >= 20)
                    up = -0.003 * (15 - v);
                up += 0.001 * (((u * 7 + v * 13) % 5) - 2) / 2.0; // deterministic noise
                height[std::size_t(v * w + u)] = float(up);
                pts.x.push_back(float(0.01 * u));
                pts.y.push_back(float(1.0 - up)); // camera coordinates: y down, the floor 1 m below
                pts.z.push_back(float(2.0 + 0.02 * (h - v)));
                pts.pixel.push_back(std::uint32_t(v * w + u));
            }
        Plane floor;
        floor.normal = Eigen::Vector3d(0, -1, 0);
        floor.d = 1.0;
        RawVector<std::uint32_t> kept;
        for (std::uint32_t i = 0; i < std::uint32_t(w * h); ++i)
            if (height[i] < 0.013f)
                kept.push_back(i);
        const std::size_t before = kept.size();
        const std::size_t dropped = dropRisingColumns(pts, floor, kept, 0.001, kFootRiseSigma);
        QCOMPARE(dropped, before - kept.size());
        std::vector<std::uint8_t> in(std::size_t(w * h), 0);
        for (std::uint32_t i : kept)
            in[i] = 1;
        int wallKept = 0, floorDropped = 0;
        for (int v = 8; v < h; ++v)
            for (int u = 0; u < w; ++u) {
                const bool isIn = in[std::size_t(v * w + u)];
                if (v < 10)
                    wallKept += isIn;
                else if (v >= 12)
                    floorDropped += !isIn;
            }
        qInfo("dropped %d of %d band points; wall rows kept %d, level or dipping floor dropped %d", int(dropped),
              int(before), wallKept, floorDropped);
        QCOMPARE(wallKept, 0);
        QCOMPARE(floorDropped, 0);
        // The floor right under the foot of the level half goes too (its column rises into the wall).
        QVERIFY(!in[std::size_t(10 * w + 5)]);
        // Without a floor noise estimate nothing is judged.
        RawVector<std::uint32_t> all(kept);
        QCOMPARE(dropRisingColumns(pts, floor, all, 0.0, kFootRiseSigma), std::size_t(0));
    }

    void framesWithoutFloorFail_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<double>("pitch");
        QTest::newRow("wall only, level") << int(SceneParams::WallOnly) << 0.0;
        QTest::newRow("wall only, pitched 8") << int(SceneParams::WallOnly) << 8.0;
        QTest::newRow("desk from above at 85") << int(SceneParams::DeskFromAbove) << 85.0;
    }
    void framesWithoutFloorFail()
    {
        QFETCH(int, kind);
        QFETCH(double, pitch);
        SceneParams sp;
        sp.kind = SceneParams::Kind(kind);
        sp.pitchDeg = pitch;
        sp.seed = seedBase() + 500 + std::uint64_t(kind);
        const SceneFrame s = renderScene(sp);
        Frame f = frameOf(s, 7);
        f.meta.sourceFile = "scene.bin";
        bool threw = false;
        try {
            computeGroundTruth(f, issueParams());
        } catch (const NoFloorError& e) {
            threw = true;
            qInfo("%s", e.what());
            QCOMPARE(e.code(), ErrorCode::InvalidInput);
            QVERIFY2(QString(e.what()).contains("frame 7"), e.what());
            QVERIFY2(QString(e.what()).contains("no floor") || QString(e.what()).contains("no upward"), e.what());
        }
        QVERIFY2(threw, "a frame without a floor gave a ground truth");
    }

    void realInterleavedFrameRectifiesTheFloorStrip()
    {
        // The real ADSD3500 mode-3 dump: a person on the left, the cubicle wall, a desk on the
        // right 0.3 m below the camera (the largest horizontal plane), and a strip of floor along
        // the bottom rows. Opened by the interleaved reader: 512 x 512 radial depth with the
        // nominal ADSD3500 intrinsics (no distortion model: the floor and the desk come out
        // 15 deg apart, hence several orientations are searched).
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_interleaved/frame_mode3.bin");
        const auto rec = openRecording(sharedPath("data/real/adsd3500_interleaved/frame_mode3.bin"));
        QCOMPARE(rec->info().format, Format::Interleaved);
        const Frame f = rec->readFrame(0);
        QCOMPARE(f.camera.depthKind, DepthKind::Radial);
        GroundTruthParams p = issueParams();
        p.looseThresholdM = 0.05;
        const GroundTruthResult r = computeGroundTruth(f, p);
        std::size_t changed = 0, inStrip = 0, person = 0, desk = 0;
        for (int y = 0; y < 512; ++y)
            for (int x = 0; x < 512; ++x) {
                if (!r.changed.at<std::uint8_t>(y, x))
                    continue;
                ++changed;
                inStrip += y >= 425 && x >= 110 && x < 310;
                // The person stands at about 1 m, left of the floor strip (which is 1.8-2.3 m away).
                person += x < 200 && f.depth.at<float>(y, x) < 1400;
                desk += x >= 330 && y >= 320; // the desk top and its side
            }
        qInfo("real mode-3 frame: axis pitch %.1f roll %.1f, camera %.3f m above the floor; %zu pixels "
              "changed, %zu in the floor strip, %zu on the person, %zu on the desk; floor RMS %.2f -> %.2f mm; "
              "%d walls",
              r.axis.pitchDeg, r.axis.rollDeg, r.axis.floorHeightM, changed, inStrip, person, desk,
              r.floorRmsBeforeMm, r.floorRmsAfterMm, r.axis.walls);
        QVERIFY2(changed >= 4000, "the floor strip was not rectified");
        QVERIFY2(inStrip >= 0.97 * double(changed), "pixels outside the floor strip changed");
        QCOMPARE(person, std::size_t(0));
        QCOMPARE(desk, std::size_t(0));
        QVERIFY2(r.axis.floorHeightM > 0.7 && r.axis.floorHeightM < 1.4, "the plane is not the floor");
    }

    void realShortRangeFrameRectifiesTheFloorStrip()
    {
        // The same scene in the short-range mode 2: the floor strip at 1.3-2.2 m is near the mode's
        // range limit, 15-20 mm noisy with some 3% phase-unwrapping errors (pixels at about half
        // the range), and its near part bends away from the plane that mode 3 measures. Among
        // those errors the strip's windows were not planar and the desk was taken for the floor;
        // then the unrefined loose hypothesis leaned 6 deg from the tight plane (a refusal).
        TOFMPI_REQUIRE_SHARED("data/real/adsd3500_interleaved/frame_mode2.bin");
        const auto rec = openRecording(sharedPath("data/real/adsd3500_interleaved/frame_mode2.bin"));
        const Frame f = rec->readFrame(0);
        const PointSet pts = PointSet::fromFrame(f);
        const FloorEstimate e = estimateFloor(pts);
        QVERIFY2(e.found, e.failure.c_str());
        qInfo("real mode-2 frame: floor estimate pitch %.1f roll %.1f, %.3f m below the camera, %zu points",
              e.pitchDeg, e.rollDeg, e.floor.d, e.support);
        QVERIFY2(e.floor.d > 0.7 && e.floor.d < 1.4, "the floor estimate is not the floor strip");
        GroundTruthParams p = issueParams();
        p.looseThresholdM = 0.05;
        const GroundTruthResult r = computeGroundTruth(f, p);
        std::size_t changed = 0, inStrip = 0, person = 0, desk = 0;
        for (int y = 0; y < 512; ++y)
            for (int x = 0; x < 512; ++x)
                if (r.changed.at<std::uint8_t>(y, x)) {
                    ++changed;
                    inStrip += y >= 425 && x >= 110 && x < 310;
                    person += x < 200 && f.depth.at<float>(y, x) < 1400;
                    desk += x >= 330 && y >= 320;
                }
        qInfo("ground truth: axis pitch %.1f roll %.1f, camera %.3f m above the floor; loose vs tight %.1f deg; "
              "%zu pixels changed, %zu in the strip, %zu on the person, %zu on the desk",
              r.axis.pitchDeg, r.axis.rollDeg, r.axis.floorHeightM, r.normalsAngleDeg, changed, inStrip, person, desk);
        QVERIFY2(changed >= 4000, "the floor strip was not rectified");
        QVERIFY2(inStrip >= 0.97 * double(changed), "pixels outside the floor strip changed");
        QCOMPARE(person, std::size_t(0));
        QCOMPARE(desk, std::size_t(0));
        QVERIFY2(r.axis.floorHeightM > 0.7 && r.axis.floorHeightM < 1.4, "the plane is not the floor");
    }

    void realPicoFramesRectifyTheLabFloor()
    {
        // The paper's lab (Pico Zense, 640 x 360 Z depth registered to RGB, nominal intrinsics):
        // a camera about 1 m above the floor, nearly level; the floor fills the lower third.
        // Its noise is correlated over pixels (registration), so the one-sided floor band is
        // measured on the floor itself; loose 0.10 m / tight 0.03 m for this noisy sensor.
        TOFMPI_REQUIRE_SHARED("data/real/pico/depth_pico_3.png");
        TOFMPI_REQUIRE_SHARED("data/real/pico/depth_pico_5.png");
        for (const char* name : {"data/real/pico/depth_pico_3.png", "data/real/pico/depth_pico_5.png"}) {
            // Through the reader, as the tools open it: the 640 x 360 PNG gets the Pico Zense
            // preset (Z depth) from its size.
            const auto rec = openRecording(sharedPath(name));
            QCOMPARE(rec->info().format, Format::PngFolder);
            QCOMPARE(rec->info().width, 640);
            QCOMPARE(rec->info().height, 360);
            const Frame f = rec->readFrame(0);
            QCOMPARE(f.camera.source, IntrinsicsSource::Preset);
            QVERIFY2(f.camera.sourceDetail.find("pico-zense") != std::string::npos, f.camera.sourceDetail.c_str());
            QCOMPARE(f.camera.K.fx, 460.58518931365654);
            QCOMPARE(f.camera.depthKind, DepthKind::Z);
            const cv::Mat& png = f.depth;
            GroundTruthParams p = issueParams();
            p.tightThresholdM = 0.03;
            const GroundTruthResult r = computeGroundTruth(f, p);
            std::size_t changed = 0, lower = 0;
            for (int y = 0; y < png.rows; ++y)
                for (int x = 0; x < png.cols; ++x)
                    if (r.changed.at<std::uint8_t>(y, x)) {
                        ++changed;
                        lower += y >= 200;
                    }
            qInfo("%s: axis pitch %.1f roll %.1f, camera %.3f m above the floor, %zu pixels changed (%zu in the "
                  "lower rows), floor RMS %.1f -> %.2f mm; %d walls", name, r.axis.pitchDeg, r.axis.rollDeg,
                  r.axis.floorHeightM, changed, lower, r.floorRmsBeforeMm, r.floorRmsAfterMm, r.axis.walls);
            QVERIFY2(r.axis.floorHeightM > 0.9 && r.axis.floorHeightM < 1.15, name);
            QVERIFY2(std::abs(r.axis.pitchDeg) < 5, name);
            QVERIFY2(changed >= 30000, name);
            QVERIFY2(lower >= 0.98 * double(changed), name);
        }
    }

    void userAxisAndCameraAxisAreKept()
    {
        const SceneFrame s = renderScene(smallRoom(20, 5, 900));
        GroundTruthParams p = issueParams();
        p.axisSource = AxisSource::User;
        p.axis = axisFromPitchRoll(20, 5);
        const GroundTruthResult user = computeGroundTruth(frameOf(s, 0), p);
        QCOMPARE(QString::fromStdString(user.axis.source), QString("user"));
        QVERIFY(angleDeg(user.axis.vector, p.axis) < 1e-9);
        p.axisSource = AxisSource::Camera;
        p.looseAngleDeg = p.tightAngleDeg = 30;
        const GroundTruthResult camera = computeGroundTruth(frameOf(s, 0), p);
        QCOMPARE(QString::fromStdString(camera.axis.source), QString("camera"));
        QVERIFY(angleDeg(camera.axis.vector, Eigen::Vector3d(0, -1, 0)) < 1e-9);
        QCOMPARE(groundTruthPreset("reference").axisSource, AxisSource::Camera);
        QCOMPARE(groundTruthPreset("paper").axisSource, AxisSource::Auto);
    }

    void ceilingIsNeverAFloor()
    {
        // A user axis that admits the ceiling: the camera looks up at it; the plane found is
        // above the camera and the frame fails instead of rectifying the ceiling.
        SceneParams sp = smallRoom(-40, 0, 901);
        sp.boxes = 0;
        const SceneFrame s = renderScene(sp);
        GroundTruthParams p = issueParams();
        p.axisSource = AxisSource::User;
        p.axis = axisFromPitch(-40);
        ErrorCode code{};
        const std::string e = errorOf([&] { computeGroundTruth(frameOf(s, 3), p); }, &code);
        QVERIFY2(QString::fromStdString(e).contains("above the camera"), e.c_str());
        QCOMPARE(code, ErrorCode::InvalidInput);
    }

    void recordingAxisReportsDisagreement()
    {
        const SceneFrame s = renderScene(smallRoom(25, -8, 902));
        GroundTruthParams p = issueParams();
        p.axisSource = AxisSource::Recording;
        p.axis = axisFromPitchRoll(25.5, -8.3); // a consensus close to this frame's own
        const GroundTruthResult near = computeGroundTruth(frameOf(s, 0), p);
        QCOMPARE(QString::fromStdString(near.axis.source), QString("auto-recording"));
        QVERIFY(!warns(near, "differs by"));
        QVERIFY(near.axis.frameEstimated && near.axis.frameDisagreementDeg < kFrameAxisToleranceDeg);
        p.axis = axisFromPitchRoll(31, -8); // 6 deg off: the frame says so
        const GroundTruthResult far = computeGroundTruth(frameOf(s, 0), p);
        QVERIFY(far.axis.frameDisagreementDeg > kFrameAxisToleranceDeg);
        QVERIFY(warns(far, "differs by"));
    }

    void recordingConsensus()
    {
        // Seven frames of one rig (pitch 28, roll -7; the robot turns and moves: yaw, height),
        // one frame of a bumped rig (pitch 33) and one wall-only frame.
        QTemporaryDir dir;
        const std::string path = dir.filePath("rig.bin").toStdString();
        const SceneParams sp = smallRoom(28, -7, 0); // seeds set per frame below
        CameraModel cam;
        {
            AdiBinWriter w(path);
            for (int k = 0; k < 9; ++k) {
                SceneParams f = sp;
                f.seed = seedBase() + 1000 + std::uint64_t(k);
                f.yawDeg = -6 + 1.5 * k;
                f.cameraHeightM = 1.1 + 0.01 * k;
                if (k == 4)
                    f.pitchDeg = 33;
                if (k == 7)
                    f.kind = SceneParams::WallOnly, f.pitchDeg = 0;
                const SceneFrame s = renderScene(f);
                cv::Mat d16;
                s.depth.convertTo(d16, CV_16U);
                w.writeFrame(AdiBinMetadata{}, d16);
                cam = s.camera;
            }
            w.finish();
            writeCameraJson(cameraSidecarPath(path), cam);
        }
        const auto rec = openRecording(path);
        RecordingAxisParams rp;
        rp.maxFrames = 9;
        const RecordingAxis ra = estimateRecordingAxis(*rec, rp);
        qInfo("recording axis: pitch %.2f roll %.2f from %zu of %d frames, spread %.2f deg, %zu disagree",
              ra.pitchDeg, ra.rollDeg, ra.framesWithFloor.size(), ra.framesSampled, ra.spreadDeg,
              ra.disagreeing.size());
        QCOMPARE(ra.framesSampled, 9);
        QCOMPARE(int(ra.framesWithFloor.size()), 8); // not the wall
        QVERIFY(std::find(ra.framesWithFloor.begin(), ra.framesWithFloor.end(), 7) == ra.framesWithFloor.end());
        QVERIFY(std::abs(ra.pitchDeg - 28) < 0.5 && std::abs(ra.rollDeg + 7) < 0.5);
        QCOMPARE(ra.disagreeing, std::vector<int>{4});
        // Its axis, used for a frame: the frame agrees; the other rig's frame says it differs.
        GroundTruthParams p = issueParams();
        p.axisSource = AxisSource::Recording;
        p.axis = ra.axis;
        QVERIFY(!warns(computeGroundTruth(rec->readFrame(2), p), "differs by"));
        const GroundTruthResult odd = computeGroundTruth(rec->readFrame(4), p);
        QVERIFY(warns(odd, "differs by"));
        // Far off (12 deg): its floor is not found along the recording's axis; the error says why.
        p.axis = axisFromPitchRoll(40, -7);
        const std::string e = errorOf([&] { computeGroundTruth(rec->readFrame(2), p); });
        QVERIFY2(QString::fromStdString(e).contains("differs by"), e.c_str());
        // A recording without any floor is a NoFloorError naming it.
        const std::string walls = dir.filePath("walls.bin").toStdString();
        {
            AdiBinWriter w(walls);
            SceneParams f = sp;
            f.kind = SceneParams::WallOnly;
            f.pitchDeg = 0;
            cv::Mat d16;
            renderScene(f).depth.convertTo(d16, CV_16U);
            w.writeFrame(AdiBinMetadata{}, d16);
            w.finish();
            writeCameraJson(cameraSidecarPath(walls), cam);
        }
        bool threw = false;
        try {
            estimateRecordingAxis(*openRecording(walls));
        } catch (const NoFloorError& e) {
            threw = QString(e.what()).contains("walls.bin") && QString(e.what()).contains("no floor");
        }
        QVERIFY(threw);
    }

    void paramsJsonKeepsTheAxisSource()
    {
        GroundTruthParams p = issueParams();
        QCOMPARE(paramsFromJson(paramsToJson(p), "x").axisSource, AxisSource::Auto);
        p.axisSource = AxisSource::Recording;
        p.axis = axisFromPitchRoll(30, 10);
        const GroundTruthParams back = paramsFromJson(paramsToJson(p), "x");
        QCOMPARE(back.axisSource, AxisSource::Recording);
        QVERIFY(angleDeg(back.axis, p.axis) < 1e-9);
        // Files written before the axis source hold the axis they used: it is kept.
        QJsonObject old = paramsToJson(issueParams());
        old.remove("axis_source");
        QCOMPARE(paramsFromJson(old, "x").axisSource, AxisSource::User);
        old.remove("axis");
        QCOMPARE(paramsFromJson(old, "x").axisSource, AxisSource::Auto);
        QJsonObject bad = paramsToJson(issueParams());
        bad["axis_source"] = "sideways";
        ErrorCode code{};
        const std::string e = errorOf([&] { paramsFromJson(bad, "proj.json"); }, &code);
        QVERIFY2(QString::fromStdString(e).contains("proj.json") && QString::fromStdString(e).contains("sideways"),
                 e.c_str());
    }
};

QTEST_GUILESS_MAIN(TestFloorAxis)
#include "test_floor_axis.moc"
