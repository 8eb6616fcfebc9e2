// Writes the seed corpora of the fuzz targets: small valid files of every format, made with the
// tool's own writers (as the test fixtures are), plus the first 64 KB of the shared ADI
// recordings when ../shared is there.
//   make_fuzz_seeds OUTDIR [SHARED_DIR]    ->  OUTDIR/<target>/<seed files>

#include "batch/manifest.h"
#include "geometry/sidecar.h"
#include "groundtruth/params.h"
#include "io/adi_bin_writer.h"
#include "io/adcam.h"
#include "io/cloud_files.h"
#include "io/interleaved.h"
#include "io/pcd.h"
#include "io/recording.h"
#include "io/fsf.h"
#include "io/ros_bin.h"
#include "io/mcap.h"
#include "io/ros_messages.h"
#include "support/ros1_bag_writer.h"
#include "support/ros2_db3_writer.h"
#include "review/project.h"
#include "synth/synth.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/core.hpp>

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
    // aditof: first byte = variant (0 A0, 1 A0', 2 A1a, 3 A1b, 4 the ToF viewer's .raw), then the file.
    {
        {
            QByteArray b(1, char(4));
            append<std::uint32_t>(b, 24); // height
            append<std::uint32_t>(b, 32); // width
            append<std::uint32_t>(b, 2);  // requested frames
            b.append(QByteArray(2 * 2 * 32 * 24 * 2, '\x13'));
            put("aditof", "viewer_raw.raw", b);
            put("detect", "viewer_raw.raw", b.mid(1));
        }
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
    // interleaved: three bytes (width, height, packing and AB shift), then 2 frames of each
    // packing, written by the tool's writer.
    {
        const auto& packings = interleavedPackings();
        for (std::size_t k = 0; k < packings.size(); ++k) {
            InterleavedFrame fr;
            f0.depth.convertTo(fr.depth, CV_16U);
            fr.confidence = cv::Mat(sp.height, sp.width, CV_8UC1, cv::Scalar(7));
            fr.ab = fr.depth.clone();
            writeInterleavedDump((tmp + "/i.raw").toStdString(), {fr, fr}, packings[k], 3);
            QByteArray b;
            append<std::uint8_t>(b, std::uint8_t(sp.width - 1));
            append<std::uint8_t>(b, std::uint8_t(sp.height - 1));
            append<std::uint8_t>(b, std::uint8_t(k | (3 << 3)));
            put("interleaved", QString("packing_%1.raw").arg(k), b + fileBytes(tmp + "/i.raw"));
        }
    }
    // adcam: every header variant (rotated, metadata in AB, u16 confidence, a never-stopped one).
    {
        int n = 0;
        for (std::uint32_t size : {kAdcamHeaderH1, kAdcamHeaderH2, kAdcamHeaderH3}) {
            AdcamHeader h;
            h.size = size;
            h.width = std::uint32_t(sp.width);
            h.height = std::uint32_t(sp.height);
            h.frameContent = {"depth", "ab", "conf", "metadata"};
            h.metadataInAb = size != kAdcamHeaderH1;
            h.rotationEnabled = size == kAdcamHeaderH3;
            h.dealias.intrinsics = {40.f, 40.f, 16.f, 12.f, 0, 0, -0.1f, 0.01f, 0, 0, 0, 0, 0.001f, 0.002f};
            cv::Mat depth, ab;
            f0.depth.convertTo(depth, CV_16U);
            f0.ab.convertTo(ab, CV_16U);
            if (h.rotationEnabled) {
                std::swap(h.width, h.height);
                cv::rotate(depth, depth, cv::ROTATE_90_CLOCKWISE);
                cv::rotate(ab, ab, cv::ROTATE_90_CLOCKWISE);
            }
            AdcamWriter w((tmp + "/r.adcam").toStdString(), h);
            const cv::Mat conf = size == kAdcamHeaderH2 ? cv::Mat(depth.size(), CV_16UC1, cv::Scalar(3))
                                                        : cv::Mat(depth.size(), CV_32FC1, cv::Scalar(0.5));
            for (int k = 0; k < 2; ++k)
                w.writeFrame(depth, ab, conf);
            if (size == kAdcamHeaderH1)
                w.abandon();
            else
                w.finish();
            put("adcam", QString("header_%1.adcam").arg(size), fileBytes(tmp + "/r.adcam"));
            if (n++ == 0)
                put("detect", "adcam.adcam", fileBytes(tmp + "/r.adcam"));
        }
    }
    // fsf: the viewer's five streams; AB and RADIAL only, with a confidence stream.
    {
        const int w = sp.width, h = sp.height;
        const FsfFileSpec viewer = fsfViewerXyzSpec(h, w);
        cv::Mat d16, ab16;
        f0.depth.convertTo(d16, CV_16S);
        f0.ab.convertTo(ab16, CV_16U);
        writeFsf((tmp + "/v.fsf").toStdString(), viewer, {{{ab16, d16, d16, d16, d16}, 0}, {{ab16, d16, d16, d16, d16}, 1}});
        put("fsf", "viewer_xyz.fsf", fileBytes(tmp + "/v.fsf"));
        put("detect", "viewer_xyz.fsf", fileBytes(tmp + "/v.fsf"));
        FsfFileSpec two;
        two.streams = {{FsfStreamType::Radial, FsfChannel::U16, h, w, "", ""},
                       {FsfStreamType::Conf, FsfChannel::U16, h, w, "", ""},
                       {FsfStreamType::ActiveBr, FsfChannel::U16, h, w, "ADI", "IR"}};
        cv::Mat du;
        f0.depth.convertTo(du, CV_16U);
        writeFsf((tmp + "/t.fsf").toStdString(), two, {{{du, ab16, ab16}, 7}});
        put("fsf", "radial_conf_ab.fsf", fileBytes(tmp + "/t.fsf"));
    }
    // ros_bin: versions 1 to 4 (16, 8, 5 and no distortion coefficients).
    {
        const std::vector<std::vector<double>> ds = {std::vector<double>(16, 0.01), std::vector<double>(8, 0.01),
                                                     std::vector<double>(5, 0.01), {}};
        for (std::uint32_t v = 1; v <= 4; ++v) {
            RosBinHeader h;
            h.width = std::uint32_t(sp.width);
            h.height = std::uint32_t(sp.height);
            h.version = v;
            h.K = {40, 0, 16, 0, 40, 12, 0, 0, 1};
            h.D = ds[v - 1];
            RosBinFrame fr;
            f0.depth.convertTo(fr.depth, CV_16U);
            f0.ab.convertTo(fr.ab, CV_16U);
            fr.stampNs = 123456789;
            writeRosBin((tmp + "/ros.bin").toStdString(), h, {fr, fr});
            put("ros_bin", QString("v%1.bin").arg(v), fileBytes(tmp + "/ros.bin"));
            if (v == 2)
                put("detect", "ros_v2.bin", fileBytes(tmp + "/ros.bin"));
        }
    }
    // ros1_bag: the ADTF31xx driver's topics (lz4 chunks) and aditof_roscpp's with a cloud (bz2).
    {
        cv::Mat depth, ab;
        f0.depth.convertTo(depth, CV_16U);
        f0.ab.convertTo(ab, CV_16U);
        auto image = [](const cv::Mat& m, const char* encoding, std::int64_t t) {
            return test::imageMessage(m, encoding, t);
        };
        RosCameraInfo ci;
        ci.width = std::uint32_t(sp.width);
        ci.height = std::uint32_t(sp.height);
        ci.distortionModel = "rational_polynomial";
        ci.D = {-0.1, 0.01, 0, 0, 0, 0, 0, 0};
        ci.K = {40, 0, 16, 0, 40, 12, 0, 0, 1};
        const std::string bag = (tmp + "/s.bag").toStdString();
        {
            test::Ros1BagWriter w(bag, test::BagCompression::Lz4);
            w.write("/cam1/camera_info", "sensor_msgs/CameraInfo", 1000, encodeRosCameraInfo(ci, RosEncoding::Ros1));
            for (int k = 0; k < 2; ++k) {
                w.write("/cam1/depth_image", "sensor_msgs/Image", 1000 + k, image(depth, "16UC1", 1000 + k));
                w.write("/cam1/ab_image", "sensor_msgs/Image", 1000 + k, image(ab, "mono16", 1000 + k));
            }
            w.close();
        }
        put("ros1_bag", "adtf31xx_lz4.bag", fileBytes(tmp + "/s.bag"));
        put("detect", "adtf31xx_lz4.bag", fileBytes(tmp + "/s.bag"));
        {
            test::Ros1BagWriter w(bag, test::BagCompression::Bz2);
            ci.distortionModel = "plumb_bob";
            ci.D = {-0.1, 0.01, 0, 0, 0};
            w.write("/aditof_roscpp/aditof_camera_info", "sensor_msgs/CameraInfo", 1000,
                    encodeRosCameraInfo(ci, RosEncoding::Ros1));
            w.write("/aditof_roscpp/aditof_depth", "sensor_msgs/Image", 1000, image(depth, "mono16", 1000));
            std::vector<std::uint8_t> points(std::size_t(sp.width) * sp.height * 12, 0);
            RosPointCloud2 c;
            c.width = std::uint32_t(sp.width);
            c.height = std::uint32_t(sp.height);
            c.fields = {{"x", 0, 1, 7}, {"y", 4, 1, 7}, {"z", 8, 1, 7}};
            c.pointStep = 12;
            c.rowStep = 12 * c.width;
            c.data = points.data();
            c.dataBytes = points.size();
            w.write("/aditof_roscpp/aditof_pcloud", "sensor_msgs/PointCloud2", 1000, encodeRosPointCloud2(c, RosEncoding::Ros1));
            w.close();
        }
        put("ros1_bag", "aditof_roscpp_bz2.bag", fileBytes(tmp + "/s.bag"));
    }
    // ros2_bag and mcap: the ADTF31xx driver's topics in CDR, as a rosbag2 .db3 and as MCAP
    // (zstd, lz4, plain; with and without a summary).
    {
        cv::Mat depth;
        f0.depth.convertTo(depth, CV_16U);
        RosCameraInfo ci;
        ci.width = std::uint32_t(depth.cols);
        ci.height = std::uint32_t(depth.rows);
        ci.distortionModel = "plumb_bob";
        ci.D = {-0.1, 0.01, 0, 0, 0};
        ci.K = {40, 0, 16, 0, 40, 12, 0, 0, 1};
        const std::vector<std::uint8_t> im = test::imageMessage(depth, "mono16", 1001, RosEncoding::Cdr),
                                        info = encodeRosCameraInfo(ci, RosEncoding::Cdr);
        test::writeRos2Db3((tmp + "/s.db3").toStdString(), {{"/cam1/camera_info", 1000, info}, {"/cam1/depth_image", 1001, im},
                                                             {"/cam1/depth_image", 1002, im}});
        put("ros2_bag", "adtf31xx.db3", fileBytes(tmp + "/s.db3"));
        int n = 0;
        for (McapCompression c : {McapCompression::Zstd, McapCompression::Lz4, McapCompression::None})
            for (bool summary : {true, false}) {
                McapWriter w((tmp + "/s.mcap").toStdString(), c, 4096, summary);
                const std::uint16_t d = w.addChannel("/cam1/depth_image", "sensor_msgs/msg/Image");
                const std::uint16_t i = w.addChannel("/cam1/camera_info", "sensor_msgs/msg/CameraInfo");
                w.write(i, 1000, info);
                w.write(d, 1001, im);
                w.write(d, 1002, im);
                w.close();
                put("mcap", QString("s%1.mcap").arg(n++), fileBytes(tmp + "/s.mcap"));
                if (n == 1)
                    put("detect", "s.mcap", fileBytes(tmp + "/s.mcap"));
            }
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
    put("model_metadata", "guided.json",
        QByteArray(1, '\0') + R"({"format":"tofmpi-fpn","version":6,"architecture":"fpn-resnet","backbone":18,)"
                              R"("head":"residual","residual_scale":0.08,"upsampling":"depth-guided",)"
                              R"("input":"depth+ab","normalization":"input-max"})");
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
        QJsonObject shard = makeManifest("export-dataset", identity, Shard{3, 4}, entries, {"id", "name", "split"});
        shard["slurm"] = QJsonObject{{"job_id", 21}, {"array_job_id", 17}, {"array_task_id", 3},
                                     {"array_task_count", 4}, {"array_task_min", 1}, {"array_task_max", 4},
                                     {"array_task_step", 1}, {"restart_count", 1}, {"node", "node1"}};
        put("manifest", "shard-slurm.json", QByteArray(1, '\0') + QJsonDocument(shard).toJson());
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
