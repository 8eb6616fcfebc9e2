// The tofmpi CLI as a user runs it: help, version, info (text and JSON), synth, export in every
// format, and the documented exit codes with clear messages for bad input.

#include "geometry/sidecar.h"
#include "groundtruth/groundtruth.h"
#include "groundtruth/params.h"
#include "io/adi_bin_writer.h"
#include "io/cloud_files.h"
#include "io/pcd.h"
#include "io/recording.h"
#include "review/project.h"
#include "support/cli_run.h"
#include "support/scene.h"
#include "support/test_support.h"

#include <algorithm>
#include <vector>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <opencv2/imgcodecs.hpp>

using namespace tofmpi;

namespace {

using Run = tofmpi::test::CliRun;

Run runCli(const QStringList& args)
{
    return tofmpi::test::runTofmpi(args, 120000);
}

} // namespace

class TestCli : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString sample_;

private Q_SLOTS:
    void initTestCase()
    {
        sample_ = dir_.filePath("room.bin");
        const Run r = runCli({"synth", "--out", sample_, "--frames", "3", "--width", "160",
                              "--height", "120", "--seed", "5", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo::exists(sample_ + ".truth.json"));
    }

    void helpAndVersion()
    {
        Run r = runCli({"--help"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("info") && r.out.contains("export") && r.out.contains("synth"));
        QVERIFY(r.out.contains("Exit codes"));
        r = runCli({"--version"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.startsWith("tofmpi "));
        for (const char* cmd : {"info", "export", "synth", "gt", "metrics"}) {
            r = runCli({cmd, "--help"});
            QCOMPARE(r.code, 0);
            QVERIFY2(r.out.contains("Usage: tofmpi " + QString(cmd)), qPrintable(r.out));
            QVERIFY(r.out.contains("Exit codes"));
            QCOMPARE(runCli({cmd, "--version"}).code, 0);
        }
        // A help of several lines goes on in the description column.
        r = runCli({"train", "--help"});
        QVERIFY2(r.code == 0 && r.out.contains("--crop WxH") &&
                     r.out.contains("\n" + QString(28, ' ') + "validation on whole frames); 0: whole frames"),
                 qPrintable(r.out));
        QCOMPARE(runCli({}).code, 2);
        r = runCli({"frobnicate"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("unknown command"));
    }

    void infoJsonOnTheSynthRecording()
    {
        const Run r = runCli({"info", sample_, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["format"].toString(), QString("adi-bin"));
        QCOMPARE(o["frames"].toInt(), 3);
        QCOMPARE(o["width"].toInt(), 160);
        QCOMPARE(o["height"].toInt(), 120);
        QCOMPARE(o["planes"].toArray().size(), 2);
        QCOMPARE(o["depth_kind"].toString(), QString("radial"));
        const QJsonObject k = o["intrinsics"].toObject();
        for (const char* key : {"fx", "fy", "cx", "cy"})
            QVERIFY2(k[key].toDouble() > 0, key);
        QCOMPARE(k["source"].toString(), QString("sidecar"));
        QVERIFY(o["first_frame"].toObject()["valid_fraction"].toDouble() > 0.9);
        // Text form.
        const Run t = runCli({"info", sample_});
        QCOMPARE(t.code, 0);
        QVERIFY(t.out.contains("intrinsics:") && t.out.contains("sidecar"));
        // The formats read, from the reader table.
        const Run f = runCli({"info", "--formats", "--json"});
        QCOMPARE(f.code, 0);
        const QJsonArray formats = QJsonDocument::fromJson(f.out.toUtf8()).array();
        QVERIFY(formats.size() >= 8);
        QCOMPARE(formats.at(0).toObject().value("name").toString(), QString("adi-bin"));
        QVERIFY(formats.at(0).toObject().value("patterns").toArray().contains(QString("*.bin")));
        QVERIFY(runCli({"info", "--formats"}).out.contains("pcd"));
        const Run none = runCli({"info"});
        QCOMPARE(none.code, 2);
        QVERIFY2(none.err.contains("FILE is required"), qPrintable(none.err));
    }

    void infoOnSharedRecordings()
    {
        TOFMPI_REQUIRE_SHARED("data/adi/adsd3500_truncated.bin");
        Run r = runCli({"info", QString::fromStdString(test::sharedPath("data/adi/adsd3500_truncated.bin")), "--json"});
        QCOMPARE(r.code, 0);
        QVERIFY2(r.err.contains("warning:") && r.err.contains("frame 2"), qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toInt(), 2);
        r = runCli({"info", QString::fromStdString(test::sharedPath("data/adi/ad96tof1_synthetic_2frames")),
                    "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["format"].toString(), QString("aditof-a1b"));
        QCOMPARE(o["depth_kind"].toString(), QString("z"));
        QCOMPARE(o["intrinsics"].toObject()["source"].toString(), QString("header"));
        // User intrinsics and depth kind override.
        r = runCli({"info", QString::fromStdString(test::sharedPath("data/adi/ad96tof1_synthetic_2frames")),
                    "--json", "--intrinsics", "400,401,320,240", "--depth-kind", "radial"});
        QCOMPARE(r.code, 0);
        const QJsonObject u = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(u["intrinsics"].toObject()["fy"].toDouble(), 401.0);
        QCOMPARE(u["intrinsics"].toObject()["source"].toString(), QString("user"));
        QCOMPARE(u["depth_kind"].toString(), QString("radial"));
    }

    void exportEveryFormat()
    {
        const auto rec = openRecording(sample_.toStdString());
        const Frame f1 = rec->readFrame(1);
        for (const char* fmt : {"png16", "pcd", "ply", "npy"}) {
            const QString out = dir_.filePath(QString("export_%1").arg(fmt));
            const Run r = runCli({"export", sample_, "--frames", "1-2", "--to", out, "--as", fmt, "--quiet"});
            QVERIFY2(r.code == 0, qPrintable(r.err));
            QStringList files = QDir(out).entryList(QDir::Files, QDir::Name);
            QCOMPARE(files.size(), QString(fmt) == "npy" ? 5 : 3);
            QVERIFY(files.contains("camera.json"));
        }
        // PNG: equal to the depth; the folder re-opens with the same camera.
        const cv::Mat png = cv::imread(dir_.filePath("export_png16/frame_00001.png").toStdString(), cv::IMREAD_UNCHANGED);
        QCOMPARE(png.type(), CV_16UC1);
        QCOMPARE(cv::norm(cv::Mat_<float>(png), f1.depth, cv::NORM_INF), 0.0);
        const auto again = openRecording(dir_.filePath("export_png16").toStdString());
        QCOMPARE(again->frameCount(), 2);
        QVERIFY(again->info().camera.sameGeometry(rec->info().camera));
        // PCD: the same points.
        const auto pcd = openRecording(dir_.filePath("export_pcd/frame_00001.pcd").toStdString());
        const PointCloud a = frameCloud(pcd->readFrame(0)), b = frameCloud(f1);
        QCOMPARE(a.points.size(), b.points.size());
        for (std::size_t i = 0; i < a.points.size(); i += 97)
            QVERIFY(PointCloud::isValid(b.points[i]) ? a.points[i] == b.points[i] : !PointCloud::isValid(a.points[i]));
        // PLY: header with the valid-point count, binary body of the right size.
        const QByteArray ply = test::readBytes(dir_.filePath("export_ply/frame_00001.ply").toStdString());
        const QByteArray count = QByteArray::number(qulonglong(b.validCount()));
        QVERIFY(ply.contains("element vertex " + count + "\n"));
        QCOMPARE(ply.size() - (ply.indexOf("end_header\n") + 11), qsizetype(b.validCount() * 12));
        // NPY: magic, shape, 64-byte aligned header.
        const QByteArray npy = test::readBytes(dir_.filePath("export_npy/frame_00001_depth.npy").toStdString());
        QVERIFY(npy.startsWith("\x93NUMPY"));
        QVERIFY(npy.contains("'shape': (120, 160)"));
        QCOMPARE(npy.size(), 128 + 120 * 160 * 4);
        const QByteArray xyz = test::readBytes(dir_.filePath("export_npy/frame_00001_xyz.npy").toStdString());
        QVERIFY(xyz.contains("'shape': (120, 160, 3)"));
    }

    void groundTruthCommand()
    {
        const QString out = dir_.filePath("gt_out");
        Run r = runCli({"gt", sample_, "--frame", "1", "--axis-pitch", "20", "--loose-threshold", "0.1",
                        "--out", out, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        for (const char* stage : {"loose", "tight"}) {
            const QJsonObject s = o[stage].toObject();
            QCOMPARE(s["normal"].toArray().size(), 3);
            QVERIFY(s["d"].toDouble() > 0.5 && s["d"].toDouble() < 1.5); // camera height 1 m
            QVERIFY(s["inliers"].toDouble() > 1000);
        }
        QVERIFY(o["changed_pixels"].toDouble() > 1000);
        QVERIFY(o["floor_rms_before_mm"].toDouble() > o["floor_rms_after_mm"].toDouble());
        QVERIFY(o["ms"].toDouble() > 0);
        QCOMPARE(o["frame"].toInt(), 1);
        const cv::Mat gt = cv::imread(QDir(out).filePath("gt_depth.png").toStdString(), cv::IMREAD_UNCHANGED);
        const cv::Mat mask = cv::imread(QDir(out).filePath("mask.png").toStdString(), cv::IMREAD_UNCHANGED);
        QCOMPARE(gt.type(), CV_16UC1);
        QCOMPARE(gt.cols, 160);
        QCOMPARE(mask.type(), CV_8UC1);
        QCOMPARE(double(cv::countNonZero(mask)), o["changed_pixels"].toDouble());
        QVERIFY(QFileInfo::exists(QDir(out).filePath("gt.json")));
        // Same seed, same result; the reference preset runs too.
        const Run again = runCli({"gt", sample_, "--frame", "1", "--axis-pitch", "20", "--loose-threshold", "0.1", "--json"});
        QCOMPARE(QJsonDocument::fromJson(again.out.toUtf8()).object()["tight"].toObject()["d"].toDouble(),
                 o["tight"].toObject()["d"].toDouble());
        r = runCli({"gt", sample_, "--preset", "reference", "--axis-pitch", "20", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QJsonDocument::fromJson(r.out.toUtf8()).object()["fill_rate"].toDouble() < 1.0);
        // Text output and bad parameters.
        r = runCli({"gt", sample_, "--axis-pitch", "20"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.contains("floor RMS"));
        for (const QStringList& bad : {QStringList{"--loose-threshold", "-1"}, QStringList{"--tight-angle", "95"},
                                       QStringList{"--axis", "0,0,0"}, QStringList{"--preset", "nope"},
                                       QStringList{"--axis", "1,2"}, QStringList{"--iterations", "0"}}) {
            r = runCli(QStringList{"gt", sample_} + bad);
            QVERIFY2(r.code == 2, qPrintable(bad.join(' ') + ": " + r.err));
        }
        r = runCli({"gt", sample_, "--frame", "7"});
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains("frame 7"));
    }

    /// Without the pitch: the axis comes from the frame and is reported; a frame without a
    /// floor exits 3 naming the frame and the reason; batch-gt leaves it pending with it.
    void groundTruthWithoutThePitch()
    {
        // Frame 0: a room seen by a camera pitched 35 deg and rolled 10 deg; frame 1: a wall only.
        const QString rec = dir_.filePath("tilted.bin");
        test::SceneParams room;
        room.width = 320;
        room.height = 240;
        room.pitchDeg = 35;
        room.rollDeg = 10;
        room.seed = 41;
        test::SceneParams wall = room;
        wall.kind = test::SceneParams::WallOnly;
        wall.pitchDeg = 0;
        {
            AdiBinWriter w(rec.toStdString());
            for (const test::SceneParams& sp : {room, wall}) {
                const test::SceneFrame s = test::renderScene(sp);
                cv::Mat d16;
                s.depth.convertTo(d16, CV_16U);
                w.writeFrame(AdiBinMetadata{}, d16);
            }
            w.finish();
            CameraModel cam = test::renderScene(room).camera;
            cam.source = IntrinsicsSource::Sidecar;
            writeCameraJson(cameraSidecarPath(rec.toStdString()), cam);
        }
        Run r = runCli({"gt", rec, "--frame", "0", "--loose-threshold", "0.10", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject axis = QJsonDocument::fromJson(r.out.toUtf8()).object()["axis"].toObject();
        QCOMPARE(axis["source"].toString(), QString("auto-frame"));
        QVERIFY2(std::abs(axis["pitch_deg"].toDouble() - 35) < 1 && std::abs(axis["roll_deg"].toDouble() - 10) < 1,
                 qPrintable(r.out));
        QCOMPARE(axis["vector"].toArray().size(), 3);
        QVERIFY(std::abs(axis["floor_height_m"].toDouble() - room.cameraHeightM) < 0.02);
        // The user's axis wins; the camera's -Y on request; the reference preset keeps it.
        r = runCli({"gt", rec, "--axis-pitch", "33", "--axis-roll", "9", "--loose-threshold", "0.1", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object()["axis"].toObject();
        QCOMPARE(o["source"].toString(), QString("user"));
        QVERIFY(std::abs(o["pitch_deg"].toDouble() - 33) < 1e-9 && std::abs(o["roll_deg"].toDouble() - 9) < 1e-9);
        r = runCli({"gt", rec, "--preset", "reference", "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["axis"].toObject()["source"].toString(),
                 QString("camera"));
        r = runCli({"gt", rec, "--preset", "reference", "--axis", "auto", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["axis"].toObject()["source"].toString(),
                 QString("auto-frame"));
        for (const QStringList& bad : {QStringList{"--axis", "sideways"}, QStringList{"--axis-roll", "95"},
                                       QStringList{"--axis", "auto", "--axis-pitch", "10"}}) {
            r = runCli(QStringList{"gt", rec} + bad);
            QVERIFY2(r.code == 2, qPrintable(bad.join(' ') + ": " + r.err));
        }
        // The recording's consensus axis (the wall frame has none and is left out of it).
        r = runCli({"gt", rec, "--frame", "0", "--axis", "recording", "--loose-threshold", "0.1", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        o = QJsonDocument::fromJson(r.out.toUtf8()).object()["axis"].toObject();
        QCOMPARE(o["source"].toString(), QString("auto-recording"));
        QVERIFY2(std::abs(o["pitch_deg"].toDouble() - 35) < 1, qPrintable(r.out));
        QVERIFY2(r.err.contains("floor axis of the recording") && r.err.contains("1 of 2 sampled frames"), qPrintable(r.err));
        // The wall: no floor, exit 3, the frame and the reason named, nothing written.
        const QString out = dir_.filePath("wall_gt");
        r = runCli({"gt", rec, "--frame", "1", "--out", out});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("tilted.bin: frame 1") && r.err.contains("no upward-facing surface"), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(QDir(out).filePath("gt_depth.png")));
        // batch-gt: the floor frame gets its ground truth, the wall frame stays pending with the
        // reason; that is not a failed frame (exit 0), and the manifest records the axis.
        const QString batch = dir_.filePath("batch_axis");
        r = runCli({"batch-gt", rec, "--out", batch, "--accept-if", "always", "--json", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["no_floor"].toInt(), 1);
        const QJsonObject m = QJsonDocument::fromJson(test::readBytes(QDir(batch).filePath("manifest.json").toStdString())).object();
        const QJsonArray items = m["entries"].toArray();
        QCOMPARE(items.size(), 2);
        QCOMPARE(items[0].toObject()["decision"].toString(), QString("accepted"));
        QCOMPARE(items[0].toObject()["summary"].toObject()["axis_source"].toString(), QString("auto-frame"));
        QVERIFY(std::abs(items[0].toObject()["summary"].toObject()["axis_pitch_deg"].toDouble() - 35) < 1);
        QCOMPARE(items[1].toObject()["decision"].toString(), QString("pending"));
        QVERIFY2(items[1].toObject()["note"].toString().contains("no floor"), qPrintable(items[1].toObject()["note"].toString()));
        const QString csv = QString::fromUtf8(test::readBytes(QDir(batch).filePath("manifest.csv").toStdString()));
        QVERIFY(csv.section(QLatin1Char('\n'), 0, 0).contains("summary_axis_pitch_deg"));
        r = runCli({"review", rec, "--project", dir_.filePath("batch_axis/tilted.bin.tofmpi.json"), "--json"});
        QVERIFY2(r.out.contains("no upward-facing surface"), qPrintable(r.out + r.err));
        // batch-gt --axis recording: every frame along the recording's axis, kept in the project.
        const QString batch2 = dir_.filePath("batch_recording_axis");
        r = runCli({"batch-gt", rec, "--out", batch2, "--axis", "recording", "--accept-if", "always", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err + r.out));
        const QJsonObject m2 = QJsonDocument::fromJson(test::readBytes(QDir(batch2).filePath("manifest.json").toStdString())).object();
        QCOMPARE(m2["entries"].toArray()[0].toObject()["summary"].toObject()["axis_source"].toString(),
                 QString("auto-recording"));
        const QJsonObject proj = QJsonDocument::fromJson(test::readBytes(QDir(batch2).filePath("tilted.bin.tofmpi.json").toStdString())).object();
        QVERIFY2(QJsonDocument(proj).toJson().contains("\"axis_source\": \"recording\""), "the project lacks the recording's axis");
        const QJsonObject cached = proj["recordingAxis"].toObject();
        QVERIFY2(std::abs(cached["pitchDeg"].toDouble() - 35) < 1, "the recording's axis is not cached in the project");
        QCOMPARE(cached["framesWithFloor"].toArray(), QJsonArray{0});
        QCOMPARE(cached["framesSampled"].toInt(), 2);
    }

    void metricsCommand()
    {
        Run r = runCli({"metrics", sample_, "--frames", "0-1", "--axis-pitch", "20", "--loose-threshold", "0.1",
                        "--bins", "5", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray frames = o["frames"].toArray();
        QCOMPARE(frames.size(), 2);
        for (const auto& f : frames) {
            const double cg = f.toObject()["curvature_gradient"].toDouble(-1);
            QVERIFY(cg >= 0 && cg <= 1);
            QVERIFY(f.toObject().contains("gt"));
            // Raw and ground truth on the ground truth's floor pixels: one pixel set.
            const QJsonObject raw = f.toObject()["raw"].toObject(), gt = f.toObject()["gt"].toObject();
            QCOMPARE(raw["region"].toString(), QString("floor"));
            QCOMPARE(raw["definition"].toString(), QString("least-squares"));
            QVERIFY(raw["inliers"].toDouble() > 1000);
            QCOMPARE(raw["inliers"].toDouble(), gt["inliers"].toDouble());
        }
        QCOMPARE(o["metric"].toObject()["region"].toString(), QString("floor"));
        QVERIFY(o["metric"].toObject()["plane"].toString().contains("least-squares plane"));
        // The largest plane's metric does not depend on the RANSAC seed.
        QStringList values;
        for (const char* seed : {"1", "7"}) {
            const Run s = runCli({"metrics", sample_, "--frames", "0", "--no-gt", "--region", "largest-plane",
                                  "--metric-seed", seed, "--json"});
            QVERIFY2(s.code == 0, qPrintable(s.err));
            values << QString::number(QJsonDocument::fromJson(s.out.toUtf8()).object()["frames"].toArray()[0]
                                          .toObject()["curvature_gradient"].toDouble(), 'f', 12);
        }
        QCOMPARE(values[0], values[1]);
        // The reference code's definition: the largest plane, and floor does not apply.
        r = runCli({"metrics", sample_, "--frames", "0", "--no-gt", "--metric", "reference", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray()[0].toObject()["raw"].toObject()
                     ["definition"].toString(), QString("reference"));
        QCOMPARE(runCli({"metrics", sample_, "--metric", "reference", "--region", "floor"}).code, 2);
        // The floor region of a reviewed frame comes from its own parameters in the review
        // project, unless ground-truth options are given.
        {
            const QString rec = dir_.filePath("metrics-review.bin");
            QCOMPARE(runCli({"synth", "--out", rec, "--frames", "1", "--width", "160", "--height", "120", "--seed", "8",
                             "--quiet"}).code, 0);
            GroundTruthParams own = groundTruthPreset("paper");
            own.looseThresholdM = 0.12;
            own.tightThresholdM = 0.03;
            ReviewProject::openOrCreate(rec.toStdString(), 1).setParams({0}, own);
            auto inliersOf = [&](const QStringList& extra, QString* source) {
                QStringList args{"metrics", rec, "--json"};
                args << extra;
                const Run m = runCli(args);
                if (m.code != 0)
                    qWarning("%s", qPrintable(m.err));
                const QJsonObject j = QJsonDocument::fromJson(m.out.toUtf8()).object();
                *source = j["gt_params_source"].toString();
                return j["frames"].toArray()[0].toObject()["raw"].toObject()["inliers"].toDouble();
            };
            QString fromProject, fromOptions, fromDefaults;
            const double a = inliersOf({}, &fromProject);
            const double b = inliersOf({"--loose-threshold", "0.12", "--tight-threshold", "0.03"}, &fromOptions);
            const double c = inliersOf({"--preset", "paper"}, &fromDefaults);
            qInfo("floor region: %g pixels with the project's parameters, %g with the same as options, %g with the "
                  "preset's", a, b, c);
            QCOMPARE(fromProject, QString("review project"));
            QCOMPARE(fromOptions, QString("options"));
            QCOMPARE(a, b);
            QVERIFY(a > 1000 && a != c);
        }
        QCOMPARE(runCli({"metrics", sample_, "--region", "wall"}).code, 2);
        const QJsonObject h = o["histograms"].toObject()["raw"].toObject();
        QCOMPARE(h["counts"].toArray().size(), 5);
        QCOMPARE(h["n"].toInt(), 2);
        r = runCli({"metrics", sample_, "--frames", "2", "--csv", "--no-gt"});
        QCOMPARE(r.code, 0);
        QVERIFY(r.out.startsWith("frame,raw_cg"));
        QCOMPARE(r.out.trimmed().split('\n').size(), 2);
        // A PCD holding one plane only (unorganized, any size).
        PointCloud plane;
        plane.width = 3001;
        plane.height = 1;
        for (int i = 0; i < 3001; ++i)
            plane.points.emplace_back(0.001f * (i % 61), 0.2f + 0.0001f * (i / 61), 1.5f + 0.0003f * (i / 61));
        writePcd(dir_.filePath("plane.pcd").toStdString(), plane);
        // No floor in it: the floor region is refused with the way out, the largest plane works.
        r = runCli({"metrics", dir_.filePath("plane.pcd"), "--no-gt", "--json"});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("--region largest-plane"), qPrintable(r.err));
        r = runCli({"metrics", dir_.filePath("plane.pcd"), "--no-gt", "--region", "largest-plane", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const double cg = QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray()[0].toObject()["curvature_gradient"].toDouble(-1);
        QVERIFY(cg >= 0 && cg <= 1);
        QCOMPARE(runCli({"metrics", sample_, "--json", "--csv"}).code, 2);
        QCOMPARE(runCli({"metrics", sample_, "--bins", "0"}).code, 2);
    }

    void reviewCommand()
    {
        // A recording of its own: the review project is created beside it.
        const QString rec = dir_.filePath("review.bin");
        QCOMPARE(runCli({"synth", "--out", rec, "--frames", "4", "--width", "160", "--height", "120",
                         "--quiet"}).code, 0);
        Run r = runCli({"review", rec});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.out.contains("4 frames, 4 pending"), qPrintable(r.out));
        QVERIFY(QFileInfo::exists(rec + ".tofmpi.json"));
        r = runCli({"review", rec, "--frames", "1-2", "--set", "rejected", "--note", "box reflection"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = runCli({"review", rec, "--frames", "3", "--set", "accepted"});
        QCOMPARE(r.code, 0);
        r = runCli({"review", rec, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(o["counts"].toObject()["rejected"].toInt(), 2);
        QCOMPARE(o["counts"].toObject()["accepted"].toInt(), 1);
        const QJsonArray frames = o["frames"].toArray();
        QCOMPARE(frames.size(), 4);
        QCOMPARE(frames[1].toObject()["status"].toString(), QStringLiteral("rejected"));
        QCOMPARE(frames[1].toObject()["note"].toString(), QStringLiteral("box reflection"));
        QCOMPARE(frames[0].toObject()["status"].toString(), QStringLiteral("pending"));
        r = runCli({"review", rec, "--history"});
        QCOMPARE(r.code, 0);
        QCOMPARE(r.out.count(QLatin1Char('\n')), 3); // one line per decision
        QVERIFY(r.out.contains("reject") && r.out.contains("accept"));
        // Bad input: exit code 2 and the reason; the project is unchanged.
        const QByteArray before = test::readBytes((rec + ".tofmpi.json").toStdString());
        r = runCli({"review", rec, "--set", "accepted"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--frames"));
        r = runCli({"review", rec, "--frames", "0", "--set", "maybe"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("maybe"));
        r = runCli({"review", rec, "--frames", "7", "--set", "accepted"});
        QCOMPARE(r.code, 2);
        QCOMPARE(test::readBytes((rec + ".tofmpi.json").toStdString()), before);
        // A corrupt project is reported (naming it) and left as it is.
        const QString bad = dir_.filePath("bad.tofmpi.json");
        test::writeBytes(bad.toStdString(), "{ not json");
        r = runCli({"review", rec, "--project", bad, "--frames", "0", "--set", "accepted"});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("bad.tofmpi.json"), qPrintable(r.err));
        QCOMPARE(test::readBytes(bad.toStdString()), QByteArray("{ not json"));
        // A second reviewer's project of the same recording, merged with the first.
        const QString second = dir_.filePath("review-second.tofmpi.json");
        QCOMPARE(runCli({"review", rec, "--project", second, "--frames", "1", "--set", "accepted"}).code, 0);
        QCOMPARE(runCli({"review", rec, "--project", second, "--frames", "0", "--set", "flagged"}).code, 0);
        const QString merged = dir_.filePath("review-merged.tofmpi.json");
        r = runCli({"review", "--merge", rec + ".tofmpi.json", second, "--out", merged, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject m = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(m["conflicts"].toInt(), 1);   // frame 1: rejected vs accepted
        QCOMPARE(m["only_second"].toInt(), 1); // frame 0
        QCOMPARE(m["only_first"].toInt(), 2);  // frames 2, 3
        QCOMPARE(m["conflict_frames"].toArray().at(0).toInt(), 1);
        r = runCli({"review", rec, "--project", merged, "--json"});
        QCOMPARE(r.code, 0);
        const QJsonObject mc = QJsonDocument::fromJson(r.out.toUtf8()).object()["counts"].toObject();
        QCOMPARE(mc["flagged"].toInt(), 2);
        QCOMPARE(mc["rejected"].toInt(), 1);
        QCOMPARE(mc["accepted"].toInt(), 1);
        const QByteArray mergedBytes = test::readBytes(merged.toStdString());
        r = runCli({"review", "--merge", rec + ".tofmpi.json", second, "--out", merged});
        QVERIFY(r.code != 0 && r.err.contains("exists"));
        QCOMPARE(test::readBytes(merged.toStdString()), mergedBytes);
        QCOMPARE(runCli({"review", "--merge", rec + ".tofmpi.json", second}).code, 2); // no --out
    }

    void reviewScanAndRule()
    {
        // Headless triage: the quality of every frame kept in the project, a rule listing the
        // frames it matches, and --set with --where deciding the matching pending ones at once.
        const QString rec = dir_.filePath("triage.bin");
        QCOMPARE(runCli({"synth", "--out", rec, "--frames", "6", "--width", "160", "--height", "120", "--seed", "515",
                         "--quiet"}).code, 0);
        QCOMPARE(runCli({"review", rec, "--frames", "0", "--set", "rejected"}).code, 0);
        Run r = runCli({"review", rec, "--scan", "--jobs", "2"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("scanned 6 frames"), qPrintable(r.err));
        r = runCli({"review", rec, "--scan"});
        QVERIFY2(r.err.contains("scanned 0 frames") && r.err.contains("6 were up to date"), qPrintable(r.err));
        r = runCli({"review", rec, "--json"});
        const QJsonArray frames = QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray();
        QCOMPARE(frames.size(), 6);
        std::vector<double> raw;
        for (const auto& f : frames) {
            const QJsonObject s = f.toObject()["summary"].toObject();
            QVERIFY(s["valid"].toBool() && !s["params_hash"].toString().isEmpty());
            raw.push_back(s["floor_rms_before_mm"].toDouble());
        }
        std::vector<double> sorted = raw;
        std::sort(sorted.begin(), sorted.end());
        const QString rule = QStringLiteral("floor_rms_before_mm > %1 && warnings <= 9").arg(sorted[2], 0, 'f', 6);
        int matching = 0, pendingMatching = 0;
        for (std::size_t i = 0; i < raw.size(); ++i)
            if (raw[i] > QString::number(sorted[2], 'f', 6).toDouble()) {
                ++matching;
                pendingMatching += i == 0 ? 0 : 1;
            }
        QVERIFY(matching >= 2 && matching <= 4);
        r = runCli({"review", rec, "--where", rule, "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray().size(), matching);
        r = runCli({"review", rec, "--where", rule, "--set", "flagged"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        r = runCli({"review", rec, "--json"});
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["counts"].toObject()["flagged"].toInt(), pendingMatching);
        r = runCli({"review", rec, "--history", "--json"});
        const QJsonObject last = QJsonDocument::fromJson(r.out.toUtf8()).array().last().toObject();
        QCOMPARE(last["action"].toString(), QStringLiteral("rule:flag"));
        QCOMPARE(last["frames"].toArray().size(), pendingMatching);
        QVERIFY(last["note"].toString().contains(rule));
        // Bad rules and options: exit 2, the project unchanged.
        const QByteArray before = test::readBytes((rec + ".tofmpi.json").toStdString());
        r = runCli({"review", rec, "--where", "floor_rms >= 2", "--set", "accepted"});
        QVERIFY2(r.code == 2 && r.err.contains("floor_rms"), qPrintable(r.err));
        QCOMPARE(runCli({"review", rec, "--where", rule, "--set", "accepted", "--note", "x"}).code, 2);
        QCOMPARE(runCli({"review", rec, "--scan", "--jobs", "0"}).code, 2);
        QCOMPARE(test::readBytes((rec + ".tofmpi.json").toStdString()), before);
        // A recording changed since the project was made: --scan refuses, naming the project.
        QByteArray bytes = test::readBytes(rec.toStdString());
        bytes[bytes.size() / 2] = char(bytes[bytes.size() / 2] ^ 0x5a);
        test::writeBytes(rec.toStdString(), bytes);
        r = runCli({"review", rec, "--rescan"});
        QVERIFY2(r.code == 3 && r.err.contains("triage.bin.tofmpi.json") && r.err.contains("--scan"), qPrintable(r.err));
        QCOMPARE(test::readBytes((rec + ".tofmpi.json").toStdString()), before);
    }

    void trainAndPredict()
    {
        // A tiny run: 6 synthetic 64x64 frames (4 train, 2 validation), 2 epochs.
        const QString model = dir_.filePath("tiny.model");
        Run r = runCli({"train", "--synthetic", "6", "--size", "64x64", "--epochs", "2", "--checkpoint-every", "1",
                        "--out", model, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY(QFileInfo::exists(model) && QFileInfo::exists(model + ".ckpt") && QFileInfo::exists(model + ".epoch1.ckpt"));
        const QString log = QString::fromUtf8(test::readBytes((model + ".log.csv").toStdString()));
        QVERIFY2(log.startsWith("epoch,train_loss,validation_loss,lr,seconds\n1,") && log.contains("\n2,"), qPrintable(log));
        // Resume from epoch 1 to 3.
        r = runCli({"train", "--synthetic", "6", "--size", "64x64", "--epochs", "3", "--resume", model + ".epoch1.ckpt",
                    "--out", model, "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QString resumedLog = QString::fromUtf8(test::readBytes((model + ".log.csv").toStdString()));
        QVERIFY2(resumedLog.contains("\n1,") && resumedLog.contains("\n2,") && resumedLog.contains("\n3,") &&
                     resumedLog.count('\n') == 4,
                 qPrintable(resumedLog)); // epoch 1 from the checkpoint, 2 and 3 trained again
        // Predict: corrected 16-bit PNGs, timing and curvature gradient in JSON.
        const QString rec = dir_.filePath("small.bin");
        QCOMPARE(runCli({"synth", "--out", rec, "--frames", "2", "--width", "64", "--height", "64", "--quiet"}).code, 0);
        r = runCli({"predict", rec, "--model", model, "--out", dir_.filePath("pred"), "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonArray frames = QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray();
        QCOMPARE(frames.size(), 2);
        QVERIFY(frames[0].toObject()["ms"].toDouble() > 0);
        QVERIFY(frames[0].toObject().contains("corrected_curvature_gradient"));
        const cv::Mat png = cv::imread(dir_.filePath("pred/frame_000001_corrected.png").toStdString(), cv::IMREAD_UNCHANGED);
        QCOMPARE(png.type(), CV_16UC1);
        QCOMPARE(png.cols, 64);
        // --region floor: the three gradients on the ground truth's floor, one pixel set.
        r = runCli({"predict", rec, "--model", model, "--frames", "0", "--out", dir_.filePath("pfloor"), "--json",
                    "--region", "floor"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject floorReport = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(floorReport["region"].toString(), QString("floor"));
        const QJsonObject f0 = floorReport["frames"].toArray()[0].toObject();
        QVERIFY2(f0["cg_pixels"].toDouble() > 500 && f0.contains("ground_truth_curvature_gradient") &&
                     f0["ground_truth"].toObject()["axis"].toObject()["floor_height_m"].toDouble() > 0.3,
                 qPrintable(QJsonDocument(f0).toJson()));
        for (const char* key : {"raw_curvature_gradient", "ground_truth_curvature_gradient", "corrected_curvature_gradient"})
            QVERIFY2(f0[key].toDouble() > 0 && f0[key].toDouble() < 1, key);
        // The raw floor's distance from its ground truth is the multipath and noise the engine took
        // out; the correction's shift and distance are finite numbers beside it.
        QVERIFY(f0["floor_raw_vs_ground_truth_rms_mm"].toDouble() > 0.5);
        QVERIFY(std::isfinite(f0["floor_correction_mean_mm"].toDouble()) &&
                f0["floor_corrected_vs_ground_truth_rms_mm"].toDouble() > 0);
        QCOMPARE(floorReport["ground_truth_params"].toObject()["loose_threshold_m"].toDouble(), 0.017); // the paper preset
        r = runCli({"predict", rec, "--model", model, "--out", dir_.filePath("pfloor2"), "--loose-angle", "10"});
        QVERIFY2(r.code == 2 && r.err.contains("--region floor"), qPrintable(r.err));
        r = runCli({"predict", rec, "--model", model, "--out", dir_.filePath("pfloor2"), "--region", "floor"});
        QVERIFY2(r.code == 2 && r.err.contains("--json"), qPrintable(r.err));
        // A frame without a floor along the axis given: its correction is written, the frame
        // counts as failed (exit 5) and says why.
        r = runCli({"predict", rec, "--model", model, "--frames", "0", "--out", dir_.filePath("pfloor3"), "--json",
                    "--region", "floor", "--axis-pitch", "80", "--loose-angle", "2", "--tight-angle", "2"});
        QCOMPARE(r.code, 5);
        const QJsonObject noFloor = QJsonDocument::fromJson(r.out.toUtf8()).object()["frames"].toArray()[0].toObject();
        QVERIFY2(noFloor["floor_error"].toString().contains("no floor") && !noFloor.contains("cg_pixels"),
                 qPrintable(QJsonDocument(noFloor).toJson()));
        QVERIFY(QFileInfo::exists(dir_.filePath("pfloor3/frame_000000_corrected.png")));
        // The device: the CPU on request; CUDA only where this libtorch and machine have it.
        r = runCli({"predict", rec, "--model", model, "--frames", "0", "--out", dir_.filePath("pcpu"), "--device", "cpu", "--json"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QCOMPARE(QJsonDocument::fromJson(r.out.toUtf8()).object()["device"].toString(), QString("cpu"));
        r = runCli({"predict", rec, "--model", model, "--frames", "0", "--out", dir_.filePath("pcuda"), "--device", "cuda", "--json"});
        if (r.code == 0)
            QVERIFY(QJsonDocument::fromJson(r.out.toUtf8()).object()["device"].toString().startsWith("cuda"));
        else
            QVERIFY2(r.code == 2 && r.err.contains("no CUDA"), qPrintable(r.err));
        r = runCli({"predict", rec, "--model", model, "--out", dir_.filePath("ptpu"), "--device", "tpu"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("auto, cpu or cuda"));
        // --precision bf16 needs a residual-head model (this is the reference head's), and
        // there is no fp16; nothing is written.
        r = runCli({"predict", rec, "--model", model, "--out", dir_.filePath("pbf16"), "--precision", "bf16"});
        QVERIFY2(r.code == 2 && r.err.contains("residual-head"), qPrintable(r.err));
        r = runCli({"predict", rec, "--model", model, "--out", dir_.filePath("pbf16"), "--precision", "fp16"});
        QVERIFY2(r.code == 2 && r.err.contains("fp32 or bf16"), qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(dir_.filePath("pbf16")));
        // Eval on held-out synthetic frames: the report, the per-frame CSV and the histograms.
        const QString evalDir = dir_.filePath("eval");
        r = runCli({"eval", "--model", model, "--synthetic", "3", "--size", "64x64", "--seed", "9", "--out", evalDir,
                    "--json", "--quiet"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        const QJsonObject report = QJsonDocument::fromJson(r.out.toUtf8()).object();
        QCOMPARE(report["frames_total"].toInt(), 3);
        QVERIFY(report["mean_raw_rms_mm"].toDouble() > 0 && report["mean_corrected_rms_mm"].toDouble() > 0);
        QCOMPARE(report["overlaps_training"].toBool(), false);
        QCOMPARE(report["raw_curvature_gradient"].toObject()["n"].toInt() +
                     report["corrected_curvature_gradient"].toObject()["n"].toInt() > 0, true);
        // The three curvature gradients on one pixel set, the engine's floor.
        QCOMPARE(report["curvature_metric"].toObject()["region"].toString(), QString("floor"));
        for (const auto& f : report["frames"].toArray())
            QVERIFY2(f.toObject()["cg_pixels"].toDouble() > 100 || f.toObject().contains("cg_error"),
                     qPrintable(QJsonDocument(f.toObject()).toJson()));
        for (const char* f : {"eval.csv", "eval.json", "cg_histogram.csv", "cg_histogram.svg", "cg_histogram.png"})
            QVERIFY2(QFileInfo(evalDir + "/" + f).size() > 0, f);
        QCOMPARE(QString::fromUtf8(test::readBytes((evalDir + "/eval.csv").toStdString())).count('\n'), 4);
        // The training frames themselves are flagged; a checkpoint evaluates like a model.
        r = runCli({"eval", "--model", model + ".epoch1.ckpt", "--synthetic", "2", "--size", "64x64", "--seed", "1"});
        QVERIFY2(r.code == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("training frames") && r.out.contains("checkpoint, epoch 1"), qPrintable(r.err + r.out));
        // Two models on the same frames: both reports and their paired comparison.
        const QString cmpDir = dir_.filePath("eval-cmp");
        r = runCli({"eval", "--model", model, "--model", model + ".epoch1.ckpt", "--synthetic", "2", "--size", "64x64",
                    "--seed", "9", "--out", cmpDir, "--quiet"});
        QVERIFY2(r.code == 0 && r.out.contains(" vs ") && r.out.contains("bootstrap 95% interval"), qPrintable(r.out + r.err));
        const QJsonObject both = QJsonDocument::fromJson(test::readBytes((cmpDir + "/eval.json").toStdString())).object();
        QCOMPARE(both["models"].toArray().size(), 2);
        QCOMPARE(both["models"].toArray()[1].toObject()["model_file"].toString(), model + ".epoch1.ckpt");
        const QJsonObject pair = both["comparisons"].toArray()[0].toObject();
        QCOMPARE(pair["frames"].toInt(), 2);
        QCOMPARE(pair["wins_a"].toInt() + pair["wins_b"].toInt() + pair["ties"].toInt(), 2);
        QVERIFY(pair["ci95_low_mm"].toDouble() <= pair["mean_difference_mm"].toDouble() &&
                pair["mean_difference_mm"].toDouble() <= pair["ci95_high_mm"].toDouble());
        const double a0 = both["models"].toArray()[0].toObject()["mean_corrected_rms_mm"].toDouble();
        QVERIFY(std::abs(pair["mean_corrected_rms_a_mm"].toDouble() - a0) < 1e-9);
        const QString cmpCsv = QString::fromUtf8(test::readBytes((cmpDir + "/eval.csv").toStdString()));
        QVERIFY(cmpCsv.startsWith("model,index,") && cmpCsv.count('\n') == 5);
        QCOMPARE(QString::fromUtf8(test::readBytes((cmpDir + "/comparison.csv").toStdString())).count('\n'), 2);
        r = runCli({"eval", "--model", model, "--dataset", dir_.filePath("no-dataset")});
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains("no-dataset"));
        r = runCli({"eval", "--model", model});
        QCOMPARE(r.code, 2);
        // Bad input.
        r = runCli({"predict", rec, "--model", rec, "--out", dir_.filePath("p2")});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("small.bin") && r.err.contains("neither a tofmpi model file") && r.err.contains("TorchScript"), qPrintable(r.err));
        r = runCli({"train", "--synthetic", "6", "--epochs", "2", "--resume", model + ".epoch1.ckpt",
                    "--backbone", "resnet34", "--out", dir_.filePath("x.model"), "--quiet"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("resnet18"));
        r = runCli({"train", "--synthetic", "6", "--backbone", "resnet20", "--out", dir_.filePath("x.model")});
        QCOMPARE(r.code, 2);
        r = runCli({"train", "--synthetic", "6", "--lr", "nan", "--out", dir_.filePath("x.model")});
        QCOMPARE(r.code, 2);
    }

    void trainOptionErrors()
    {
        // The upsampling is the residual head's, and one of two; a loss is one of five. (Apart
        // from trainAndPredict, whose training runs take most of QtTest's 300 s per function.)
        Run r = runCli({"train", "--synthetic", "6", "--upsampling", "depth-guided", "--out", dir_.filePath("x.model")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("--head residual"), qPrintable(r.err));
        r = runCli({"train", "--synthetic", "6", "--head", "residual", "--upsampling", "nearest", "--out",
                    dir_.filePath("x.model")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("depth-guided"), qPrintable(r.err));
        r = runCli({"train", "--synthetic", "6", "--loss", "l2", "--out", dir_.filePath("x.model")});
        QCOMPARE(r.code, 2);
        QVERIFY2(r.err.contains("pixel-relative"), qPrintable(r.err));
    }

    void installedPrograms()
    {
        // `cmake --install` into a scratch prefix: tofmpi finds tofmpi-model beside itself, and
        // the PyTorch tools script is installed as tofmpi-fpn.
        const QString prefix = dir_.filePath("inst");
        QProcess install;
        install.start(TOFMPI_CMAKE, {"--install", TOFMPI_BUILD_DIR, "--prefix", prefix});
        QVERIFY(install.waitForFinished(120000));
        QVERIFY2(install.exitCode() == 0, install.readAllStandardError().constData());
        QProcess p;
        p.start(prefix + "/bin/tofmpi", {"--version"});
        QVERIFY(p.waitForFinished(30000));
        QCOMPARE(p.exitCode(), 0);
        QVERIFY(p.readAllStandardOutput().startsWith("tofmpi "));
        if (QFileInfo::exists(QString(TOFMPI_BUILD_DIR) + "/app/tofmpi-model")) {
            p.start(prefix + "/bin/tofmpi", {"eval", "--help"});
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitCode(), 0);
            QVERIFY(p.readAllStandardOutput().contains("--synthetic"));
        }
        QVERIFY(QFileInfo(prefix + "/bin/tofmpi-fpn").isExecutable());
    }

    void exitCodesAndMessages()
    {
        Run r = runCli({"info", dir_.filePath("nothing.bin")});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("nothing.bin") && r.err.contains("no such file"), qPrintable(r.err));
        r = runCli({"info", sample_, "--bogus"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("--bogus"));
        r = runCli({"info", sample_, "--intrinsics", "1,2,nan,4"});
        QCOMPARE(r.code, 2);
        r = runCli({"info", sample_, "--intrinsics", "0,2,3,4"});
        QCOMPARE(r.code, 2);
        r = runCli({"info", sample_, "--camera-preset", "nope"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("adsd3500-512"));
        r = runCli({"export", sample_, "--frames", "2-9", "--to", dir_.filePath("x")});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("past the last frame"));
        r = runCli({"export", sample_, "--to", dir_.filePath("y"), "--as", "jpeg"});
        QCOMPARE(r.code, 2);
        test::writeBytes(dir_.filePath("file").toStdString(), "x");
        r = runCli({"export", sample_, "--to", dir_.filePath("file") + "/sub"});
        QCOMPARE(r.code, 4);
        QVERIFY2(r.err.contains("file"), qPrintable(r.err));
        r = runCli({"synth", "--out", dir_.filePath("s.bin"), "--pitch", "120"});
        QCOMPARE(r.code, 2);
        QVERIFY(r.err.contains("pitch"));
        r = runCli({"synth", "--out", dir_.filePath("missing/dir/s.bin"), "--frames", "1", "--quiet"});
        QCOMPARE(r.code, 4);
        QVERIFY(!QFileInfo::exists(dir_.filePath("missing")));
        test::writeBytes(dir_.filePath("garbage.bin").toStdString(), QByteArray(5000, '\x7f'));
        r = runCli({"info", dir_.filePath("garbage.bin")});
        QCOMPARE(r.code, 3);
        QVERIFY(r.err.contains("garbage.bin"));
        r = runCli({"info", dir_.filePath("garbage.bin"), "--format", "adi-bin"});
        QCOMPARE(r.code, 3);
        QVERIFY2(r.err.contains("frame 0 at byte offset 0"), qPrintable(r.err));
    }
};

QTEST_GUILESS_MAIN(TestCli)
#include "test_cli.moc"
