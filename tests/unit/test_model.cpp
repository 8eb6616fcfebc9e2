// The FPN correction model: architecture (sizes, parameter count of the reference head), the
// loss of equation 6 against hand-computed values (both variants, masking, batches), a few
// training steps on small synthetic frames that lower the loss, save -> load -> same output,
// and clear errors for wrong or corrupt model files.

#include "model/fpn.h"
#include "model/inference.h"
#include "model/evaluate.h"
#include "model/loss.h"
#include "model/model_file.h"
#include "model/training.h"

#include "support/test_support.h"

#include "common/memory.h"
#include "geometry/camera.h"
#include "geometry/cloud.h"
#include "geometry/sidecar.h"
#include "groundtruth/groundtruth.h"
#include "io/frame.h"
#include "synth/synth.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {

SyntheticSetParams setOf(int count, int width, int height, std::uint64_t seed)
{
    SyntheticSetParams set;
    set.count = count, set.width = width, set.height = height, set.seed = seed;
    return set;
}

/// A small synthetic frame (96x64, pitch 10 deg, 60 mm MPI) normalized for the model, with the
/// engine's ground truth as the target.
struct EngineSample {
    torch::Tensor input, mask, target;
};
EngineSample engineSample(const SynthParams& sp, int index)
{
    const SynthFrame sf = renderSynthFrame(sp, index);
    Frame frame;
    frame.index = index;
    frame.depth = sf.depth;
    frame.camera = sp.camera();
    GroundTruthParams gp;
    gp.looseThresholdM = 0.10;
    gp.minInliers = 50;
    const GroundTruthResult gt = computeGroundTruth(frame, gp);
    const NormalizedDepth n = normalizeDepth(frame.depth, "synthetic frame");
    return {n.input, n.mask, normalizeLike(gt.depth, n.scaleMm)};
}
SynthParams smallSynthetic()
{
    SynthParams sp;
    sp.width = 96, sp.height = 64, sp.frames = 2, sp.pitchDeg = 10, sp.mpiAmplitudeMm = 60;
    return sp;
}
/// `steps` Adam steps of the planar loss on one batch; the loss of each step.
std::vector<double> adamSteps(Fpn& model, torch::optim::Adam& adam, const torch::Tensor& x, const torch::Tensor& mask,
                              const torch::Tensor& y, const RayTensors& rays, int steps)
{
    model->train();
    std::vector<double> losses;
    for (int step = 0; step < steps; ++step) {
        adam.zero_grad();
        const auto loss = planarLoss(model->forward(x) * mask, y, rays, {});
        loss.backward();
        adam.step();
        losses.push_back(loss.item<double>());
    }
    return losses;
}

} // namespace

