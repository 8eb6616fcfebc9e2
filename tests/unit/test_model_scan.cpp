// The model scan of a reviewed recording (review/model_scan.h): a correction's error against
// each frame's ground truth, measured on known corrections (the ground truth itself, the raw
// depth, the ground truth shifted by a known offset); failures name the frame and do not stop
// the scan; cancelling stops it; stale errors (other parameters) are found and only they are
// measured again; the errors go through the project file, a broken one is refused naming it.

#include "batch/accept_rule.h"
#include "batch/batch_gt.h"
#include "common/error.h"
#include "common/files.h"
#include "groundtruth/groundtruth.h"
#include "io/recording.h"
#include "review/model_scan.h"
#include "review/project.h"
#include "support/test_support.h"
#include "synth/synth.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <opencv2/core.hpp>

#include <cmath>
#include <algorithm>
#include <map>

using namespace tofmpi;
using tofmpi::test::errorOf;

namespace {
cv::Mat groundTruthMm(const GroundTruthResult& gt)
{
    cv::Mat f;
    gt.depth.convertTo(f, CV_32F);
    return f;
}
} // namespace

class TestModelScan : public QObject {
    Q_OBJECT

    QTemporaryDir tmp_;
    std::string rec_;

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(tmp_.isValid());
        SynthParams sp;
        sp.frames = 4;
        sp.width = 240;
        sp.height = 180;
        sp.seed = 58213;
        sp.mpiAmplitudeMm = 40;
        rec_ = tmp_.filePath("room.bin").toStdString();
        synthesizeRecording(rec_, sp);
    }

    void knownCorrectionsMeasureWhatTheyAre()
    {
        const auto rec = openRecording(rec_);
        const Frame frame = rec->readFrame(1);
        const GroundTruthResult gt = computeGroundTruth(frame, GroundTruthParams{});
        QVERIFY(gt.floorPixels > 1000);

        // The ground truth itself: no error anywhere.
        ModelError e = measureModelError(frame, gt, groundTruthMm(gt), "m");
        QVERIFY2(e.valid, e.error.c_str());
        QCOMPARE(e.floorRmsMm, 0.0);
        QCOMPARE(e.rmsMm, 0.0);
        QVERIFY(e.rawFloorRmsMm > 1.0); // the synthetic multipath is there to remove
        QCOMPARE(e.paramsHash, paramsFingerprint(gt.params));
        QCOMPARE(e.model, std::string("m"));

        // The raw depth: the floor's error is the raw one.
        e = measureModelError(frame, gt, frame.depth.clone(), "m");
        QVERIFY(e.valid);
        QCOMPARE(e.floorRmsMm, e.rawFloorRmsMm);
        QVERIFY(e.rmsMm > 0 && e.rmsMm < e.floorRmsMm); // off the floor raw and ground truth agree

        // The ground truth 3 mm farther wherever it is valid: 3 mm RMS on the floor and overall.
        cv::Mat shifted = groundTruthMm(gt);
        shifted.setTo(0, gt.depth == 0);
        cv::add(shifted, 3.0f, shifted, gt.depth > 0);
        e = measureModelError(frame, gt, shifted, "m");
        QVERIFY(e.valid);
        QVERIFY(std::abs(e.floorRmsMm - 3.0) < 1e-9);
        QVERIFY(std::abs(e.rmsMm - 3.0) < 1e-9);
        QCOMPARE(e.floorPixels, std::size_t(cv::countNonZero(gt.floorMask & (gt.depth > 0) & (frame.depth > 0))));

        // Pixels the correction leaves invalid are not counted; none left: an error, not a 0.
        cv::Mat holes = groundTruthMm(gt);
        holes.rowRange(0, holes.rows / 2).setTo(0);
        const ModelError half = measureModelError(frame, gt, holes, "m");
        QVERIFY(half.valid && half.pixels < e.pixels);
        const ModelError none = measureModelError(frame, gt, cv::Mat::zeros(frame.depth.size(), CV_32F), "m");
        QVERIFY(!none.valid);
        QVERIFY2(none.error.find("frame 1") != std::string::npos, none.error.c_str());
        const ModelError wrongSize = measureModelError(frame, gt, cv::Mat::zeros(10, 10, CV_32F), "m");
        QVERIFY(!wrongSize.valid);
        QVERIFY2(wrongSize.error.find("10x10") != std::string::npos, wrongSize.error.c_str());
    }

    void scanMeasuresEveryFrameAndKeepsGoing()
    {
        const auto rec = openRecording(rec_);
        ReviewProject project = ReviewProject::openOrCreate(rec_, rec->frameCount());
        ModelScanParams p;
        p.model = "0123456789abcdef";
        p.items = modelScanItems(project, p.model);
        QCOMPARE(int(p.items.size()), rec->frameCount());
        // A model that adds 2 mm, and fails on frame 2.
        auto correct = [](const Frame& f) -> cv::Mat {
            if (f.index == 2)
                throw Error(ErrorCode::InvalidInput, "the model's input has no valid AB");
            cv::Mat out = f.depth + 2.0f;
            out.setTo(0, f.depth <= 0);
            return out;
        };
        std::map<int, ModelError> got;
        const ModelScanReport r = scanModelErrors(*rec, p, correct, [&](int f, const ModelError& e) { got[f] = e; });
        QCOMPARE(r.measured, 3);
        QCOMPARE(r.failed, 1);
        QVERIFY(!r.cancelled);
        QCOMPARE(int(got.size()), 4);
        QVERIFY(!got[2].valid);
        QVERIFY2(got[2].error.find("room.bin: frame 2") != std::string::npos, got[2].error.c_str());
        QVERIFY2(got[2].error.find("no valid AB") != std::string::npos, got[2].error.c_str());
        for (int f : {0, 1, 3}) {
            QVERIFY2(got[f].valid, got[f].error.c_str());
            // Raw + 2 mm against the ground truth, computed here on its own.
            const Frame frame = rec->readFrame(f);
            const GroundTruthResult gt = computeGroundTruth(frame, project.paramsFor(f));
            double sum = 0;
            std::size_t n = 0;
            for (int y = 0; y < frame.height(); ++y)
                for (int x = 0; x < frame.width(); ++x) {
                    const float raw = frame.depth.at<float>(y, x);
                    const auto g = gt.depth.at<std::uint16_t>(y, x);
                    if (gt.floorMask.at<std::uint8_t>(y, x) && raw > 0 && g > 0) {
                        sum += (raw + 2.0 - g) * (raw + 2.0 - g);
                        ++n;
                    }
                }
            QCOMPARE(got[f].floorPixels, n);
            QVERIFY(std::abs(got[f].floorRmsMm - std::sqrt(sum / double(n))) < 1e-6);
            QCOMPARE(got[f].paramsHash, project.paramsFingerprintFor(f));
            project.setModelError(f, got[f]);
        }
        project.setModelError(2, got[2]);
        QVERIFY(modelScanItems(project, p.model).empty());
        QCOMPARE(int(modelScanItems(project, "another model").size()), 4);

        // New parameters on frame 3: only it is measured again.
        GroundTruthParams other = project.defaults();
        other.tightThresholdM = 0.009;
        project.setParams({3}, other);
        QVERIFY(currentModelError(project, 3, p.model) == nullptr);
        QVERIFY(modelErrorOf(project, 3, p.model) != nullptr); // kept, shown stale
        const std::vector<QualityScanItem> stale = modelScanItems(project, p.model);
        QCOMPARE(int(stale.size()), 1);
        QCOMPARE(stale[0].frame, 3);

        // Cancelled before it starts: nothing measured.
        int calls = 0;
        const ModelScanReport c = scanModelErrors(*rec, p, correct, [&](int, const ModelError&) { ++calls; },
                                                  [] { return true; });
        QVERIFY(c.cancelled);
        QCOMPARE(calls, 0);
        // Bad parameters are refused, naming them.
        ModelScanParams bad = p;
        bad.items.push_back({99, {}});
        QVERIFY(errorOf([&] { scanModelErrors(*rec, bad, correct, {}); }).find("frame 99") != std::string::npos);
        bad = p;
        bad.model.clear();
        QVERIFY(errorOf([&] { scanModelErrors(*rec, bad, correct, {}); }).find("fingerprint") != std::string::npos);
    }

    void errorsGoThroughTheProjectFile()
    {
        const auto rec = openRecording(rec_);
        const std::string path = tmp_.filePath("errors.tofmpi.json").toStdString();
        {
            ReviewProject project = ReviewProject::openOrCreate(rec_, rec->frameCount(), {}, path);
            for (int k = 0; k < 6; ++k) { // more models than are kept: the oldest go
                ModelError e;
                e.model = "model" + std::to_string(k);
                e.paramsHash = project.paramsFingerprintFor(0);
                e.valid = k != 5;
                e.error = k == 5 ? "frame 0: failed" : "";
                e.floorPixels = 1000 + std::size_t(k);
                e.pixels = 5000;
                e.floorRmsMm = 1.5 + k;
                e.rawFloorRmsMm = 7.25;
                e.rmsMm = 0.75;
                e.ms = 120;
                project.setModelError(0, e);
            }
            ModelError again = *modelErrorOf(project, 0, "model3");
            again.floorRmsMm = 0.5;
            project.setModelError(0, again); // replaces, and becomes the newest
            QVERIFY(project.dirty());
            project.save();
        }
        const ReviewProject back = ReviewProject::load(path);
        const std::vector<ModelError>& kept = back.frame(0).modelErrors;
        QCOMPARE(int(kept.size()), int(FrameReview::kMaxModelErrors));
        QCOMPARE(kept.back().model, std::string("model3"));
        QCOMPARE(kept.back().floorRmsMm, 0.5);
        QVERIFY(modelErrorOf(back, 0, "model0") == nullptr && modelErrorOf(back, 0, "model1") == nullptr);
        const ModelError* failed = currentModelError(back, 0, "model5");
        QVERIFY(failed && !failed->valid && failed->error == "frame 0: failed");
        const ModelError* m4 = modelErrorOf(back, 0, "model4");
        QVERIFY(m4 && m4->valid && m4->floorPixels == 1004 && m4->rawFloorRmsMm == 7.25 && m4->rmsMm == 0.75);
        QVERIFY(back.frame(1).modelErrors.empty());

        // A broken entry: refused, naming the file, the frame and the field.
        QFile f(QString::fromStdString(path));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        QJsonArray frames = root["frames"].toArray();
        // More entries than are kept (written by hand): the newest are read, the project opens.
        {
            QJsonObject g0 = frames[0].toObject();
            QJsonArray many = g0["model_errors"].toArray();
            QJsonObject extra = many[0].toObject();
            extra["model"] = "written-last";
            many.append(extra);
            g0["model_errors"] = many;
            QJsonArray fs = frames;
            fs[0] = g0;
            QJsonObject r = root;
            r["frames"] = fs;
            const std::string manyPath = tmp_.filePath("many.tofmpi.json").toStdString();
            writeFileAtomically(manyPath, QJsonDocument(r).toJson());
            const ReviewProject m = ReviewProject::load(manyPath);
            QCOMPARE(int(m.frame(0).modelErrors.size()), int(FrameReview::kMaxModelErrors));
            QCOMPARE(m.frame(0).modelErrors.back().model, std::string("written-last"));
        }
        QJsonObject f0 = frames[0].toObject();
        QJsonArray errors = f0["model_errors"].toArray();
        QJsonObject e0 = errors[0].toObject();
        e0["floor_pixels"] = -3;
        errors[0] = e0;
        f0["model_errors"] = errors;
        frames[0] = f0;
        root["frames"] = frames;
        const std::string broken = tmp_.filePath("broken.tofmpi.json").toStdString();
        writeFileAtomically(broken, QJsonDocument(root).toJson());
        const std::string message = errorOf([&] { ReviewProject::load(broken); });
        QVERIFY2(message.find("broken.tofmpi.json") != std::string::npos, message.c_str());
        QVERIFY2(message.find("model_errors") != std::string::npos, message.c_str());
        QVERIFY2(message.find("floor_pixels") != std::string::npos, message.c_str());
    }

    void rulesJudgeTheModelsError()
    {
        ResultSummary s;
        s.valid = true;
        s.validPoints = 1000;
        s.tightInliers = 500;
        ModelError e;
        e.model = "k";
        e.valid = true;
        e.floorRmsMm = 4.5;
        e.rawFloorRmsMm = 9.0;
        e.rmsMm = 2.0;
        const AcceptRule rule = parseAcceptRule("model_floor_rms_mm > 4 && model_raw_floor_rms_mm >= 9 && inlier_fraction > 0.4");
        QVERIFY(rule.usesModel());
        QVERIFY(!parseAcceptRule("inlier_fraction > 0.4").usesModel());
        QVERIFY(rule.accepts(s, nullptr, &e));
        std::string why;
        e.floorRmsMm = 3.9;
        QVERIFY(!rule.accepts(s, &why, &e));
        QVERIFY2(why.find("model_floor_rms_mm = 3.9") != std::string::npos, why.c_str());
        QVERIFY(!rule.accepts(s, &why)); // no model error: the model clause does not hold, and says why
        QVERIFY2(why.find("no error of the model") != std::string::npos, why.c_str());
        ModelError failed = e;
        failed.valid = false;
        failed.error = "frame 3: no floor pixel";
        QVERIFY(!rule.accepts(s, &why, &failed));
        QVERIFY2(why.find("frame 3: no floor pixel") != std::string::npos, why.c_str());
        QVERIFY(parseAcceptRule("model_rms_mm < 2.5").accepts(s, nullptr, &e));
        const std::vector<std::string> all = acceptRuleNames(), plain = acceptRuleNames(false);
        QVERIFY(std::count(all.begin(), all.end(), "model_rms_mm") == 1);
        QVERIFY(std::count(plain.begin(), plain.end(), "model_rms_mm") == 0);

        // In a project: only the frame's current error of that model counts.
        const auto rec = openRecording(rec_);
        ReviewProject project = ReviewProject::openOrCreate(rec_, rec->frameCount(), {},
                                                            tmp_.filePath("rules.tofmpi.json").toStdString());
        ResultSummary current = s;
        current.paramsHash = project.paramsFingerprintFor(0);
        project.setSummary(0, current);
        e.floorRmsMm = 5;
        e.paramsHash = project.paramsFingerprintFor(0);
        project.setModelError(0, e);
        const AcceptRule r = parseAcceptRule("model_floor_rms_mm > 4");
        QVERIFY(r.acceptsFrame(project, 0, nullptr, "k"));
        QVERIFY(!r.acceptsFrame(project, 0, nullptr, "other"));
        GroundTruthParams other = project.defaults();
        other.tightThresholdM = 0.011;
        project.setParams({0}, other);
        current.paramsHash = project.paramsFingerprintFor(0);
        project.setSummary(0, current); // a current summary, but the model's error is stale
        QVERIFY(!r.acceptsFrame(project, 0, &why, "k"));

        // batch-gt runs no model: such a rule is refused before anything runs.
        BatchGtParams b;
        b.recordings = {rec_};
        b.outDir = tmp_.filePath("out").toStdString();
        b.rule = r;
        QVERIFY(errorOf([&] { b.validate(); }).find("model") != std::string::npos);
    }

    void fingerprintFollowsTheFile()
    {
        const std::string a = tmp_.filePath("a.model").toStdString(), b = tmp_.filePath("b.model").toStdString();
        writeFileAtomically(a, QByteArray(5000, 'x'));
        writeFileAtomically(b, QByteArray(5000, 'y'));
        QCOMPARE(modelFingerprint(a).size(), std::size_t(16));
        QCOMPARE(modelFingerprint(a), modelFingerprint(a));
        QVERIFY(modelFingerprint(a) != modelFingerprint(b));
        const std::string missing = tmp_.filePath("none.model").toStdString();
        QVERIFY(errorOf([&] { modelFingerprint(missing); }).find("none.model") != std::string::npos);
        QCOMPARE(modelErrorKey("0123456789abcdef", false), std::string("0123456789abcdef"));
        QCOMPARE(modelErrorKey("0123456789abcdef", true), std::string("0123456789abcdef:bf16"));
    }
};

QTEST_GUILESS_MAIN(TestModelScan)
#include "test_model_scan.moc"
