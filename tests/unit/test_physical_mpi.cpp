// The one-bounce multipath simulation of a pulsed camera (synth/physical.h): exact where the
// physics is (one plane, the gates), its approximation against the dense sum, and the shape of
// the bias (linear in albedo, growing toward the wall, shadows of boxes).

#include "common/error.h"
#include "io/recording.h"
#include "support/test_support.h"
#include "synth/physical.h"
#include "synth/raycast.h"
#include "synth/synth.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>

using namespace tofmpi;

namespace {

/// A camera 1 m above a floor (z = 0), looking along +y pitched down by 20 deg, with a back
/// wall at y = wallY (none when wallY <= 0): the hits of a w x h image, 70 deg across.
SurfaceHits floorAndWall(int w, int h, double wallY, double floorAlbedo = 0.35, double wallAlbedo = 0.7)
{
    SurfaceHits s;
    s.allocate(w, h);
    const double f = (w / 2.0) / std::tan(35.0 * M_PI / 180);
    const Eigen::Matrix3d R = cameraToRoom(20, 0);
    const Eigen::Vector3d C(0, 0, 1);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            Eigen::Vector3d dc((u - (w - 1) / 2.0) / f, (v - (h - 1) / 2.0) / f, 1.0);
            dc.normalize();
            const Eigen::Vector3d d = R * dc;
            double best = 1e30;
            int which = -1;
            if (d.z() < 0 && -C.z() / d.z() < best)
                best = -C.z() / d.z(), which = 0;
            if (wallY > 0 && d.y() > 0 && (wallY - C.y()) / d.y() < best)
                best = (wallY - C.y()) / d.y(), which = 1;
            if (which < 0 || best > 15)
                continue; // beyond the sensor's range (the floor near the horizon)
            const std::size_t i = std::size_t(v) * std::size_t(w) + std::size_t(u);
            s.point[i] = (C + best * d).cast<float>();
            s.normal[i] = which == 0 ? Eigen::Vector3f(0, 0, 1) : Eigen::Vector3f(0, -1, 0);
            s.albedo[i] = float(which == 0 ? floorAlbedo : wallAlbedo);
            s.solidAngle[i] = float(std::pow(dc.z(), 3) / (f * f));
            s.surface[i] = std::uint16_t(which + 1);
        }
    return s;
}

double trueRange(const SurfaceHits& s, std::size_t i)
{
    return (s.point[i].cast<double>() - Eigen::Vector3d(0, 0, 1)).norm();
}

/// Median of the bias (mm) of the frame's floor pixels.
double floorMedianBias(const SynthFrame& f)
{
    std::vector<float> b;
    for (int i = 0; i < int(f.labels.total()); ++i)
        if (f.labels.at<std::uint16_t>(i) == LabelFloor)
            b.push_back(f.mpiMm.at<float>(i));
    std::nth_element(b.begin(), b.begin() + long(b.size() / 2), b.end());
    return b[b.size() / 2];
}

SynthParams physicalRoom(int w, int h)
{
    SynthParams p;
    p.frames = 1;
    p.width = w;
    p.height = h;
    p.pitchSweepDeg = 0;
    p.yawSweepDeg = 0;
    p.pitchDeg = 18;
    p.holeFraction = 0;
    p.holeBlobs = 0;
    p.mpiModel = MpiModel::Physical;
    return p;
}

} // namespace

