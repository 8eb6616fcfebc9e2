// The synthetic room: geometry matches the stated floor plane, MPI bends the floor near the
// walls, output is deterministic, the files read back with their sidecars.

#include "common/error.h"
#include "geometry/cloud.h"
#include "io/recording.h"
#include "support/test_support.h"
#include "synth/synth.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

using namespace tofmpi;

namespace {
SynthParams small()
{
    SynthParams p;
    p.frames = 4;
    p.width = 160;
    p.height = 120;
    p.seed = 42;
    return p;
}
} // namespace

class TestSynth : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void trueDepthLiesOnTheFloorPlane()
    {
        for (DepthKind kind : {DepthKind::Radial, DepthKind::Z}) {
            SynthParams p = small();
            p.depthKind = kind;
            const SynthFrame f = renderSynthFrame(p, 1);
            CameraModel cam = p.camera();
            const PointCloud truth = depthToCloud(f.trueDepthF, cam);
            const PointCloud meas = depthToCloud(f.depth, cam);
            int floor = 0, off = 0;
            double mpiNear = 0, mpiFar = 0;
            int nNear = 0, nFar = 0;
            for (std::size_t i = 0; i < truth.points.size(); ++i) {
                if (f.labels.at<std::uint16_t>(int(i)) != LabelFloor)
                    continue;
                ++floor;
                const Eigen::Vector3d q = truth.points[i].cast<double>();
                if (std::abs(f.floor.normal.dot(q) + f.floor.d) > 1e-4)
                    ++off;
                if (PointCloud::isValid(meas.points[i])) {
                    const float m = f.mpiMm.at<float>(int(i));
                    (m > 20 ? mpiNear : mpiFar) +=
                        f.depth.at<std::uint16_t>(int(i)) - f.trueDepthF.at<float>(int(i));
                    (m > 20 ? nNear : nFar) += 1;
                }
            }
            QVERIFY(floor > 160 * 120 / 5);
            QCOMPARE(off, 0);
            // Near a concave corner the measured floor lies behind the true one.
            QVERIFY(nNear > 50 && nFar > 50);
            QVERIFY2(mpiNear / nNear > 15.0, qPrintable(QString::number(mpiNear / nNear)));
            QVERIFY(std::abs(mpiFar / nFar) < 12.0);
            // The floor normal points towards the camera (up, i.e. -Y in camera coordinates).
            QVERIFY(f.floor.d > 0);
            QVERIFY(f.floor.normal.y() < -0.8);
            QVERIFY(std::abs(f.floor.normal.norm() - 1) < 1e-9);
        }
    }

    void pitchAndHeightShapeTheFloorPlane()
    {
        SynthParams p = small();
        p.frames = 1;
        p.pitchDeg = 25;
        p.pitchSweepDeg = 0;
        p.yawSweepDeg = 0;
        p.cameraHeightM = 1.3;
        const SynthFrame f = renderSynthFrame(p, 0);
        QVERIFY(std::abs(f.floor.d - 1.3) < 1e-12);
        const double angle = std::acos(-f.floor.normal.y()) * 180 / M_PI;
        QVERIFY(std::abs(angle - 25) < 1e-9);
    }

    void deterministicInSeed()
    {
        const SynthFrame a = renderSynthFrame(small(), 2), b = renderSynthFrame(small(), 2);
        QCOMPARE(cv::norm(a.depth, b.depth, cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(a.ab, b.ab, cv::NORM_INF), 0.0);
        SynthParams other = small();
        other.seed = 43;
        QVERIFY(cv::norm(renderSynthFrame(other, 2).depth, a.depth, cv::NORM_L1) > 0);
        // Holes exist but are a small fraction.
        const double valid = double(cv::countNonZero(a.depth)) / a.depth.total();
        QVERIFY(valid > 0.9 && valid < 1.0);
    }

    void writesARecordingWithSidecars()
    {
        QTemporaryDir dir;
        const std::string path = dir.filePath("room.bin").toStdString();
        SynthParams p = small();
        p.writeXyz = true;
        int calls = 0;
        const SynthOutput out = synthesizeRecording(path, p, [&](int, int) { ++calls; });
        QCOMPARE(calls, p.frames);
        const auto rec = openRecording(path);
        QCOMPARE(rec->info().format, Format::AdiBin);
        QCOMPARE(rec->frameCount(), 4);
        QCOMPARE(rec->info().planes, (std::vector<std::string>{"depth", "ab", "xyz"}));
        QCOMPARE(rec->info().camera.source, IntrinsicsSource::Sidecar);
        QCOMPARE(rec->info().camera.depthKind, DepthKind::Radial);
        QVERIFY(rec->info().camera.sameGeometry(p.camera()));
        const SynthFrame f3 = renderSynthFrame(p, 3);
        QCOMPARE(cv::norm(rec->readFrame(3).depth, cv::Mat_<float>(f3.depth), cv::NORM_INF), 0.0);
        // Truth recording: true depth, labels in the AB plane.
        const auto truth = openRecording(out.truthBin);
        QCOMPARE(truth->frameCount(), 4);
        const Frame t3 = truth->readFrame(3);
        QCOMPARE(cv::norm(t3.depth, cv::Mat_<float>(f3.trueDepth), cv::NORM_INF), 0.0);
        QCOMPARE(cv::norm(t3.ab, f3.labels, cv::NORM_INF), 0.0);
        // Truth JSON: per-frame floor planes.
        const QJsonObject doc = QJsonDocument::fromJson(test::readBytes(out.truthJson)).object();
        const QJsonArray frames = doc["frames"].toArray();
        QCOMPARE(frames.size(), 4);
        const QJsonObject plane = frames[3].toObject()["floor_plane"].toObject();
        QVERIFY(std::abs(plane["d"].toDouble() - f3.floor.d) < 1e-12);
        QVERIFY(std::abs(plane["normal"].toArray()[1].toDouble() - f3.floor.normal.y()) < 1e-12);
        QCOMPARE(doc["params"].toObject()["frames"].toInt(), 4);
        QVERIFY(frames[0].toObject()["mpi_max_mm"].toDouble() > 30);
        // No temporary files are left behind.
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files).size(), 4);
    }

    void badParametersAreRejected()
    {
        auto bad = [](auto mutate) {
            SynthParams p = small();
            mutate(p);
            try {
                p.validate();
            } catch (const Error& e) {
                return e.code() == ErrorCode::Usage;
            }
            return false;
        };
        QVERIFY(bad([](SynthParams& p) { p.frames = 0; }));
        QVERIFY(bad([](SynthParams& p) { p.width = 3; }));
        QVERIFY(bad([](SynthParams& p) { p.pitchDeg = 95; }));
        QVERIFY(bad([](SynthParams& p) { p.cameraHeightM = std::nan(""); }));
        QVERIFY(bad([](SynthParams& p) { p.cameraHeightM = 5; }));
        QVERIFY(bad([](SynthParams& p) { p.noiseRelative = -1; }));
        QVERIFY(bad([](SynthParams& p) { p.holeFraction = 1; }));
        QVERIFY(!bad([](SynthParams&) {}));
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(Error, synthesizeRecording(dir.filePath("no/such/dir/x.bin").toStdString(), small()));
    }
};

QTEST_GUILESS_MAIN(TestSynth)
#include "test_synth.moc"
