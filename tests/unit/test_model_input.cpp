// What a model is trained on and sees: the synthetic sets (pitch 0-45 deg, randomised rooms and
// albedos, heuristic or physical multipath, the exact geometry as the target) and the depth+ab
// input (the AB channel as an albedo proxy, stored in the model and checked when a frame is
// corrected), in training, in reference-layout datasets (ab/ beside combined_ddd/) and in eval.

#include "model/compare.h"
#include "model/evaluate.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "model/model_metadata.h"
#include "model/training.h"

#include "support/test_support.h"

#include "geometry/sidecar.h"
#include "io/frame.h"
#include "synth/synth.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <random>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {

SyntheticSetParams setOf(int count, int width, int height, std::uint64_t seed, MpiModel mpi = MpiModel::Heuristic)
{
    SyntheticSetParams set;
    set.count = count, set.width = width, set.height = height, set.seed = seed, set.mpiModel = mpi;
    return set;
}

/// Channel `c` of a [1, 3, H, W] input as a CV_32FC1 image.
cv::Mat channelOf(const torch::Tensor& input, int c)
{
    const torch::Tensor t = input.select(1, c).squeeze(0).contiguous();
    return cv::Mat(int(t.size(0)), int(t.size(1)), CV_32FC1, t.data_ptr<float>()).clone();
}

/// An untrained residual-head model taking `input`, written to `path` (it returns the raw depth).
CorrectionModel untrainedModel(const std::string& path, ModelInput input)
{
    Fpn fpn(FpnConfig{18, OutputHead::Residual});
    ModelInfo info;
    info.fpn = fpn->config();
    info.input = input;
    saveModel(path, fpn, info);
    return CorrectionModel::load(path);
}

} // namespace