class TestPhysicalMpi : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void onePlaneHasNoMultipath()
    {
        const SurfaceHits s = floorAndWall(160, 120, 0);
        for (const double pulse : {0.0, 40.0}) {
            PhysicalMpiParams p;
            p.pulseNs = pulse; // 40 ns: a 12 m window; the floor reaches 15 m
            const PhysicalReturn r = simulatePhysicalReturn(s, Eigen::Vector3d(0, 0, 1), {}, p);
            double worst = 0;
            int seen = 0, late = 0, lost = 0;
            const double window = 0.299792458 * pulse; // the pulse as a path length
            for (std::size_t i = 0; i < s.point.size(); ++i) {
                if (!(s.solidAngle[i] > 0))
                    continue;
                QCOMPARE(r.indirect.at<float>(int(i)), 0.f);
                const double range = r.rangeM.at<float>(int(i)), truth = trueRange(s, i);
                if (pulse > 0 && 2 * truth >= 2 * window) { // past both gates: nothing returns
                    QCOMPARE(range, 0.0);
                    ++lost;
                } else if (pulse > 0 && 2 * truth > window) { // in the second gate only: T / 2
                    QVERIFY(std::abs(range - window / 2) < 1e-5);
                    ++late;
                } else {
                    worst = std::max(worst, std::abs(range - truth));
                    ++seen;
                }
            }
            QVERIFY(seen > 5000);
            QVERIFY(pulse == 0 || (late > 100 && lost > 100));
            QVERIFY2(worst < 2e-6, qPrintable(QString("pulse %1 ns: %2 m off").arg(pulse).arg(worst)));
        }
    }

    void returnsInsideTheWindowGiveTheWeightedMeanDelay()
    {
        // A long pulse holds every return in the first window: the gates' ratio is then the
        // energy-weighted mean delay, which the ideal model computes directly.
        const SurfaceHits s = floorAndWall(160, 120, 3.2);
        PhysicalMpiParams ideal, gated, shortPulse;
        gated.pulseNs = 1000;
        shortPulse.pulseNs = 24; // 7.2 m of path: the longest bounces fall in the second gate
        const Eigen::Vector3d C(0, 0, 1);
        const PhysicalReturn a = simulatePhysicalReturn(s, C, {}, ideal), b = simulatePhysicalReturn(s, C, {}, gated),
                             c = simulatePhysicalReturn(s, C, {}, shortPulse);
        double worst = 0, moved = 0, meanIndirect = 0;
        int n = 0;
        for (int i = 0; i < int(s.point.size()); ++i) {
            if (!(s.solidAngle[std::size_t(i)] > 0))
                continue;
            worst = std::max(worst, double(std::abs(a.rangeM.at<float>(i) - b.rangeM.at<float>(i))));
            moved = std::max(moved, double(std::abs(a.rangeM.at<float>(i) - c.rangeM.at<float>(i))));
            meanIndirect += a.indirect.at<float>(i);
            ++n;
        }
        qInfo("ideal vs 1000 ns window: %.2g m; vs 24 ns: up to %.1f mm; indirect / direct %.3f on average", worst,
              moved * 1e3, meanIndirect / n);
        QVERIFY(meanIndirect / n > 0.01); // there is multipath to average
        QVERIFY2(worst < 2e-5, "the in-window gates differ from the weighted mean");
        QVERIFY2(moved > 1e-3, "a short pulse's gates should cut late returns");
    }

    void approximationAgainstTheDenseSum()
    {
        // The lit patches summed pixel by pixel (patch step 1) and the indirect sums evaluated at
        // every pixel (receiver step 1) are the dense reference of the default grids.
        SynthParams p = physicalRoom(160, 120);
        const SynthFrame coarse = renderSynthFrame(p, 0);
        p.physical.patchStep = 1;
        const SynthFrame densePatches = renderSynthFrame(p, 0);
        p.physical.patchStep = 8;
        p.physical.receiverStep = 1;
        const SynthFrame denseReceivers = renderSynthFrame(p, 0);
        const double b0 = floorMedianBias(coarse), b1 = floorMedianBias(densePatches), b2 = floorMedianBias(denseReceivers);
        double worstReceiver = 0, worstPatch = 0;
        for (int i = 0; i < int(coarse.labels.total()); ++i)
            if (coarse.labels.at<std::uint16_t>(i) == LabelFloor) {
                worstReceiver = std::max(worstReceiver, double(std::abs(coarse.mpiMm.at<float>(i) - denseReceivers.mpiMm.at<float>(i))));
                worstPatch = std::max(worstPatch, double(std::abs(denseReceivers.mpiMm.at<float>(i) - densePatches.mpiMm.at<float>(i))));
            }
        qInfo("floor median bias: %.2f mm (patches of 8 px, receivers every 4 px), %.2f mm (every pixel a patch; "
              "largest difference %.2f mm), %.2f mm (every pixel a receiver; largest difference %.2f mm)",
              b0, b1, worstPatch, b2, worstReceiver);
        QVERIFY(b1 > 5);
        QVERIFY2(worstReceiver < 0.05 * b2, "the receivers' interpolation is off by 5% of the bias somewhere");
        QVERIFY2(std::abs(b0 - b1) < 0.01 * b1, "the patch grid moves the floor bias by 1% or more");
        QVERIFY2(std::abs(b0 - b2) < 0.01 * b2, "the receiver grid moves the floor bias by 1% or more");
    }

    void linearInAlbedoAtLowAlbedo()
    {
        SynthParams p = physicalRoom(160, 120);
        auto withAlbedo = [&](double a, double floor) {
            p.physical.wallAlbedo = p.physical.ceilingAlbedo = p.physical.boxAlbedo = a;
            p.physical.floorAlbedo = floor;
            return floorMedianBias(renderSynthFrame(p, 0));
        };
        const double low = withAlbedo(0.02, 0.35), twice = withAlbedo(0.04, 0.35), otherFloor = withAlbedo(0.02, 0.2);
        qInfo("floor median bias: %.3f mm at albedo 0.02, %.3f mm at 0.04 (ratio %.3f); %.3f mm with a darker floor",
              low, twice, twice / low, otherFloor);
        QVERIFY(low > 0.1);
        QVERIFY2(std::abs(twice / low - 2) < 0.05, "the bias is not linear in the walls' albedo");
        // The floor's own albedo cancels: it scales its direct and indirect return alike.
        QVERIFY(std::abs(otherFloor - low) < 1e-3 * low);
    }

    void growsTowardTheWall()
    {
        // The wall's bounce biases the whole floor, more the nearer the wall, down to a few
        // decimetres from it; at the corner itself the bounce's extra path goes to zero.
        const SurfaceHits s = floorAndWall(160, 120, 3.2);
        const PhysicalReturn r = simulatePhysicalReturn(s, Eigen::Vector3d(0, 0, 1), {}, PhysicalMpiParams{});
        const double edges[] = {0.0, 0.1, 0.3, 0.6, 1.0, 1.5, 10};
        double sum[6] = {0, 0, 0, 0, 0, 0};
        int count[6] = {0, 0, 0, 0, 0, 0};
        for (std::size_t i = 0; i < s.point.size(); ++i) {
            if (s.surface[i] != 1 || !(s.solidAngle[i] > 0))
                continue;
            const double toWall = 3.2 - s.point[i].y();
            for (int b = 0; b < 6; ++b)
                if (toWall >= edges[b] && toWall < edges[b + 1]) {
                    sum[b] += (r.rangeM.at<float>(int(i)) - trueRange(s, i)) * 1e3;
                    ++count[b];
                }
        }
        double mean[6];
        for (int b = 0; b < 6; ++b) {
            QVERIFY(count[b] > 10);
            mean[b] = sum[b] / count[b];
        }
        qInfo("floor bias by distance to the wall: %.1f (< 0.1 m), %.1f (0.1-0.3), %.1f (0.3-0.6), %.1f (0.6-1), %.1f "
              "(1-1.5), %.1f mm (> 1.5 m)", mean[0], mean[1], mean[2], mean[3], mean[4], mean[5]);
        QVERIFY(mean[5] > 0);
        QVERIFY(mean[4] > mean[5] && mean[3] > mean[4] && mean[2] > mean[3]);
    }

    void boxesCastMultipathShadows()
    {
        // An occluder between the floor in front of it and the wall's lower part: the floor
        // there loses the wall's bounce; floor off to the side does not.
        const SurfaceHits s = floorAndWall(160, 120, 3.2);
        const Eigen::Vector3d C(0, 0, 1);
        const std::vector<SynthBox> box = {{{-0.3, 2.4, 0.0}, {0.3, 2.6, 0.5}}};
        const PhysicalReturn open = simulatePhysicalReturn(s, C, {}, PhysicalMpiParams{}),
                             shadowed = simulatePhysicalReturn(s, C, box, PhysicalMpiParams{});
        double inShadow = 0, aside = 0;
        int nIn = 0, nAside = 0;
        for (std::size_t i = 0; i < s.point.size(); ++i) {
            if (s.surface[i] != 1 || !(s.solidAngle[i] > 0))
                continue;
            const Eigen::Vector3f q = s.point[i];
            const double drop = (open.rangeM.at<float>(int(i)) - shadowed.rangeM.at<float>(int(i))) * 1e3;
            if (std::abs(q.x()) < 0.15f && q.y() > 2.0f && q.y() < 2.35f)
                inShadow += drop, ++nIn;
            else if (std::abs(q.x()) > 1.6f && q.y() > 2.0f && q.y() < 2.35f)
                aside += drop, ++nAside;
        }
        qInfo("the box lowers the bias by %.2f mm in front of it, %.3f mm off to the side", inShadow / nIn, aside / nAside);
        QVERIFY(nIn > 20 && nAside > 20);
        QVERIFY(inShadow / nIn > 1.0);
        QVERIFY(inShadow / nIn > 10 * std::abs(aside / nAside));
    }

    void physicalRecordingWithItsTruth()
    {
        // `tofmpi synth --mpi-model physical`: the truth holds the bias per pixel (the truth
        // file's confidence plane), the albedos drawn for each frame and the floor's median bias;
        // the measured depth is the true depth plus that bias plus noise.
        QTemporaryDir tmp;
        SynthParams p = physicalRoom(96, 72);
        p.frames = 2;
        p.physical.albedoJitter = 0.1;
        const SynthOutput out = synthesizeRecording(tmp.filePath("phys.bin").toStdString(), p);
        const auto rec = openRecording(out.recording), truth = openRecording(out.truthBin);
        const QJsonObject doc = QJsonDocument::fromJson(test::readBytes(out.truthJson)).object();
        QCOMPARE(doc["params"].toObject()["mpi_model"].toString(), QString("physical"));
        QSet<double> floors;
        for (int k = 0; k < 2; ++k) {
            const QJsonObject fj = doc["frames"].toArray()[k].toObject();
            const double albedo = fj["albedo"].toObject()["floor"].toDouble();
            QVERIFY(albedo >= 0.25 && albedo <= 0.45);
            floors.insert(albedo);
            const Frame m = rec->readFrame(k), t = truth->readFrame(k);
            QVERIFY(!t.confidence.empty());
            const SynthFrame f = renderSynthFrame(p, k);
            QCOMPARE(cv::norm(t.confidence, f.mpiMm, cv::NORM_INF), 0.0);
            // Measured - true = bias + noise, on the valid floor pixels.
            double sum = 0;
            int n = 0;
            for (int i = 0; i < int(f.labels.total()); ++i)
                if (f.labels.at<std::uint16_t>(i) == LabelFloor && m.depth.at<float>(i) > 0) {
                    sum += m.depth.at<float>(i) - t.depth.at<float>(i) - f.mpiMm.at<float>(i);
                    ++n;
                }
            QVERIFY(n > 1000);
            QVERIFY2(std::abs(sum / n) < 2.0, qPrintable(QString("mean residual %1 mm").arg(sum / n)));
            QVERIFY(fj["floor_mpi_median_mm"].toDouble() > 5);
        }
        QCOMPARE(floors.size(), 2); // drawn per frame
    }

    void badParameters()
    {
        PhysicalMpiParams p;
        p.wallAlbedo = 0;
        QVERIFY_THROWS_EXCEPTION(Error, p.validate());
        p = {};
        p.patchStep = 0;
        QVERIFY_THROWS_EXCEPTION(Error, p.validate());
        p = {};
        p.pulseNs = -1;
        QVERIFY_THROWS_EXCEPTION(Error, p.validate());
        QVERIFY_THROWS_EXCEPTION(Error, parseMpiModel("raytraced"));
        SurfaceHits tiny;
        tiny.allocate(1, 1);
        QVERIFY_THROWS_EXCEPTION(Error, simulatePhysicalReturn(tiny, Eigen::Vector3d::Zero(), {}, PhysicalMpiParams{}));
        SurfaceHits torn = floorAndWall(32, 24, 3.2);
        torn.albedo.pop_back();
        QVERIFY_THROWS_EXCEPTION(Error, simulatePhysicalReturn(torn, Eigen::Vector3d::Zero(), {}, PhysicalMpiParams{}));
        QCOMPARE(parseMpiModel("physical"), MpiModel::Physical);
    }
};

QTEST_GUILESS_MAIN(TestPhysicalMpi)
#include "test_physical_mpi.moc"
