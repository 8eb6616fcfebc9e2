// Writes the seed corpora of the fuzz targets: small valid files of every format, made with the
// tool's own writers (as the test fixtures are), plus the first 64 KB of the shared ADI
// recordings when ../shared is there.
//   make_fuzz_seeds OUTDIR [SHARED_DIR]    ->  OUTDIR/<target>/<seed files>

#include "batch/manifest.h"
#include "geometry/sidecar.h"
#include "groundtruth/params.h"
#include "io/adi_bin_writer.h"
#include "io/cloud_files.h"
#include "io/pcd.h"
#include "io/recording.h"
#include "review/project.h"
#include "synth/synth.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <cstring>

using namespace tofmpi;

namespace {
QString out;

void put(const QString& target, const QString& name, const QByteArray& bytes)
{
    QDir().mkpath(out + "/" + target);
    QFile f(out + "/" + target + "/" + name);
    if (!f.open(QIODevice::WriteOnly) || f.write(bytes) != bytes.size()) {
        std::fprintf(stderr, "make_fuzz_seeds: cannot write %s\n", qPrintable(f.fileName()));
        std::exit(1);
    }
}

QByteArray fileBytes(const QString& path, qint64 max = 1 << 30)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.read(max) : QByteArray();
}

template <typename T>
void append(QByteArray& b, T v)
{
    b.append(reinterpret_cast<const char*>(&v), sizeof v);
}
} // namespace