class TestModel : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private Q_SLOTS:
    void initTestCase()
    {
        torch::manual_seed(1);
        torch::set_num_threads(2);
        // As tofmpi-model and the studio do: without it every Adam step faults the weights'
        // temporaries in afresh from the system (residualHead: 24 s, 1.9 M page faults; with it
        // 8 s, 0.27 M).
        keepFreedFrameBuffers();
    }

    void architectureAndSizes()
    {
        for (int depth : {18, 34, 50}) {
            Fpn model(FpnConfig{depth});
            model->eval();
            torch::NoGradGuard ng;
            // Any size: padded to a multiple of 32 and cropped back.
            const auto out = model->forward(torch::rand({2, 3, 70, 100}));
            QCOMPARE(out.size(0), 2);
            QCOMPARE(out.size(1), 1);
            QCOMPARE(out.size(2), 70);
            QCOMPARE(out.size(3), 100);
            QVERIFY(out.min().item<float>() > 0 && out.max().item<float>() < 1); // Sigmoid
        }
        // The reference head (FPN + aggregation + PixelShuffle head) has 19,282,945 parameters
        // and ResNet-101 without fc 42,500,160 (paper-code.md 4): 61,783,105 in all.
        Fpn r101(FpnConfig{101});
        QCOMPARE(parameterCount(*r101), std::int64_t(61783105));
        QVERIFY(!errorOf([] { Fpn(FpnConfig{20}); }).empty());
    }

    void lossAgainstHandValues()
    {
        // (float32 arithmetic: compared to 1e-4 relative.)
        // 1 x 3 image, identity rays (x = y = 0 except one pixel, s = 1).
        RayTensors rays;
        rays.x = torch::tensor({{0.f, 0.5f, -0.5f}});
        rays.y = torch::tensor({{0.f, 0.f, 1.f}});
        rays.s = torch::ones({1, 3});
        const auto gt = torch::tensor({1.0f, 2.0f, 0.0f}).view({1, 1, 1, 3});   // pixel 2 invalid in gt
        const auto pred = torch::tensor({1.1f, 1.8f, 0.7f}).view({1, 1, 1, 3});
        // Valid in both: pixels 0 and 1. dz = (-0.1, 0.2); dx = x*dz = (0, 0.1); dy = 0.
        const double lz = (0.01 + 0.04) / 2, lx = (0 + 0.01) / 2, ly = 0;
        const double rl = std::sqrt((std::pow(std::log(1.0) - std::log(1.1), 2) +
                                     std::pow(std::log(2.0) - std::log(1.8), 2)) / 2);
        const double paper = 1e5 * rl * std::abs(3 - std::exp(lx) - std::exp(ly) - std::exp(lz));
        const double ref = 1e5 * rl * std::abs(10 * (3 - std::exp(std::sqrt(lx)) - std::exp(std::sqrt(ly)) -
                                                    std::exp(std::sqrt(lz))));
        const double got = planarLoss(pred, gt, rays, {}).item<double>();
        QVERIFY2(std::abs(got - paper) < 1e-4 * paper, qPrintable(QString("%1 vs %2").arg(got).arg(paper)));
        LossParams rp;
        rp.variant = LossVariant::Reference;
        const double gotRef = planarLoss(pred, gt, rays, rp).item<double>();
        QVERIFY2(std::abs(gotRef - ref) < 1e-4 * ref, qPrintable(QString("%1 vs %2").arg(gotRef).arg(ref)));
        // L1: 100 x the mean 3D distance, |dz| |(x, y, 1)|.
        LossParams l1;
        l1.variant = LossVariant::L1;
        const double l1Hand = 100 * (0.1 + 0.2 * std::sqrt(1.25)) / 2;
        const double gotL1 = planarLoss(pred, gt, rays, l1).item<double>();
        QVERIFY2(std::abs(gotL1 - l1Hand) < 1e-4 * l1Hand, qPrintable(QString("%1 vs %2").arg(gotL1).arg(l1Hand)));
        QCOMPARE(planarLoss(gt, gt, rays, l1).item<double>(), 0.0);
        QCOMPARE(lossVariantName(parseLossVariant("l1")), std::string("l1"));
        // Relative: that distance over the raw depth's own (plus the floor), without the 100.
        // raw = (1.3, 2.0, 0.5): distances 0.3 and 0, mean 0.15.
        LossParams rel;
        rel.variant = LossVariant::Relative;
        const auto raw = torch::tensor({1.3f, 2.0f, 0.5f}).view({1, 1, 1, 3});
        const double relHand = (l1Hand / 100) / (0.15 + LossParams::kRelativeFloor);
        const double gotRel = planarLoss(pred, gt, rays, rel, raw).item<double>();
        QVERIFY2(std::abs(gotRel - relHand) < 1e-4 * relHand, qPrintable(QString("%1 vs %2").arg(gotRel).arg(relHand)));
        // A correction that does nothing scores 1 (up to the floor); one exactly right 0.
        QVERIFY(std::abs(planarLoss(raw, gt, rays, rel, raw).item<double>() - 0.15 / 0.151) < 1e-5);
        QCOMPARE(planarLoss(gt, gt, rays, rel, raw).item<double>(), 0.0);
        QCOMPARE(lossVariantName(parseLossVariant("relative")), std::string("relative"));
        QVERIFY(!errorOf([&] { planarLoss(pred, gt, rays, rel); }).empty()); // no raw depth
        // Pixel-relative: each pixel's distance over the raw's own there plus the floor.
        LossParams pix;
        pix.variant = LossVariant::PixelRelative;
        const double f = LossParams::kPixelRelativeFloor;
        const double pixHand = (0.1 / (0.3 + f) + 0.2 * std::sqrt(1.25) / (0 + f)) / 2;
        const double gotPix = planarLoss(pred, gt, rays, pix, raw).item<double>();
        QVERIFY2(std::abs(gotPix - pixHand) < 1e-4 * pixHand, qPrintable(QString("%1 vs %2").arg(gotPix).arg(pixHand)));
        QCOMPARE(lossVariantName(parseLossVariant("pixel-relative")), std::string("pixel-relative"));
        QVERIFY(!errorOf([&] { planarLoss(pred, gt, rays, pix, raw.narrow(3, 0, 2)); }).empty()); // wrong size
        // Equal clouds: 0. A batch is the mean of its samples.
        QCOMPARE(planarLoss(gt, gt, rays, {}).item<double>(), 0.0);
        const auto batchPred = torch::cat({pred, gt}, 0), batchGt = torch::cat({gt, gt}, 0);
        QVERIFY(std::abs(planarLoss(batchPred, batchGt, rays, {}).item<double>() - paper / 2) < 1e-4 * paper);
        // The gradient reaches the prediction.
        auto p = pred.clone().requires_grad_(true);
        planarLoss(p, gt, rays, {}).backward();
        QVERIFY(p.grad().abs().sum().item<double>() > 0);
        QCOMPARE(p.grad()[0][0][0][2].item<double>(), 0.0); // masked pixel
        // A prediction exactly right (a residual head's start on a window without floor) has
        // a finite gradient, in both variants: the square roots of zero means do not give NaN.
        for (const LossVariant v : {LossVariant::Paper, LossVariant::Reference, LossVariant::L1, LossVariant::Relative,
                                    LossVariant::PixelRelative}) {
            auto exact = gt.clone().requires_grad_(true);
            LossParams lp;
            lp.variant = v;
            planarLoss(exact, gt, rays, lp, gt).backward(); // raw = gt: the floor keeps it finite
            QVERIFY(torch::isfinite(exact.grad()).all().item<bool>());
        }
        QVERIFY(!errorOf([&] { LossParams bad; bad.scale = -1; planarLoss(pred, gt, rays, bad); }).empty());
    }

    void aFewTrainingStepsLowerTheLoss()
    {
        // Small synthetic frames and their ground truth from the engine.
        const SynthParams sp = smallSynthetic();
        const EngineSample a = engineSample(sp, 0), b = engineSample(sp, 1);
        const auto x = torch::cat({a.input, b.input}, 0), mask = torch::cat({a.mask, b.mask}, 0),
                   y = torch::cat({a.target, b.target}, 0);
        const RayTensors rays = RayTensors::from(*rayTableFor(sp.camera()));
        Fpn model(FpnConfig{18});
        torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(1e-4).weight_decay(4e-5));
        const std::vector<double> losses = adamSteps(model, adam, x, mask, y, rays, 12);
        qInfo("loss over 12 Adam steps (batch 2, 96x64): %.1f -> %.1f", losses.front(), losses.back());
        QVERIFY(std::isfinite(losses.back()));
        QVERIFY2(losses.back() < 0.5 * losses.front(), "the loss did not fall");
    }

    void referenceLayoutDataset()
    {
        // combined_ddd/{train,test} (3-channel 16-bit), depth_gt/{train,test}, camera.json.
        const QString root = tmp_.filePath("ds");
        for (const char* sub : {"combined_ddd/train", "combined_ddd/test", "depth_gt/train", "depth_gt/test"})
            QVERIFY(QDir().mkpath(root + "/" + sub));
        SynthParams sp;
        sp.width = 64;
        sp.height = 64;
        sp.pitchDeg = 10;
        for (int i = 0; i < 3; ++i) {
            const SynthFrame sf = renderSynthFrame(sp, i);
            Frame frame;
            frame.depth = sf.depth;
            frame.camera = sp.camera();
            GroundTruthParams gp;
            gp.looseThresholdM = 0.1;
            gp.minInliers = 50;
            const GroundTruthResult gt = computeGroundTruth(frame, gp);
            cv::Mat ddd;
            cv::merge(std::vector<cv::Mat>{sf.depth, sf.depth, sf.depth}, ddd);
            const QString part = i < 2 ? "train" : "test";
            const QString name = QString("%1.png").arg(i, 5, 10, QChar('0'));
            QVERIFY(cv::imwrite((root + "/combined_ddd/" + part + "/" + name).toStdString(), ddd));
            QVERIFY(cv::imwrite((root + "/depth_gt/" + part + "/" + name).toStdString(), gt.depth));
        }
        ErrorCode code{};
        std::string e = errorOf([&] { loadReferenceDataset(root.toStdString()); }, &code);
        QVERIFY2(e.find("camera.json") != std::string::npos && code == ErrorCode::InvalidInput, e.c_str());
        writeCameraJson((root + "/camera.json").toStdString(), sp.camera());
        const Dataset d = loadReferenceDataset(root.toStdString());
        QCOMPARE(int(d.train.size()), 2);
        QCOMPARE(int(d.validation.size()), 1);
        QCOMPARE(d.train[0].input.size(3), 64);
        TrainParams tp;
        tp.epochs = 1;
        tp.checkpointEvery = 0;
        const auto h = trainModel(d, tp, tmp_.filePath("ds.model").toStdString());
        QCOMPARE(int(h.size()), 1);
        QVERIFY(std::isfinite(h[0].validationLoss) && h[0].validationLoss > 0);
        QCOMPARE(loadModel(tmp_.filePath("ds.model").toStdString()).info.training["dataset"].toObject()["train"].toInt(), 2);
        // A ground truth missing for an input is reported.
        QFile::remove(root + "/depth_gt/test/00002.png");
        e = errorOf([&] { loadReferenceDataset(root.toStdString()); });
        QVERIFY2(e.find("depth_gt/test") != std::string::npos, e.c_str());
    }

    void saveLoadSameOutput()
    {
        Fpn model(FpnConfig{18});
        model->eval();
        ModelInfo info;
        info.fpn.backbone = 18;
        info.training["frames"] = 3;
        const std::string path = tmp_.filePath("m.tofmpi-model").toStdString();
        saveModel(path, model, info);
        const LoadedModel loaded = loadModel(path);
        QCOMPARE(loaded.info.fpn.backbone, 18);
        QCOMPARE(loaded.info.training["frames"].toInt(), 3);
        QVERIFY(!loaded.info.toolVersion.empty());
        cv::Mat depth(48, 64, CV_32FC1, cv::Scalar(1500));
        depth.at<float>(3, 5) = 0; // invalid stays invalid
        Fpn m2 = loaded.model;
        const cv::Mat a = correctDepth(model, depth, "test"), b = correctDepth(m2, depth, "test");
        QCOMPARE(cv::norm(a, b, cv::NORM_INF), 0.0);
        QCOMPARE(a.at<float>(3, 5), 0.f);
        QVERIFY(a.at<float>(10, 10) > 0 && a.at<float>(10, 10) < 1500.f);
    }

    void residualHead()
    {
        // At the start the residual head's output is the input depth (to float rounding of the
        // normalization: under 1e-3 of the frame's maximum).
        torch::manual_seed(5);
        Fpn model(FpnConfig{18, OutputHead::Residual, FpnConfig::kLegacyResidualScale});
        model->eval();
        cv::Mat depth(48, 64, CV_32FC1);
        cv::randu(depth, 500, 4000);
        depth.at<float>(3, 5) = 0;
        const cv::Mat start = correctDepth(model, depth, "test");
        QVERIFY2(cv::norm(start, depth, cv::NORM_INF) < 1e-3 * 4000, "the untrained residual head is not the identity");
        QCOMPARE(start.at<float>(3, 5), 0.f);
        QVERIFY(parameterCount(*model) > parameterCount(*Fpn(FpnConfig{18})));

        // A few steps on one synthetic frame move it towards the ground truth.
        const SynthParams sp = smallSynthetic();
        const EngineSample one = engineSample(sp, 0);
        const auto x = torch::cat({one.input, one.input}, 0), mask = torch::cat({one.mask, one.mask}, 0);
        const auto y = torch::cat({one.target, one.target}, 0);
        const RayTensors rays = RayTensors::from(*rayTableFor(sp.camera()));
        torch::optim::Adam adam(model->parameters(), torch::optim::AdamOptions(3e-4));
        const std::vector<double> losses = adamSteps(model, adam, x, mask, y, rays, 15);
        qInfo("residual head, loss over 15 Adam steps: %.5f -> %.5f", losses.front(), losses.back());
        QVERIFY2(losses.back() < 0.8 * losses.front(), "the loss did not fall");
        model->eval();
        const cv::Mat after = correctDepth(model, depth, "test");

        // The head is in the model file's metadata and comes back with it (a 2 % bound: format 2).
        ModelInfo info;
        info.fpn = FpnConfig{18, OutputHead::Residual, FpnConfig::kLegacyResidualScale};
        const std::string path = tmp_.filePath("residual.tofmpi-model").toStdString();
        saveModel(path, model, info);
        const LoadedModel loaded = loadModel(path);
        QVERIFY(loaded.info.fpn.head == OutputHead::Residual);
        // Written as format 2, which a tofmpi that does not know the head refuses.
        QVERIFY(test::readBytes(path).contains(R"("version":2)"));
        Fpn back = loaded.model;
        QCOMPARE(cv::norm(correctDepth(back, depth, "test"), after, cv::NORM_INF), 0.0);
        QVERIFY(CorrectionModel::load(path).description().find("residual head") != std::string::npos);
        // An unknown head is named.
        torch::serialize::OutputArchive other;
        model->save(other);
        other.write("tofmpi_metadata", c10::IValue(std::string(
            R"({"format":"tofmpi-fpn","version":1,"architecture":"fpn-resnet","backbone":18,"head":"magic","normalization":"input-max"})")));
        const std::string magic = tmp_.filePath("magic-head.tofmpi-model").toStdString();
        other.save_to(magic);
        const std::string e = errorOf([&] { loadModel(magic); });
        QVERIFY2(e.find("magic-head.tofmpi-model") != std::string::npos && e.find("unknown output head") != std::string::npos,
                 e.c_str());
        QVERIFY(!errorOf([] { parseOutputHead("magic"); }).empty());
    }

    void residualBoundIsAModelOption()
    {
        // The head's last layer pushed far into tanh's saturation: every valid pixel is then moved
        // by the bound itself, residualScale x the frame's maximum depth.
        auto saturated = [](double scale) {
            torch::manual_seed(6);
            Fpn fpn(FpnConfig{18, OutputHead::Residual, scale});
            torch::NoGradGuard ng;
            for (auto& p : fpn->named_parameters())
                if (p.key() == "predict2.0.bias")
                    p.value().fill_(20.0);
            fpn->eval();
            return fpn;
        };
        cv::Mat depth(48, 64, CV_32FC1);
        cv::randu(depth, 500, 4000);
        depth.at<float>(4, 7) = 0;
        double maxMm = 0;
        cv::minMaxLoc(depth, nullptr, &maxMm);
        auto shift = [&](Fpn& fpn, double* spread = nullptr) {
            const cv::Mat d = correctDepth(fpn, depth, "test") - depth;
            double lo = 0, hi = 0;
            cv::minMaxLoc(d, &lo, &hi, nullptr, nullptr, depth > 0);
            if (spread)
                *spread = hi - lo;
            return cv::mean(d, depth > 0)[0];
        };
        Fpn narrow = saturated(0.005), wide = saturated(0.08);
        double spread = 0;
        const double narrowMm = shift(narrow, &spread);
        QVERIFY2(std::abs(narrowMm - 0.005 * maxMm) < 0.02 * 0.005 * maxMm, std::to_string(narrowMm).c_str());
        QVERIFY2(spread < 0.01 * narrowMm, std::to_string(spread).c_str());
        const double wideMm = shift(wide);
        QVERIFY2(std::abs(wideMm / narrowMm - 16.0) < 0.2, std::to_string(wideMm).c_str());
        QCOMPARE(correctDepth(narrow, depth, "test").at<float>(4, 7), 0.f); // holes stay holes

        // Stored in the file: a bound other than 2 % is format 4 (an older tofmpi would run it
        // with 2 % and refuses it instead), and it comes back with the same output.
        ModelInfo info;
        info.fpn = narrow->config();
        const std::string path = tmp_.filePath("narrow.tofmpi-model").toStdString();
        saveModel(path, narrow, info);
        const QByteArray bytes = test::readBytes(path);
        QVERIFY(bytes.contains(R"("version":4)") && bytes.contains(R"("residual_scale":0.005)"));
        LoadedModel back = loadModel(path);
        QCOMPARE(back.info.fpn.residualScale, 0.005);
        QVERIFY(std::abs(shift(back.model) - narrowMm) < 1e-3);
        QVERIFY2(CorrectionModel::load(path).description().find("+-0.5 %") != std::string::npos,
                 CorrectionModel::load(path).description().c_str());

        // A file without the key (written before it existed) has the old 2 % bound.
        auto withMetadata = [&](const std::string& name, const std::string& meta) {
            torch::serialize::OutputArchive archive;
            narrow->save(archive);
            archive.write("tofmpi_metadata", c10::IValue(meta));
            const std::string file = tmp_.filePath(QString::fromStdString(name)).toStdString();
            archive.save_to(file);
            return file;
        };
        const std::string head =
            R"({"format":"tofmpi-fpn","version":2,"architecture":"fpn-resnet","backbone":18,"head":"residual","normalization":"input-max")";
        LoadedModel old = loadModel(withMetadata("old.tofmpi-model", head + "}"));
        QCOMPARE(old.info.fpn.residualScale, FpnConfig::kLegacyResidualScale);
        QVERIFY(std::abs(shift(old.model) - 0.02 * maxMm) < 0.02 * 0.02 * maxMm);
        // Bad values are named, with the file.
        for (const char* bad : {R"("residual_scale":0)", R"("residual_scale":0.9)", R"("residual_scale":"wide")"}) {
            const std::string e = errorOf([&] { loadModel(withMetadata("bad-scale.tofmpi-model", head + "," + bad + "}")); });
            QVERIFY2(e.find("bad-scale.tofmpi-model") != std::string::npos && e.find("residual scale") != std::string::npos,
                     e.c_str());
        }
        QVERIFY(!errorOf([] { Fpn(FpnConfig{18, OutputHead::Residual, 0.0}); }).empty());
        QVERIFY(!errorOf([] { Fpn(FpnConfig{18, OutputHead::Residual, std::nan("")}); }).empty());
        TrainParams tp;
        tp.head = OutputHead::Residual;
        tp.residualScale = 0.7;
        QVERIFY(errorOf([&] { tp.validate(); }).find("residual-scale") != std::string::npos);
    }

    void bfloat16FollowsFloat()
    {
        // A residual model whose head corrects by tens of mm (its last layers given weights, as
        // training gives them), on a physically simulated 320x240 frame: bf16 inference must
        // give the float correction to a fraction of a millimetre.
        torch::manual_seed(11);
        Fpn fpn(FpnConfig{18, OutputHead::Residual, FpnConfig::kLegacyResidualScale}); // ~19 mm corrections
        {
            torch::NoGradGuard ng;
            for (auto& p : fpn->named_parameters())
                if (p.key().rfind("predict2", 0) == 0 || p.key().rfind("refine", 0) == 0)
                    p.value().normal_(0, 0.05);
        }
        ModelInfo info;
        info.fpn = fpn->config();
        const std::string path = tmp_.filePath("bf16.tofmpi-model").toStdString();
        saveModel(path, fpn, info);
        CorrectionModel m = CorrectionModel::load(path);
        SynthParams sp;
        sp.width = 320, sp.height = 240, sp.frames = 1, sp.seed = 4242, sp.mpiModel = MpiModel::Physical;
        const SynthFrame sf = renderSynthFrame(sp, 0);
        Frame frame;
        sf.depth.convertTo(frame.depth, CV_32F);
        frame.camera = sp.camera();
        const cv::Mat full = correctFrame(m, frame);
        // Models bf16 cannot serve are refused, saying why (whatever the CPU).
        Fpn ref(FpnConfig{18});
        ModelInfo refInfo;
        refInfo.fpn = ref->config();
        const std::string refPath = tmp_.filePath("bf16-reference.tofmpi-model").toStdString();
        saveModel(refPath, ref, refInfo);
        CorrectionModel r = CorrectionModel::load(refPath);
        const std::string e = errorOf([&] { r.setPrecision(InferencePrecision::BFloat16); });
        QVERIFY2(e.find("residual-head") != std::string::npos, e.c_str());
        QVERIFY(!errorOf([] { parseInferencePrecision("fp16"); }).empty());
        if (!cpuHasNativeBFloat16()) {
            const std::string why = errorOf([&] { m.setPrecision(InferencePrecision::BFloat16); });
            QVERIFY2(why.find("avx512_bf16") != std::string::npos, why.c_str());
            QSKIP("this CPU has no native bfloat16 (avx512_bf16): bf16 inference is refused, as checked");
        }
        m.setPrecision(InferencePrecision::BFloat16);
        QVERIFY2(m.description().find("bf16") != std::string::npos, m.description().c_str());
        const cv::Mat low = correctFrame(m, frame);
        std::vector<double> corr, diff;
        for (int v = 0; v < frame.depth.rows; ++v)
            for (int u = 0; u < frame.depth.cols; ++u) {
                const float d = frame.depth.at<float>(v, u);
                if (d <= 0) {
                    QCOMPARE(low.at<float>(v, u), 0.f); // holes stay holes
                    continue;
                }
                corr.push_back(std::abs(full.at<float>(v, u) - d));
                diff.push_back(std::abs(low.at<float>(v, u) - full.at<float>(v, u)));
            }
        auto pct = [](std::vector<double> x, double q) {
            std::sort(x.begin(), x.end());
            return x[std::size_t(q * double(x.size() - 1))];
        };
        const double meanCorr = std::accumulate(corr.begin(), corr.end(), 0.0) / double(corr.size());
        const double meanDiff = std::accumulate(diff.begin(), diff.end(), 0.0) / double(diff.size());
        qInfo("float correction: mean %.1f mm; bf16 - float: mean %.3f, p99 %.3f, max %.3f mm", meanCorr, meanDiff,
              pct(diff, 0.99), pct(diff, 1.0));
        QVERIFY2(meanCorr > 5, "the model corrects too little for the comparison to mean anything");
        QVERIFY(meanDiff < 0.1);
        QVERIFY(pct(diff, 0.99) < 0.5);
        QVERIFY(pct(diff, 1.0) < 2.0);
        // Back to float: the float output again, exactly.
        m.setPrecision(InferencePrecision::Float32);
        QCOMPARE(cv::norm(correctFrame(m, frame), full, cv::NORM_INF), 0.0);
    }

    void smallFramesTakeTheFastPathWithTheSameOutput()
    {
        // correctDepth runs a 64x48 frame as a batch of two copies (see inference.cpp); the
        // result must be the batch-1 forward's.
        Fpn model(FpnConfig{18});
        model->eval();
        cv::Mat depth(48, 64, CV_32FC1);
        cv::randu(depth, 500, 4000);
        depth.at<float>(7, 9) = 0;
        const cv::Mat fast = correctDepth(model, depth, "test");
        const NormalizedDepth n = normalizeDepth(depth, "test");
        torch::NoGradGuard ng;
        const torch::Tensor direct = (model->forward(n.input) * n.mask * n.scaleMm).contiguous();
        const cv::Mat slow(48, 64, CV_32FC1, direct.data_ptr<float>());
        QVERIFY2(cv::norm(fast, slow, cv::NORM_INF) < 1e-3, "batch-of-two output differs from batch 1");
        QCOMPARE(fast.at<float>(7, 9), 0.f);
    }

    void evaluationMatchesAnIndependentCount()
    {
        Fpn fpn(FpnConfig{18});
        const std::string path = tmp_.filePath("eval.tofmpi-model").toStdString();
        ModelInfo info;
        info.fpn.backbone = 18;
        saveModel(path, fpn, info);
        CorrectionModel model = CorrectionModel::load(path);
        EvalParams p;
        p.synthetic = 3;
        p.width = 96;
        p.height = 72;
        p.seed = 77;
        const EvaluationReport r = evaluateModel(model, p);
        QCOMPARE(int(r.frames.size()), 3);
        QCOMPARE(r.failed, 0);
        // Frame 1 recomputed here: the floor's RMS against the exact geometry, raw and corrected.
        const SynthParams scene = syntheticScenes(setOf(3, 96, 72, 77))[1];
        const SynthFrame sf = renderSynthFrame(scene, 0);
        const cv::Mat corrected = correctDepth(model, sf.depth, sf.ab, "frame 1");
        cv::Mat raw, truth = sf.trueDepthF;
        sf.depth.convertTo(raw, CV_32FC1);
        const cv::Mat floor = (sf.labels == LabelFloor) & (raw > 0) & (truth > 0);
        cv::Mat dr, dc;
        cv::subtract(raw, truth, dr);
        cv::subtract(corrected, truth, dc);
        const int n = cv::countNonZero(floor);
        const double rawRms = cv::norm(dr, cv::NORM_L2, floor) / std::sqrt(double(n));
        const double corRms = cv::norm(dc, cv::NORM_L2, floor) / std::sqrt(double(n));
        const FrameEvaluation& e = r.frames[1];
        QCOMPARE(int(e.pixels), n);
        QVERIFY2(std::abs(e.rawRmsMm - rawRms) < 1e-3, qPrintable(QString("%1 vs %2").arg(e.rawRmsMm).arg(rawRms)));
        QVERIFY(std::abs(e.correctedRmsMm - corRms) < 1e-3);
        // An untrained model is far worse than raw; the ground truth is better than raw.
        QVERIFY(e.correctedRmsMm > e.rawRmsMm);
        QVERIFY(r.meanGroundTruthRmsMm < r.meanRawRmsMm);
        QVERIFY(r.reduction < 0);
        double sum = 0;
        for (const auto& f : r.frames)
            sum += f.rawRmsMm;
        QVERIFY(std::abs(r.meanRawRmsMm - sum / 3) < 1e-9);
        QCOMPARE(int(r.rawCg.n + r.correctedCg.n), 6);
        // Several models on the same frames (each frame made once): every report is the one the
        // model gets on its own.
        Fpn other(FpnConfig{18});
        const std::string otherPath = tmp_.filePath("eval2.tofmpi-model").toStdString();
        saveModel(otherPath, other, info);
        CorrectionModel second = CorrectionModel::load(otherPath);
        const std::vector<EvaluationReport> both2 = evaluateModels({&model, &second}, p);
        const EvaluationReport alone = evaluateModel(second, p);
        QCOMPARE(int(both2.size()), 2);
        for (int k = 0; k < 2; ++k) {
            const EvaluationReport& want = k == 0 ? r : alone;
            QCOMPARE(int(both2[k].frames.size()), 3);
            QCOMPARE(both2[k].meanRawRmsMm, want.meanRawRmsMm);
            QCOMPARE(both2[k].meanGroundTruthRmsMm, want.meanGroundTruthRmsMm);
            QCOMPARE(both2[k].meanCorrectedRmsMm, want.meanCorrectedRmsMm);
            QCOMPARE(both2[k].model, want.model);
            for (int i = 0; i < 3; ++i) {
                QCOMPARE(both2[k].frames[i].correctedRmsMm, want.frames[i].correctedRmsMm);
                QCOMPARE(both2[k].frames[i].correctedCg, want.frames[i].correctedCg);
                QCOMPARE(both2[k].frames[i].correctedWallRmsMm, want.frames[i].correctedWallRmsMm);
            }
        }
        QVERIFY(both2[0].meanCorrectedRmsMm != both2[1].meanCorrectedRmsMm); // two different models
        // A dataset needs its test split; the frames come from one source only.
        EvalParams both = p;
        both.dataset = tmp_.path().toStdString();
        QVERIFY(errorOf([&] { evaluateModel(model, both); }).find("one of the two") != std::string::npos);
        EvalParams none;
        none.dataset = tmp_.filePath("no-such-dataset").toStdString();
        QVERIFY(errorOf([&] { evaluateModel(model, none); }).find("no-such-dataset") != std::string::npos);
    }

    void checkpointsLoadAsModels()
    {
        Dataset d = makeSyntheticDataset(setOf(3, 64, 48, 5));
        TrainParams tp;
        tp.epochs = 1;
        tp.batch = 2;
        tp.checkpointEvery = 0;
        tp.head = OutputHead::Residual;
        tp.residualScale = 0.05;
        const std::string out = tmp_.filePath("ck.tofmpi-model").toStdString();
        trainModel(d, tp, out);
        CorrectionModel m = CorrectionModel::load(out), c = CorrectionModel::load(out + ".ckpt");
        QVERIFY2(c.description().find("checkpoint, epoch 1") != std::string::npos, c.description().c_str());
        QCOMPARE(c.info().fpn.backbone, 18);
        // The residual bound goes with the model and its checkpoint; resuming with another is refused.
        QCOMPARE(m.info().fpn.residualScale, 0.05);
        QCOMPARE(c.info().fpn.residualScale, 0.05);
        // Its format is renamed, so that a tofmpi from before the option refuses it.
        QVERIFY(test::readBytes(out + ".ckpt").contains("tofmpi-checkpoint-2"));
        TrainParams other = tp;
        other.epochs = 2;
        other.residualScale = 0.08;
        const std::string mismatch = errorOf([&] { trainModel(d, other, out, out + ".ckpt"); });
        QVERIFY2(mismatch.find("--residual-scale") != std::string::npos, mismatch.c_str());
        cv::Mat depth(48, 64, CV_32FC1, cv::Scalar(2000));
        QCOMPARE(cv::norm(correctDepth(m, depth, {}, "t"), correctDepth(c, depth, {}, "t"), cv::NORM_INF), 0.0);
        // A checkpoint whose metadata is not a checkpoint's is reported, naming the file.
        torch::serialize::OutputArchive bad;
        bad.write("tofmpi_checkpoint", c10::IValue(std::string(R"({"format":"other"})")));
        const std::string badPath = tmp_.filePath("bad.ckpt").toStdString();
        bad.save_to(badPath);
        const std::string e = errorOf([&] { CorrectionModel::load(badPath); });
        QVERIFY2(e.find("bad.ckpt") != std::string::npos && e.find("checkpoint") != std::string::npos, e.c_str());
    }

    void badModelFilesAreReported()
    {
        ErrorCode code{};
        const std::string missing = tmp_.filePath("none.tofmpi-model").toStdString();
        QVERIFY(errorOf([&] { loadModel(missing); }, &code).find("none.tofmpi-model") != std::string::npos);
        QCOMPARE(code, ErrorCode::InvalidInput);
        const std::string junk = tmp_.filePath("junk.bin").toStdString();
        test::writeBytes(junk, QByteArray(4096, 'x'));
        std::string e = errorOf([&] { loadModel(junk); }, &code);
        QVERIFY2(e.find("junk.bin") != std::string::npos && e.find("not a tofmpi model") != std::string::npos, e.c_str());
        // Truncated model file.
        Fpn model(FpnConfig{18});
        const std::string good = tmp_.filePath("good.tofmpi-model").toStdString();
        saveModel(good, model, ModelInfo{});
        const QByteArray bytes = test::readBytes(good);
        const std::string cut = tmp_.filePath("cut.tofmpi-model").toStdString();
        test::writeBytes(cut, bytes.left(bytes.size() / 2));
        e = errorOf([&] { loadModel(cut); }, &code);
        QVERIFY2(e.find("cut.tofmpi-model") != std::string::npos, e.c_str());
        QCOMPARE(code, ErrorCode::InvalidInput);
        // Metadata that says resnet34 over resnet18 weights.
        torch::serialize::OutputArchive archive;
        model->save(archive);
        archive.write("tofmpi_metadata", c10::IValue(std::string(
            R"({"format":"tofmpi-fpn","version":1,"architecture":"fpn-resnet","backbone":34,"normalization":"input-max"})")));
        const std::string lie = tmp_.filePath("lie.tofmpi-model").toStdString();
        archive.save_to(lie);
        e = errorOf([&] { loadModel(lie); }, &code);
        QVERIFY2(e.find("do not fit a resnet34") != std::string::npos, e.c_str());
        // Newer format.
        torch::serialize::OutputArchive newer;
        model->save(newer);
        newer.write("tofmpi_metadata", c10::IValue(std::string(
            R"({"format":"tofmpi-fpn","version":9,"architecture":"fpn-resnet","backbone":18,"normalization":"input-max"})")));
        const std::string future = tmp_.filePath("future.tofmpi-model").toStdString();
        newer.save_to(future);
        e = errorOf([&] { loadModel(future); }, &code);
        QVERIFY2(e.find("newer tofmpi") != std::string::npos, e.c_str());
        // A frame without valid depth.
        QVERIFY(errorOf([&] { correctDepth(model, cv::Mat(8, 8, CV_32FC1, cv::Scalar(0)), "frame 3"); })
                    .find("frame 3") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestModel)
#include "test_model.moc"
