// The residual head's depth-guided upsampling (fpn.h): a pixel takes the coarse correction of
// the cells of its own depth, not of a box or wall across a depth step; on smooth depth it is
// bilinear; at a concave corner (no depth step) the depth's gradient separates the two sides.
// It is a model option stored in model files and checkpoints (format 6, tofmpi-checkpoint-4),
// refused by an older tofmpi and checked when a training is resumed; the first depth-guided
// head's files (format 5, tofmpi-checkpoint-3) are refused.

#include "model/fpn.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "model/training.h"

#include "support/test_support.h"

#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cmath>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace F = torch::nn::functional;

namespace {

torch::Tensor bilinear(const torch::Tensor& coarse)
{
    return F::interpolate(coarse, F::InterpolateFuncOptions()
                                      .size(std::vector<std::int64_t>{coarse.size(2) * 4, coarse.size(3) * 4})
                                      .mode(torch::kBilinear)
                                      .align_corners(false));
}

double valueAt(const torch::Tensor& t, std::int64_t v, std::int64_t u) { return t[0][0][v][u].item<double>(); }

} // namespace

class TestModelGuided : public QObject {
    Q_OBJECT
    QTemporaryDir tmp_;

private Q_SLOTS:
    void smoothDepthIsBilinear()
    {
        // Depth without a step (a tilted plane, 1 % across the image): away from the border
        // (where bilinear clamps and the guided one renormalizes) the two agree.
        torch::manual_seed(3);
        const auto coarse = torch::rand({1, 2, 6, 8});
        const auto ramp = torch::linspace(0.5, 0.505, 32).view({1, 1, 1, 32}).expand({1, 1, 24, 32}).contiguous();
        const auto guided = depthGuidedUpsample(coarse, ramp), plain = bilinear(coarse);
        QCOMPARE(guided.sizes(), plain.sizes());
        const double diff = (guided - plain).slice(2, 2, 22).slice(3, 2, 30).abs().max().item<double>();
        QVERIFY2(diff < 2e-3, std::to_string(diff).c_str());
    }

    void aDepthStepKeepsEachSidesCorrection()
    {
        // A box (0.3) before a wall (0.9); the step at column 10 cuts the cells of columns 8-11.
        // The coarse correction is +1 on the box's cells and -1 on the wall's (0 on the cut one).
        const std::int64_t h = 16, w = 24;
        auto depth = torch::full({1, 1, h, w}, 0.9f);
        depth.slice(3, 0, 10).fill_(0.3f);
        auto coarse = torch::full({1, 1, h / 4, w / 4}, -1.0f);
        coarse.slice(3, 0, 2).fill_(1.0f);
        coarse.slice(3, 2, 3).fill_(0.0f);
        const auto guided = depthGuidedUpsample(coarse, depth), plain = bilinear(coarse);
        for (std::int64_t v = 2; v < h - 2; ++v) {
            // Columns 7 and 9 (box) and 12 (wall): the bilinear value mixes in the other side's
            // (or the cut cell's) correction; the guided one keeps its own side's.
            QVERIFY2(std::abs(valueAt(guided, v, 7) - 1) < 1e-3 && std::abs(valueAt(plain, v, 7) - 1) > 0.1,
                     qPrintable(QString("%1 %2").arg(valueAt(guided, v, 7)).arg(valueAt(plain, v, 7))));
            QVERIFY2(std::abs(valueAt(guided, v, 9) - 1) < 1e-3 && std::abs(valueAt(plain, v, 9) - 1) > 0.5,
                     qPrintable(QString("%1 %2").arg(valueAt(guided, v, 9)).arg(valueAt(plain, v, 9))));
            QVERIFY2(std::abs(valueAt(guided, v, 12) + 1) < 1e-3 && std::abs(valueAt(plain, v, 12) + 1) > 0.1,
                     qPrintable(QString("%1 %2").arg(valueAt(guided, v, 12)).arg(valueAt(plain, v, 12))));
        }
        // A pixel without depth, and cells without any, still get a finite value.
        depth.slice(2, 0, 4).slice(3, 20, 24).fill_(0);
        const auto holes = depthGuidedUpsample(coarse, depth);
        QVERIFY(torch::isfinite(holes).all().item<bool>());
        QVERIFY(std::abs(valueAt(holes, 3, 21) + 1) < 1e-3); // the cells around it are all the wall's
        // Sizes that do not fit are refused.
        QVERIFY_THROWS_EXCEPTION(c10::Error, depthGuidedUpsample(coarse, depth, {}));
        QVERIFY_THROWS_EXCEPTION(c10::Error, depthGuidedUpsample(coarse, depth.slice(2, 0, 12)));
    }

