// The tofmpi CLI as a user runs it: help, version, info (text and JSON), synth, export in every
// format, and the documented exit codes with clear messages for bad input.

#include "io/cloud_files.h"
#include "io/recording.h"
#include "support/test_support.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <opencv2/imgcodecs.hpp>

using namespace tofmpi;

namespace {

struct Run {
    int code = -1;
    QString out, err;
};

Run runCli(const QStringList& args)
{
    QProcess p;
    p.start(TOFMPI_CLI, args);
    if (!p.waitForFinished(120000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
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
        for (const char* cmd : {"info", "export", "synth"}) {
            r = runCli({cmd, "--help"});
            QCOMPARE(r.code, 0);
            QVERIFY2(r.out.contains("Usage: tofmpi " + QString(cmd)), qPrintable(r.out));
            QVERIFY(r.out.contains("Exit codes"));
            QCOMPARE(runCli({cmd, "--version"}).code, 0);
        }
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