int main(int argc, char** argv)
{
    if (argc < 2) {
        std::fprintf(stderr, "usage: make_fuzz_seeds OUTDIR [SHARED_DIR]\n");
        return 2;
    }
    out = QString::fromLocal8Bit(argv[1]);
    const QString tmp = out + "/.work";
    QDir().mkpath(tmp);

    // A tiny synthetic scene.
    SynthParams sp;
    sp.width = 32;
    sp.height = 24;
    sp.frames = 2;
    const SynthFrame f0 = renderSynthFrame(sp, 0);

    // adi_bin and detect: a 2-frame ToF SDK file (depth + AB, with its camera sidecar), and one
    // with confidence and XYZ planes.
    synthesizeRecording((tmp + "/a.bin").toStdString(), sp);
    put("adi_bin", "two_frames.bin", fileBytes(tmp + "/a.bin"));
    put("detect", "adi_bin.bin", fileBytes(tmp + "/a.bin"));
    {
        cv::Mat conf(sp.height, sp.width, CV_32FC1, cv::Scalar(0.5)), xyz(sp.height, sp.width, CV_16SC3, cv::Scalar(1, 2, 3));
        AdiBinWriter w2((tmp + "/b.bin").toStdString());
        w2.writeFrame({}, f0.depth, {}, conf, xyz);
        w2.finish();
        put("adi_bin", "conf_xyz.bin", fileBytes(tmp + "/b.bin"));
    }
    // aditof: first byte = variant (0 A0, 1 A0', 2 A1a, 3 A1b), then the file.
    {
        for (int v = 0; v < 2; ++v) {
            QByteArray b(1, char(v));
            append<std::uint32_t>(b, v == 0 ? 960 : 480);
            append<std::uint32_t>(b, 640);
            append<std::uint32_t>(b, 30);
            b.append(QByteArray(4096, '\x11'));
            put("aditof", QString("a0_%1.bin").arg(v), b);
            put("detect", QString("aditof_a0_%1.bin").arg(v), b.mid(1));
        }
        for (int v = 2; v < 4; ++v) {
            QByteArray b(1, char(v));
            append<std::uint8_t>(b, 1);
            append<std::uint32_t>(b, 16); // height
            append<std::uint32_t>(b, 16); // width
            if (v == 3) {
                append<std::uint32_t>(b, 0);
                append<std::uint32_t>(b, 0);
                append<std::uint8_t>(b, 0);
            }
            append<std::uint32_t>(b, 30);
            append<float>(b, 1.0f);
            append<float>(b, 0.0f);
            for (std::int32_t x : {12, 300, 3000})
                append<std::int32_t>(b, x);
            for (float x : {0.0056f, 0.0056f, 20.f, 20.f, 8.f, 8.f, -0.1f, 0.01f, 0.001f, 0.002f, 0.003f})
                append<float>(b, x);
            b.append(QByteArray(16 * 16 * 2 * (v == 3 ? 2 : 1) * 2, '\x22'));
            put("aditof", QString("a1_%1.bin").arg(v), b);
            put("detect", QString("aditof_a1_%1.bin").arg(v), b.mid(1));
        }
    }
    // raw: two size/type bytes, then planes.
    {
        QByteArray b;
        append<std::uint8_t>(b, 31); // width 32, depth
        append<std::uint8_t>(b, 23); // height 24
        b.append(reinterpret_cast<const char*>(f0.depth.data), qsizetype(f0.depth.total() * 2));
        put("raw", "depth_32x24.bin", b);
        b[0] = char(31 | 0xc0); // xyz
        put("raw", "xyz_32x24.bin", b);
    }
    // png: a 16-bit depth PNG; pcd: binary and ASCII.
    {
        put("png", "depth.png", encodePng16(f0.depth, "depth.png"));
        put("detect", "depth.png", encodePng16(f0.depth, "depth.png"));
        writePcd((tmp + "/c.pcd").toStdString(), frameCloud(openRecording((tmp + "/a.bin").toStdString())->readFrame(0)));
        put("pcd", "organized_binary.pcd", fileBytes(tmp + "/c.pcd"));
        put("detect", "cloud.pcd", fileBytes(tmp + "/c.pcd"));
        put("pcd", "ascii.pcd",
            "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
            "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n0.1 0.2 1.5\n-0.3 0.1 2.0\n");
    }
    // project: a project with decisions, own parameters and history.
    {
        const std::string rec = (tmp + "/a.bin").toStdString();
        ReviewProject p = ReviewProject::openOrCreate(rec, 2, groundTruthPreset("paper"), (tmp + "/a.bin.tofmpi.json").toStdString());
        p.setDecision(0, FrameStatus::Accepted, "good floor");
        p.setParams({1}, groundTruthPreset("reference"));
        p.setDecision(1, FrameStatus::Flagged, "edge");
        put("project", "project.tofmpi.json", fileBytes(tmp + "/a.bin.tofmpi.json"));
    }
    // model_metadata: first byte 0 = model file, 1 = checkpoint.
    put("model_metadata", "model.json",
        QByteArray(1, '\0') + R"({"format":"tofmpi-fpn","version":1,"architecture":"fpn-resnet","backbone":18,)"
                              R"("normalization":"input-max","training":{"epochs":2},"tool_version":"0.1.0"})");
    put("model_metadata", "checkpoint.json",
        QByteArray(1, '\1') + R"({"format":"tofmpi-checkpoint","backbone":34,"epochs_done":4,"dataset":{"frames":9},)"
                              R"("history":[[1,0.5,0.4,0.0001,3.2]]})");
    // params: first byte = parser (0 params JSON, 1 camera JSON, 2 accept rule, 3 shard, 4 frames, 5 split).
    put("params", "paper.json", QByteArray(1, '\0') + QJsonDocument(paramsToJson(groundTruthPreset("paper"))).toJson());
    put("params", "reference.json", QByteArray(1, '\0') + QJsonDocument(paramsToJson(groundTruthPreset("reference"))).toJson());
    put("params", "camera.json", QByteArray(1, '\1') + fileBytes(tmp + "/a.bin.camera.json"));
    put("params", "rule.txt", QByteArray(1, '\2') + "inlier_fraction >= 0.1 && fill_rate >= 0.95 && normals_angle_deg <= 5");
    put("params", "shard.txt", QByteArray(1, '\3') + "3/8");
    put("params", "frames.txt", QByteArray(1, '\4') + "2-17");
    put("params", "split.txt", QByteArray(1, '\5') + "2:1");
    // manifest: first byte 0 = manifest, 1 = journal.
    {
        QJsonObject identity{{"command", "export-dataset"}};
        std::map<int, QJsonObject> entries;
        entries[0] = QJsonObject{{"id", 0}, {"status", "ok"}, {"split", "train"}, {"name", "00000"}};
        entries[1] = QJsonObject{{"id", 1}, {"status", "failed"}, {"error", "a.bin: frame 1: truncated"}};
        const QJsonObject m = makeManifest("export-dataset", identity, Shard{}, entries, {"id", "name", "split"});
        put("manifest", "manifest.json", QByteArray(1, '\0') + QJsonDocument(m).toJson());
        put("manifest", "journal", QByteArray(1, '\1') + R"({"identity":{"command":"export-dataset"}})" "\n"
                                                         R"({"id":0,"status":"ok","name":"00000"})" "\n"
                                                         R"({"id":1,"status":"fai)");
    }
    // The shared ADI recordings, cut to their first 64 KB.
    if (argc > 2) {
        const QDir adi(QString::fromLocal8Bit(argv[2]) + "/data/adi");
        for (const QString& name : adi.entryList(QDir::Files)) {
            const QByteArray head = fileBytes(adi.filePath(name), 65536);
            put("adi_bin", "shared_" + name, head);
            put("detect", "shared_" + name, head);
        }
    }
    QDir(tmp).removeRecursively();
    std::printf("seed corpora written to %s\n", qPrintable(out));
    return 0;
}