    void aConcaveCornerKeepsEachSidesCorrection()
    {
        // A wall (depth 0.5, rows 0-23) on a floor that comes 1 % nearer each row (rows 24-47),
        // no depth step between them (1.5 kGradientSigma; a 320x240 room's floor ~0.9). The
        // coarse correction is -1 on the wall's cells and +1 on the floor's.
        const std::int64_t h = 48, w = 192;
        auto depth = torch::full({1, 1, h, w}, 0.5f);
        const auto rows = torch::arange(24, h, torch::kFloat).view({1, 1, h - 24, 1});
        depth.slice(2, 24, h).copy_((0.5 * torch::pow(0.99, rows - 23.5)).expand({1, 1, h - 24, w}));
        auto coarse = torch::full({1, 1, h / 4, w / 4}, -1.0f);
        coarse.slice(2, 6, h / 4).fill_(1.0f);
        // The gradient: known and near 0 on the wall, -1.5 units on the floor, unknown at the border.
        const auto g = relativeGradient(depth);
        QVERIFY(std::abs(valueAt(g.gy, 10, 50)) < 1e-3 && std::abs(valueAt(g.gy, 40, 50) + 1.50) < 0.02);
        QVERIFY(valueAt(g.reliable, 10, 50) == 1 && valueAt(g.reliable, 40, 50) == 1 && valueAt(g.reliable, 0, 50) == 0);
        // Per pixel: a training crop's gradient is the whole frame's.
        const auto crop = relativeGradient(depth.slice(3, 0, 64).contiguous());
        QVERIFY((crop.gy.slice(3, 1, 63) - g.gy.slice(3, 1, 63)).abs().max().item<double>() < 1e-5);
        const auto guided = depthGuidedUpsample(coarse, depth), plain = bilinear(coarse);
        // Guided by the depth alone (the gradient unknown everywhere): the floor's cells, 2-4 %
        // nearer than the wall, still weigh much of the wall's.
        const auto none = torch::zeros_like(depth);
        const auto depthOnly = depthGuidedUpsample(coarse, depth, {none, none, none});
        // Two rows each side of the corner: bilinear hands them a quarter to three quarters of
        // the other side's correction. The rows whose 3x3 window spans the kink (23, 24) have
        // a gradient between the two, and keep part of it.
        for (const std::int64_t v : {22, 23, 24, 25}) {
            const double want = v < 24 ? -1 : 1;
            const double errGuided = std::abs(valueAt(guided, v, 96) - want);
            const double errPlain = std::abs(valueAt(plain, v, 96) - want);
            const double errDepth = std::abs(valueAt(depthOnly, v, 96) - want);
            qInfo("row %lld: guided %.3f, by the depth alone %.3f, bilinear %.3f", (long long)v,
                  valueAt(guided, v, 96), valueAt(depthOnly, v, 96), valueAt(plain, v, 96));
            const bool kink = v == 23 || v == 24;
            QVERIFY2(errGuided < (kink ? 0.75 : 0.25) * errPlain && errGuided < 0.8 * errDepth,
                     qPrintable(QString("row %1").arg(v)));
        }
        QVERIFY_THROWS_EXCEPTION(c10::Error, relativeGradient(depth.squeeze(0)));
    }

    void theRefinementStaysOffDepthSteps()
    {
        // The coarse correction zero (untrained), the refinement given random weights: what
        // moves a pixel is the refinement alone. Beside a depth step (a box 30 % nearer than the
        // wall) the bilinear head's refinement, fed the step's detail, moves pixels far; the
        // depth-guided head's leaves them, and still acts on the smooth, noisy wall.
        auto withRefinement = [](Upsampling u) {
            torch::manual_seed(21);
            Fpn fpn(FpnConfig{18, OutputHead::Residual, 0.08, u});
            torch::NoGradGuard ng;
            for (auto& p : fpn->named_parameters())
                if (p.key().rfind("refine", 0) == 0)
                    p.value().normal_(0, 0.05);
            fpn->eval();
            return fpn;
        };
        cv::Mat depth(64, 96, CV_32FC1);
        cv::randn(depth, 3000, 6); // a wall at 3 m with 6 mm noise
        depth(cv::Rect(0, 0, 41, 64)) -= 900; // a box before it, its edge at column 40
        Fpn plain = withRefinement(Upsampling::Bilinear), guided = withRefinement(Upsampling::DepthGuided);
        const cv::Mat movedPlain = cv::abs(correctDepth(plain, depth, "t") - depth);
        const cv::Mat movedGuided = cv::abs(correctDepth(guided, depth, "t") - depth);
        // step: every pixel whose refinement (its 7x7 field of 5x5 windows) reaches across the edge
        const cv::Rect step(36, 4, 10, 56), wall(60, 4, 30, 56);
        double plainStep = 0, guidedStep = 0;
        cv::minMaxLoc(movedPlain(step), nullptr, &plainStep);
        cv::minMaxLoc(movedGuided(step), nullptr, &guidedStep);
        const double guidedWall = cv::mean(movedGuided(wall))[0];
        qInfo("largest move beside the step: bilinear %.1f mm, depth-guided %.2f mm; depth-guided on the wall %.2f mm",
              plainStep, guidedStep, guidedWall);
        QVERIFY2(plainStep > 20, std::to_string(plainStep).c_str()); // the case the head is for
        QVERIFY2(guidedStep < 0.05 * plainStep, std::to_string(guidedStep).c_str());
        QVERIFY2(guidedWall > 0.1, std::to_string(guidedWall).c_str()); // not switched off everywhere
    }

