// tofmpi eval --model M --review REC: the models' error against the ground truth of every frame
// of a reviewed recording (review/model_scan.h), kept in its review project as the studio's
// Model column, with a summary per model and the frames where it is farthest from the ground truth.

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/progress.h"
#include "batch/batch_run.h"

#include "common/error.h"
#include "common/frame_range.h"
#include "io/recording.h"
#include "model/inference.h"
#include "model/model_file.h"
#include "review/model_scan.h"
#include "review/project.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace tofmpi::cli {

namespace {
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }
} // namespace

int runEvalReview(const Args& a, std::vector<CorrectionModel>& models, const std::vector<std::string>& names,
                  const std::vector<std::string>& fingerprints)
{
    for (const char* other : {"synthetic", "dataset", "out"})
        if (a.has(other))
            throwUsageError(std::string("tofmpi eval: --review does not go with --") + other);
    const std::string file = a.str("review");
    const auto rec = openForCli(file, a);
    std::string note;
    const std::string projectPath = a.has("project") ? a.str("project") : reviewProjectPathFor(file, &note);
    if (!note.empty())
        std::cerr << "note: " << note << "\n";
    ReviewProject project = ReviewProject::openOrCreate(file, rec->frameCount(), GroundTruthParams{}, projectPath);
    if (!project.recordingCheck().matches)
        throwInputError(project.path(), project.recordingCheck().message +
                                            "; --review would keep the model's error on another recording's frames");
    project.lockForWriting();
    const FrameRange range = parseFrameRange(a.str("frames"), project.frameCount());
    const bool quiet = a.has("quiet");
    QJsonArray jsonModels;
    int failures = 0;
    std::vector<std::string> lines;
    for (std::size_t k = 0; k < models.size(); ++k) {
        CorrectionModel& model = models[k];
        const std::string key =
            modelErrorKey(fingerprints[k], model.precision() == InferencePrecision::BFloat16);
        ModelScanParams p;
        p.model = key;
        for (const QualityScanItem& item : modelScanItems(project, key, a.has("rescan")))
            if (item.frame >= range.first && item.frame <= range.last)
                p.items.push_back(item);
        ProgressMeter meter("eval of " + names[k] + " on " + file, quiet);
        const auto t0 = std::chrono::steady_clock::now();
        int done = 0;
        const ModelScanReport r = scanModelErrors(
            *rec, p, [&](const Frame& frame) { return correctFrame(model, frame); },
            [&](int frame, const ModelError& e) {
                project.setModelError(frame, e);
                if (!e.valid)
                    std::cerr << "error: " << names[k] << ": " << e.error << "\n";
                meter.update(++done, int(p.items.size()), 0, 0,
                             std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            });
        meter.finish();
        project.save(); // after each model: an interrupted run keeps what it measured
        failures += r.failed;

        // Over every frame of the range with a current error (measured now or before).
        double sum = 0, rawSum = 0;
        int valid = 0, invalid = 0;
        std::vector<std::pair<double, int>> worst;
        QJsonArray frames;
        for (int i = range.first; i <= range.last; ++i) {
            const ModelError* e = currentModelError(project, i, key);
            if (!e)
                continue;
            QJsonObject j = modelErrorToJson(*e);
            j["index"] = i;
            frames.append(j);
            if (!e->valid) {
                ++invalid;
                continue;
            }
            ++valid;
            sum += e->floorRmsMm;
            rawSum += e->rawFloorRmsMm;
            worst.emplace_back(e->floorRmsMm, i);
        }
        std::sort(worst.rbegin(), worst.rend());
        const double mean = valid ? sum / valid : std::nan(""), rawMean = valid ? rawSum / valid : std::nan("");
        QJsonObject m;
        m["model_file"] = QString::fromStdString(names[k]);
        m["model"] = QString::fromStdString(model.description());
        m["fingerprint"] = QString::fromStdString(key);
        m["measured"] = r.measured;
        m["failed"] = r.failed;
        m["up_to_date"] = (range.last - range.first + 1) - int(p.items.size());
        m["seconds"] = r.seconds;
        m["frames_with_error"] = valid;
        m["mean_floor_rms_mm"] = number(mean);
        m["mean_raw_floor_rms_mm"] = number(rawMean);
        m["frames"] = frames;
        jsonModels.append(m);

        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "%s (%s) on %s: %d frames measured in %.1f s, %d failed, %d up to date\n"
                      "  floor RMS against the ground truth, mean over %d frames: corrected %.3f mm, raw %.3f mm "
                      "(%+.1f %%)\n",
                      names[k].c_str(), model.description().c_str(), file.c_str(), r.measured, r.seconds, r.failed,
                      (range.last - range.first + 1) - int(p.items.size()), valid, mean, rawMean,
                      valid && rawMean > 0 ? 100.0 * (mean / rawMean - 1.0) : 0.0);
        std::string text = buf;
        if (!worst.empty()) {
            text += "  farthest from the ground truth:";
            for (std::size_t w = 0; w < std::min<std::size_t>(5, worst.size()); ++w) {
                std::snprintf(buf, sizeof buf, " %d (%.2f mm)", worst[w].second, worst[w].first);
                text += buf;
            }
            text += "\n";
        }
        if (invalid)
            text += "  " + std::to_string(invalid) + " frame(s) without a model error (see the errors above)\n";
        lines.push_back(text);
    }
    if (a.has("json")) {
        QJsonObject json;
        json["recording"] = QString::fromStdString(file);
        json["project"] = QString::fromStdString(project.path());
        json["models"] = jsonModels;
        std::cout << QJsonDocument(json).toJson(QJsonDocument::Indented).constData();
    } else {
        for (const std::string& text : lines)
            std::cout << text;
        std::cout << "kept in " << project.path() << "\n";
    }
    return failures ? kExitSomeItemsFailed : 0;
}

} // namespace tofmpi::cli