class TestModelInput : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private Q_SLOTS:
    void syntheticSetsCoverTheRoomsAsked()
    {
        const auto heuristic = syntheticScenes(setOf(400, 64, 48, 3));
        const auto physical = syntheticScenes(setOf(400, 64, 48, 3, MpiModel::Physical));
        double lo = 90, hi = -90;
        int boxes[4] = {0, 0, 0, 0};
        for (std::size_t i = 0; i < heuristic.size(); ++i) {
            const SynthParams& h = heuristic[i];
            const SynthParams& p = physical[i];
            QVERIFY(h.pitchDeg >= 0 && h.pitchDeg <= 45);
            lo = std::min(lo, h.pitchDeg), hi = std::max(hi, h.pitchDeg);
            QVERIFY(h.cameraHeightM >= 0.5 && h.cameraHeightM <= 1.4);
            QVERIFY(h.roomWidthM >= 3 && h.roomWidthM <= 6 && h.wallDistanceM >= 2.5 && h.wallDistanceM <= 5);
            QVERIFY(std::abs(h.yawSweepDeg) <= 20);
            ++boxes[h.boxes];
            QVERIFY(h.mpiAmplitudeMm >= 20 && h.mpiAmplitudeMm <= 70);
            QVERIFY(p.physical.floorAlbedo >= 0.15 && p.physical.floorAlbedo <= 0.6);
            QVERIFY(p.physical.wallAlbedo >= 0.4 && p.physical.wallAlbedo <= 0.9);
            QVERIFY(p.physical.boxAlbedo >= 0.2 && p.physical.boxAlbedo <= 0.8);
            // One seed, the same rooms under both models.
            QCOMPARE(p.pitchDeg, h.pitchDeg);
            QCOMPARE(p.boxes, h.boxes);
            QVERIFY(p.mpiModel == MpiModel::Physical && h.mpiModel == MpiModel::Heuristic);
            h.validate();
        }
        QVERIFY2(lo < 3 && hi > 42, qPrintable(QString("pitch %1..%2").arg(lo).arg(hi)));
        for (int b : boxes)
            QVERIFY(b > 50);
        // The rendered frame is at the drawn pitch and yaw.
        const SynthFrame f = renderSynthFrame(heuristic[5], 0);
        QVERIFY(std::abs(f.pitchDeg - heuristic[5].pitchDeg) < 1e-9);
        QVERIFY(std::abs(f.yawDeg + heuristic[5].yawSweepDeg / 2) < 1e-9);
        QVERIFY(errorOf([] { syntheticScenes(setOf(0, 64, 48, 1)); }).find("synthetic frames") != std::string::npos);
    }

    void abChannelIsTheAlbedoProxy()
    {
        cv::Mat depth(30, 40, CV_32FC1), ab(30, 40, CV_16UC1);
        cv::RNG rng(11);
        rng.fill(depth, cv::RNG::UNIFORM, 400, 5000);
        rng.fill(ab, cv::RNG::UNIFORM, 1, 3000);
        depth.at<float>(3, 4) = 0;
        ab.at<std::uint16_t>(9, 9) = 0;
        const NormalizedDepth n = normalizeInput(depth, ab, ModelInput::DepthAb, "frame 2");
        QCOMPARE(n.input.size(1), 3);
        double maxDepth = 0;
        cv::minMaxLoc(depth, nullptr, &maxDepth);
        // The expected channel, computed here: AB d^2 over its 99th percentile, clamped to 1.
        std::vector<double> q;
        cv::Mat expect(depth.size(), CV_64FC1, cv::Scalar(0));
        for (int v = 0; v < depth.rows; ++v)
            for (int u = 0; u < depth.cols; ++u) {
                const double r = depth.at<float>(v, u) / maxDepth, b = ab.at<std::uint16_t>(v, u);
                if (r > 0 && b > 0)
                    q.push_back(expect.at<double>(v, u) = b * r * r);
            }
        std::sort(q.begin(), q.end());
        const double q99 = q[std::size_t(0.99 * double(q.size()))];
        const cv::Mat d0 = channelOf(n.input, 0), d1 = channelOf(n.input, 1), a = channelOf(n.input, 2);
        double worst = 0;
        for (int v = 0; v < depth.rows; ++v)
            for (int u = 0; u < depth.cols; ++u) {
                QCOMPARE(d0.at<float>(v, u), d1.at<float>(v, u));
                QVERIFY(std::abs(d0.at<float>(v, u) - depth.at<float>(v, u) / maxDepth) < 1e-6);
                worst = std::max(worst, std::abs(a.at<float>(v, u) - std::min(1.0, expect.at<double>(v, u) / q99)));
            }
        QVERIFY2(worst < 1e-5, qPrintable(QString("AB channel off by %1").arg(worst)));
        QCOMPARE(a.at<float>(3, 4), 0.f); // invalid depth
        QCOMPARE(a.at<float>(9, 9), 0.f); // no AB
        // Exposure and AB units cancel: AB x 7 gives the same input.
        cv::Mat brighter;
        ab.convertTo(brighter, CV_32FC1, 7.0);
        const NormalizedDepth n7 = normalizeInput(depth, brighter, ModelInput::DepthAb, "frame 2");
        QVERIFY((n7.input - n.input).abs().max().item<double>() < 1e-5);
        // The depth input is the paper's: three copies.
        const NormalizedDepth nd = normalizeInput(depth, ab, ModelInput::Depth, "frame 2");
        QVERIFY((nd.input.select(1, 2) - nd.input.select(1, 0)).abs().max().item<double>() == 0);
        // Without AB, or AB that does not fit, the frame is named.
        std::string e = errorOf([&] { normalizeInput(depth, cv::Mat(), ModelInput::DepthAb, "frame 2"); });
        QVERIFY2(e.find("frame 2") != std::string::npos && e.find("no AB") != std::string::npos, e.c_str());
        e = errorOf([&] { normalizeInput(depth, cv::Mat(10, 10, CV_16UC1), ModelInput::DepthAb, "frame 2"); });
        QVERIFY2(e.find("depth's size") != std::string::npos, e.c_str());
        e = errorOf([&] { normalizeInput(depth, cv::Mat::zeros(30, 40, CV_16UC1), ModelInput::DepthAb, "frame 2"); });
        QVERIFY2(e.find("frame 2") != std::string::npos && e.find("0 wherever") != std::string::npos, e.c_str());
    }

    void depthAbModelsKeepTheirInput()
    {
        Fpn fpn(FpnConfig{18, OutputHead::Residual});
        ModelInfo info;
        info.fpn = fpn->config();
        info.input = ModelInput::DepthAb;
        const std::string path = tmp_.filePath("ab.tofmpi-model").toStdString();
        torch::manual_seed(1);
        {
            torch::NoGradGuard ng; // an untrained residual head outputs the input: give it weights
            for (auto& t : fpn->parameters())
                t.normal_(0, 0.05);
        }
        saveModel(path, fpn, info);
        const LoadedModel back = loadModel(path);
        QVERIFY(back.info.input == ModelInput::DepthAb);
        CorrectionModel m = CorrectionModel::load(path);
        QVERIFY(m.input() == ModelInput::DepthAb);
        QVERIFY2(m.description().find("depth+ab") != std::string::npos, m.description().c_str());
        // The AB channel is seen: two AB images give two outputs.
        cv::Mat depth(48, 64, CV_32FC1), ab1(48, 64, CV_16UC1), ab2;
        cv::RNG rng(5);
        rng.fill(depth, cv::RNG::UNIFORM, 1500, 2500);
        rng.fill(ab1, cv::RNG::UNIFORM, 100, 2000);
        ab2 = cv::Mat(48, 64, CV_16UC1, cv::Scalar(800));
        const cv::Mat c1 = correctDepth(m, depth, ab1, "frame 7"), c2 = correctDepth(m, depth, ab2, "frame 7");
        QVERIFY(cv::norm(c1, c2, cv::NORM_INF) > 1e-3);
        // Without AB the frame is named and the model's input said.
        const std::string e = errorOf([&] { correctDepth(m, depth, cv::Mat(), "frame 7"); });
        QVERIFY2(e.find("frame 7") != std::string::npos && e.find("depth+ab") != std::string::npos, e.c_str());
        Frame frame;
        frame.index = 7;
        frame.depth = depth;
        QVERIFY(errorOf([&] { correctFrame(m, frame); }).find("no AB") != std::string::npos);
        frame.ab = ab1;
        QCOMPARE(cv::norm(correctFrame(m, frame), c1, cv::NORM_INF), 0.0);
        // A depth+ab file is format 3: a tofmpi that reads format 2 refuses it instead of
        // feeding it depth; an unknown input is refused by name.
        const std::string meta =
            R"({"format":"tofmpi-fpn","version":3,"architecture":"fpn-resnet","backbone":18,"head":"residual",)"
            R"("normalization":"input-max","input":"depth+ab"})";
        QVERIFY(parseModelMetadata(meta, "m", 3).input == ModelInput::DepthAb);
        QVERIFY(errorOf([&] { parseModelMetadata(meta, "m", 2); }).find("newer tofmpi") != std::string::npos);
        std::string other = meta;
        other.replace(other.find("depth+ab"), 8, "depth+rgb");
        QVERIFY(errorOf([&] { parseModelMetadata(other, "m", 3); }).find("'depth+rgb'") != std::string::npos);
        // Depth models keep their old format numbers (1 reference, 2 residual) and read as depth.
        QVERIFY(parseModelMetadata(R"({"format":"tofmpi-fpn","version":1,"architecture":"fpn-resnet","backbone":18,)"
                                   R"("normalization":"input-max"})", "m", 3).input == ModelInput::Depth);
    }

    void trainsOnPhysicalFramesAgainstTheTruth()
    {
        SyntheticSetParams set = setOf(3, 64, 48, 21, MpiModel::Physical);
        const Dataset d = makeSyntheticDataset(set, ModelInput::DepthAb);
        QVERIFY(d.input == ModelInput::DepthAb);
        QCOMPARE(int(d.train.size()), 2);
        QCOMPARE(int(d.validation.size()), 1);
        QCOMPARE(d.summary["mpi_model"].toString(), QString("physical"));
        QCOMPARE(d.summary["target"].toString(), QString("truth"));
        // The target is the exact geometry of the rendered frame; the input holds its AB.
        const SyntheticFrame sf = syntheticFrame(syntheticScenes(set)[0], 0);
        const Sample& s = d.train[0];
        const cv::Mat target = channelOf(s.target.expand({1, 3, 48, 64}), 0) * s.scaleMm;
        QVERIFY(cv::norm(target, sf.rendered.trueDepthF, cv::NORM_INF) < 1e-3 * s.scaleMm);
        const NormalizedDepth n = normalizeInput(sf.frame.depth, sf.frame.ab, ModelInput::DepthAb, "f");
        QCOMPARE((s.input - n.input).abs().max().item<double>(), 0.0);
        QVERIFY(channelOf(s.input, 2).at<float>(24, 32) > 0);
        // The engine's ground truth as the target instead: the floor rectified, the rest raw.
        set.target = SyntheticTarget::GroundTruth;
        const Dataset g = makeSyntheticDataset(set, ModelInput::Depth);
        QVERIFY((g.train[0].target - s.target).abs().max().item<double>() > 1e-4);

        // One training (model files are 45 MB, checkpoints three times that: one is enough): on
        // random crops of the 64x48 frames, and with a time limit that stops it after the first of
        // its 5 epochs (6 ms: the first epoch already takes longer).
        TrainParams tp;
        tp.epochs = 5;
        tp.checkpointEvery = 0;
        tp.head = OutputHead::Residual;
        tp.input = ModelInput::DepthAb;
        tp.maxMinutes = 1e-4;
        tp.cropWidth = 32, tp.cropHeight = 40;
        const std::string out = tmp_.filePath("phys.tofmpi-model").toStdString();
        const auto history = trainModel(d, tp, out);
        QCOMPARE(int(history.size()), 1);
        const LoadedModel m = loadModel(out);
        QVERIFY(m.info.input == ModelInput::DepthAb);
        QCOMPARE(m.info.training["input"].toString(), QString("depth+ab"));
        QCOMPARE(m.info.training["dataset"].toObject()["mpi_model"].toString(), QString("physical"));
        QCOMPARE(m.info.training["epochs"].toInt(), 1);
        QCOMPARE(m.info.training["epochs_planned"].toInt(), 5);
        QVERIFY(m.info.training["stopped_by"].toString().contains("time limit"));
        QCOMPARE(m.info.training["crop"].toString(), QString("32x40"));
        const CorrectionModel ckpt = CorrectionModel::load(out + ".ckpt");
        QVERIFY(ckpt.input() == ModelInput::DepthAb);
        QCOMPARE(ckpt.info().training["checkpoint_epoch"].toInt(), 1);
        TrainParams badCrop = tp;
        badCrop.cropWidth = 16;
        QVERIFY(errorOf([&] { trainModel(d, badCrop, out + ".z"); }).find("crop") != std::string::npos);
        // A model asked for depth cannot train on depth+ab samples, nor resume a depth+ab checkpoint.
        TrainParams depthOnly = tp;
        depthOnly.input = ModelInput::Depth;
        QVERIFY(errorOf([&] { trainModel(d, depthOnly, out + ".x"); }).find("depth+ab") != std::string::npos);
        depthOnly.epochs = 2;
        const std::string e = errorOf([&] { trainModel(g, depthOnly, out + ".y", out + ".ckpt"); });
        QVERIFY2(e.find("--input") != std::string::npos && e.find("depth+ab") != std::string::npos, e.c_str());
    }

    void datasetsCarryTheirAb()
    {
        // A reference-layout dataset as export-dataset writes it, with ab/ beside combined_ddd/.
        const QDir dir(tmp_.filePath("dataset"));
        const SynthParams scene = syntheticScenes(setOf(2, 64, 48, 8, MpiModel::Physical))[0];
        QVERIFY(dir.mkpath("."));
        writeCameraJson(dir.filePath("camera.json").toStdString(), scene.camera());
        for (const char* split : {"train", "test"}) {
            const SynthFrame f = renderSynthFrame(scene, 0);
            cv::Mat raw3;
            cv::merge(std::vector<cv::Mat>{f.depth, f.depth, f.depth}, raw3);
            for (const char* top : {"combined_ddd", "depth_gt", "ab"})
                QVERIFY(dir.mkpath(QString("%1/%2").arg(top, split)));
            const auto file = [&](const char* top) { return dir.filePath(QString("%1/%2/00000.png").arg(top, split)).toStdString(); };
            QVERIFY(cv::imwrite(file("combined_ddd"), raw3));
            QVERIFY(cv::imwrite(file("depth_gt"), f.trueDepth));
            QVERIFY(cv::imwrite(file("ab"), f.ab));
        }
        const Dataset d = loadReferenceDataset(dir.path().toStdString(), ModelInput::DepthAb);
        QVERIFY(d.input == ModelInput::DepthAb);
        QVERIFY(channelOf(d.train[0].input, 2).at<float>(24, 32) > 0);
        // Evaluated by a depth+ab model, the AB is read too.
        CorrectionModel model = untrainedModel(tmp_.filePath("ds.tofmpi-model").toStdString(), ModelInput::DepthAb);
        EvalParams ep;
        ep.dataset = dir.path().toStdString();
        const EvaluationReport r = evaluateModel(model, ep);
        QCOMPARE(r.failed, 0);
        // The residual head starts at the input: corrected = raw.
        QVERIFY(std::abs(r.frames[0].correctedAllRmsMm - r.frames[0].rawAllRmsMm) < 0.05);
        // A missing AB image is named, with what writes it.
        QVERIFY(QFile::remove(dir.filePath("ab/test/00000.png")));
        const std::string e = errorOf([&] { loadReferenceDataset(dir.path().toStdString(), ModelInput::DepthAb); });
        QVERIFY2(e.find("combined_ddd/test/00000.png") != std::string::npos && e.find("AB") != std::string::npos,
                 e.c_str());
        QCOMPARE(int(loadReferenceDataset(dir.path().toStdString()).train.size()), 1); // a depth model needs no AB
        const EvaluationReport failed = evaluateModel(model, ep);
        QCOMPARE(failed.failed, 1);
        // Evaluated together, the depth model still measures the frame; the depth+ab one names the AB.
        CorrectionModel depthOnly = untrainedModel(tmp_.filePath("ds-depth.tofmpi-model").toStdString(), ModelInput::Depth);
        const std::vector<EvaluationReport> together = evaluateModels({&depthOnly, &model}, ep);
        QCOMPARE(together[0].failed, 0);
        QCOMPARE(together[1].failed, 1);
        QVERIFY2(together[1].frames[0].error.find("AB") != std::string::npos, together[1].frames[0].error.c_str());
    }

    void evaluationMeasuresPhysicalFramesAndWalls()
    {
        CorrectionModel model = untrainedModel(tmp_.filePath("ev.tofmpi-model").toStdString(), ModelInput::Depth);
        EvalParams p;
        p.synthetic = 2;
        p.width = 128;
        p.height = 96;
        p.seed = 4242;
        p.mpiModel = MpiModel::Physical;
        const EvaluationReport r = evaluateModel(model, p);
        QCOMPARE(r.failed, 0);
        QVERIFY2(r.source.find("physical") != std::string::npos, r.source.c_str());
        // The walls recomputed here (the residual head starts as the identity: corrected = raw).
        SyntheticSetParams set = setOf(2, 128, 96, 4242, MpiModel::Physical);
        const SynthFrame f = renderSynthFrame(syntheticScenes(set)[0], 0);
        double sum = 0;
        std::size_t n = 0;
        for (int i = 0; i < int(f.depth.total()); ++i) {
            const int label = f.labels.at<std::uint16_t>(i);
            const double t = f.trueDepthF.at<float>(i), m = f.depth.at<std::uint16_t>(i);
            if ((label == LabelBackWall || label == LabelLeftWall || label == LabelRightWall || label == LabelRearWall) &&
                t > 0 && m > 0)
                sum += (m - t) * (m - t), ++n;
        }
        const FrameEvaluation& e = r.frames[0];
        QCOMPARE(e.wallPixels, n);
        QVERIFY(std::abs(e.rawWallRmsMm - std::sqrt(sum / double(n))) < 1e-3);
        QVERIFY(std::abs(e.correctedWallRmsMm - e.rawWallRmsMm) < 0.05);
        // Physical multipath biases the floor; the physical mode removes much of it.
        QVERIFY2(std::isfinite(e.physicalGroundTruthRmsMm), e.physicalError.c_str());
        QVERIFY2(r.meanPhysicalGroundTruthRmsMm < 0.5 * r.meanRawRmsMm,
                 qPrintable(QString("physical GT %1 vs raw %2 mm").arg(r.meanPhysicalGroundTruthRmsMm).arg(r.meanRawRmsMm)));
        QVERIFY(r.toJson().contains("mean_physical_ground_truth_rms_mm"));
    }

    void pairedComparisonOfTwoModels()
    {
        // Two reports of the same 10 frames: B is 1 mm worse on 7, 1 mm better on 2, equal on 1.
        EvaluationReport a, b;
        a.source = b.source = "10 frames";
        for (int i = 0; i < 10; ++i) {
            FrameEvaluation fa, fb;
            fa.index = fb.index = i;
            fa.correctedRmsMm = 5 + i;
            fb.correctedRmsMm = fa.correctedRmsMm + (i < 7 ? 1.0 : i < 9 ? -1.0 : 0.0);
            a.frames.push_back(fa), b.frames.push_back(fb);
        }
        FrameEvaluation failed;
        failed.index = 10;
        failed.error = "no floor";
        a.frames.push_back(failed);
        FrameEvaluation other = failed;
        other.error.clear();
        other.correctedRmsMm = 1;
        b.frames.push_back(other); // measured by B only: left out
        const PairedComparison c = comparePaired(a, b, "a.model", "b.model", 20000, 3);
        QCOMPARE(c.frames, 10);
        QCOMPARE(c.winsA, 7);
        QCOMPARE(c.winsB, 2);
        QCOMPARE(c.ties, 1);
        QVERIFY(std::abs(c.meanDifferenceMm - (-0.5)) < 1e-12);
        QVERIFY(std::abs(c.meanA - 9.5) < 1e-12 && std::abs(c.meanB - 10.0) < 1e-12);
        // The bootstrap interval of a mean of ten +-1 values: about the mean +- 1.96 sd / sqrt(n).
        const double sd = std::sqrt((7 * 0.25 + 2 * 2.25 + 1 * 0.25) / 10.0);
        const double half = 1.96 * sd / std::sqrt(10.0);
        QVERIFY2(c.ciLowMm < -0.5 && c.ciHighMm > -0.5, qPrintable(QString("[%1, %2]").arg(c.ciLowMm).arg(c.ciHighMm)));
        QVERIFY2(std::abs((c.ciHighMm - c.ciLowMm) / 2 - half) < 0.25 * half,
                 qPrintable(QString("half width %1 vs %2").arg((c.ciHighMm - c.ciLowMm) / 2).arg(half)));
        QVERIFY(c.ciLowMm >= -1.0 && c.ciHighMm <= 1.0);
        QCOMPARE(comparePaired(a, b, "a", "b", 20000, 3).ciLowMm, c.ciLowMm); // reproducible
        // A constant difference has no spread; the JSON carries it all.
        EvaluationReport shifted = a;
        for (FrameEvaluation& f : shifted.frames)
            f.correctedRmsMm += 2;
        const PairedComparison k = comparePaired(shifted, a, "s", "a");
        QVERIFY(std::abs(k.ciLowMm - 2) < 1e-12 && std::abs(k.ciHighMm - 2) < 1e-12 && k.winsB == 10);
        QCOMPARE(k.toJson()["wins_b"].toInt(), 10);
        // Reports of other frames cannot be compared.
        EvaluationReport elsewhere = b;
        elsewhere.source = "other frames";
        QVERIFY(errorOf([&] { comparePaired(a, elsewhere, "a", "b"); }).find("same frames") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestModelInput)
#include "test_model_input.moc"