    void storedInModelsAndCheckpoints()
    {
        // A residual model with the option: an untrained one returns its input (zero-initialized
        // last layers), the file is format 6 with the key, and it comes back guided.
        FpnConfig cfg{18, OutputHead::Residual, 0.08, Upsampling::DepthGuided};
        Fpn fpn(cfg);
        fpn->eval();
        cv::Mat depth(48, 64, CV_32FC1);
        cv::randu(depth, 500, 4000);
        QVERIFY(cv::norm(correctDepth(fpn, depth, "t"), depth, cv::NORM_INF) < 1e-3);
        ModelInfo info;
        info.fpn = fpn->config();
        const std::string path = tmp_.filePath("guided.tofmpi-model").toStdString();
        saveModel(path, fpn, info);
        const QByteArray bytes = test::readBytes(path);
        QVERIFY(bytes.contains(R"("version":6)") && bytes.contains(R"("upsampling":"depth-guided")"));
        CorrectionModel m = CorrectionModel::load(path);
        QVERIFY(m.info().fpn.isGuided());
        QVERIFY2(m.description().find("depth-guided") != std::string::npos, m.description().c_str());
        // A bilinear model's file is unchanged (format 4, no key).
        Fpn plain(FpnConfig{18, OutputHead::Residual, 0.08});
        ModelInfo pi;
        pi.fpn = plain->config();
        const std::string plainPath = tmp_.filePath("plain.tofmpi-model").toStdString();
        saveModel(plainPath, plain, pi);
        QVERIFY(test::readBytes(plainPath).contains(R"("version":4)") &&
                !test::readBytes(plainPath).contains("upsampling"));
        QVERIFY(!CorrectionModel::load(plainPath).info().fpn.isGuided());
        QCOMPARE(parseUpsampling("depth-guided"), Upsampling::DepthGuided);
        QVERIFY(!errorOf([] { parseUpsampling("nearest"); }).empty());
        // The first depth-guided head's files (format 5, checkpoint 3) are refused, not run with
        // today's head.
        const std::string first = errorOf([] {
            parseModelMetadata(R"({"format":"tofmpi-fpn","version":5,"architecture":"fpn-resnet","backbone":18,)"
                               R"("head":"residual","residual_scale":0.08,"upsampling":"depth-guided",)"
                               R"("input":"depth+ab","normalization":"input-max"})",
                               "old.tofmpi-model", ModelInfo::kFormatVersion);
        });
        QVERIFY2(first.find("old.tofmpi-model") != std::string::npos && first.find("earlier") != std::string::npos,
                 first.c_str());
        const std::string firstCkpt = errorOf([] {
            parseCheckpointMetadata(R"({"format":"tofmpi-checkpoint-3","backbone":18,"head":"residual",)"
                                    R"("residual_scale":0.08,"upsampling":"depth-guided","epochs_done":3})",
                                    "old.ckpt");
        });
        QVERIFY2(firstCkpt.find("old.ckpt") != std::string::npos && firstCkpt.find("earlier") != std::string::npos,
                 firstCkpt.c_str());

        // Training writes it into the checkpoint (a renamed format), and resuming with the
        // other upsampling is refused, naming the option.
        SyntheticSetParams set;
        set.count = 3, set.width = 64, set.height = 48, set.seed = 5;
        Dataset d = makeSyntheticDataset(set);
        TrainParams tp;
        tp.epochs = 1;
        tp.checkpointEvery = 0;
        tp.head = OutputHead::Residual;
        tp.upsampling = Upsampling::DepthGuided;
        const std::string out = tmp_.filePath("g.tofmpi-model").toStdString();
        trainModel(d, tp, out);
        QVERIFY(test::readBytes(out + ".ckpt").contains("tofmpi-checkpoint-4"));
        QVERIFY(CorrectionModel::load(out + ".ckpt").info().fpn.isGuided());
        QVERIFY(CorrectionModel::load(out).info().fpn.isGuided());
        TrainParams other = tp;
        other.epochs = 2;
        other.upsampling = Upsampling::Bilinear;
        const std::string mismatch = errorOf([&] { trainModel(d, other, out, out + ".ckpt"); });
        QVERIFY2(mismatch.find("--upsampling") != std::string::npos, mismatch.c_str());
    }
};

QTEST_GUILESS_MAIN(TestModelGuided)
#include "test_model_guided.moc"
