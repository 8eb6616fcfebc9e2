// JSON form of a review project (version 1, see project.h): writing and validated reading.

#include "review/project.h"

#include "common/error.h"
#include "common/files.h"
#include "tofmpi/version.h"

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>
#include <set>

namespace tofmpi {

namespace {

constexpr std::int64_t kMaxProjectBytes = std::int64_t(256) << 20;
constexpr double kMaxExactInteger = 9007199254740992.0; // 2^53

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// Non-finite numbers have no JSON form: they are written as null and read back as NaN.
QJsonValue number(double v) { return std::isfinite(v) ? QJsonValue(v) : QJsonValue(); }

/// A JSON value as written in the file (compact), for messages.
std::string shown(const QJsonValue& v)
{
    if (v.isUndefined())
        return "missing";
    const QByteArray a = QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact);
    return a.mid(1, a.size() - 2).left(80).toStdString();
}

/// Typed access to the fields of one JSON object; every problem is reported as
/// "FILE: WHERE: field 'NAME' PROBLEM" through throwInputError.
class Fields {
public:
    Fields(const QJsonObject& o, std::string file, std::string where)
        : o_(o), file_(std::move(file)), where_(std::move(where))
    {
    }

    bool has(const char* key) const { return o_.contains(QLatin1String(key)); }
    QJsonValue value(const char* key) const { return o_.value(QLatin1String(key)); }

    [[noreturn]] void fail(const char* key, const std::string& problem) const
    {
        throwInputError(file_, prefix() + "field '" + key + "' " + problem);
    }
    [[noreturn]] void failHere(const std::string& problem) const
    {
        throwInputError(file_, prefix() + problem);
    }
    std::string context(const char* key) const { return file_ + ": " + prefix() + "field '" + key + "'"; }

    QJsonValue required(const char* key) const
    {
        const QJsonValue v = value(key);
        if (v.isUndefined())
            fail(key, "is missing");
        return v;
    }

    std::string string(const char* key, bool mandatory, const std::string& fallback = {}) const
    {
        const QJsonValue v = mandatory ? required(key) : value(key);
        if (v.isUndefined())
            return fallback;
        if (!v.isString())
            fail(key, "is not a string");
        return v.toString().toStdString();
    }

    double real(const char* key, bool mandatory, double fallback = 0) const
    {
        const QJsonValue v = mandatory ? required(key) : value(key);
        if (v.isUndefined())
            return fallback;
        if (v.isNull())
            return std::numeric_limits<double>::quiet_NaN();
        if (!v.isDouble())
            fail(key, "is not a number");
        return v.toDouble();
    }

    std::int64_t integer(const char* key, bool mandatory, std::int64_t min, std::int64_t fallback = 0) const
    {
        const QJsonValue v = mandatory ? required(key) : value(key);
        if (v.isUndefined())
            return fallback;
        const double d = v.toDouble(std::numeric_limits<double>::quiet_NaN());
        if (!v.isDouble() || d != std::floor(d) || std::abs(d) > kMaxExactInteger)
            fail(key, "is not an integer");
        if (d < double(min))
            fail(key, "is " + std::to_string(std::int64_t(d)) + ", less than " + std::to_string(min));
        return std::int64_t(d);
    }

    bool boolean(const char* key, bool fallback) const
    {
        const QJsonValue v = value(key);
        if (v.isUndefined())
            return fallback;
        if (!v.isBool())
            fail(key, "is not true or false");
        return v.toBool();
    }

    QJsonObject object(const char* key, bool mandatory) const
    {
        const QJsonValue v = mandatory ? required(key) : value(key);
        if (v.isUndefined())
            return {};
        if (!v.isObject())
            fail(key, "is not an object");
        return v.toObject();
    }

    QJsonArray array(const char* key, bool mandatory) const
    {
        const QJsonValue v = mandatory ? required(key) : value(key);
        if (v.isUndefined())
            return {};
        if (!v.isArray())
            fail(key, "is not an array");
        return v.toArray();
    }

    const std::string& file() const { return file_; }

private:
    std::string prefix() const { return where_.empty() ? std::string() : where_ + ": "; }
    QJsonObject o_;
    std::string file_, where_;
};

QJsonArray framesToJson(const std::vector<int>& frames)
{
    QJsonArray a;
    for (int f : frames)
        a.append(f);
    return a;
}

std::vector<int> framesFromJson(const Fields& f, const char* key, int frameCount)
{
    std::vector<int> out;
    const QJsonArray a = f.array(key, false);
    for (const QJsonValue& v : a) {
        const double d = v.toDouble(-1);
        if (!v.isDouble() || d != std::floor(d) || d < 0 || d >= frameCount)
            f.fail(key, "holds " + shown(v) + ", not a frame index of the project's " + std::to_string(frameCount) +
                            " frames");
        out.push_back(int(d));
    }
    return out;
}

RecordingAxis recordingAxisFromJson(const Fields& f, int frameCount)
{
    RecordingAxis a;
    const QJsonArray v = f.array("vector", true);
    if (v.size() != 3 || !v[0].isDouble() || !v[1].isDouble() || !v[2].isDouble())
        f.fail("vector", "is not three numbers");
    a.axis = Eigen::Vector3d(v[0].toDouble(), v[1].toDouble(), v[2].toDouble());
    if (!a.axis.allFinite() || std::abs(a.axis.norm() - 1.0) > 1e-6)
        f.fail("vector", "is not a unit vector");
    a.pitchDeg = f.real("pitchDeg", true);
    a.rollDeg = f.real("rollDeg", true);
    a.framesSampled = int(f.integer("framesSampled", false, 0));
    a.framesWithFloor = framesFromJson(f, "framesWithFloor", frameCount);
    a.spreadDeg = f.real("spreadDeg", false);
    a.disagreeing = framesFromJson(f, "disagreeing", frameCount);
    return a;
}

} // namespace

QJsonObject summaryToJson(const ResultSummary& s)
{
    QJsonObject o;
    o["valid"] = s.valid;
    if (!s.error.empty())
        o["error"] = qs(s.error);
    o["valid_points"] = double(s.validPoints);
    o["loose_inliers"] = double(s.looseInliers);
    o["tight_inliers"] = double(s.tightInliers);
    o["floor_pixels"] = double(s.floorPixels);
    o["changed_pixels"] = double(s.changedPixels);
    o["floor_rms_before_mm"] = number(s.floorRmsBeforeMm);
    o["floor_rms_after_mm"] = number(s.floorRmsAfterMm);
    o["fill_rate"] = number(s.fillRate);
    o["normals_angle_deg"] = number(s.normalsAngleDeg);
    if (!s.axisSource.empty()) {
        o["axis_source"] = qs(s.axisSource);
        o["axis_pitch_deg"] = number(s.axisPitchDeg);
        o["axis_roll_deg"] = number(s.axisRollDeg);
        o["floor_height_m"] = number(s.floorHeightM);
    }
    if (!s.warnings.empty()) {
        QJsonArray w;
        for (const auto& text : s.warnings)
            w.append(qs(text));
        o["warnings"] = w;
    }
    if (s.mpiBiasMm >= 0)
        o["mpi_bias_mm"] = number(s.mpiBiasMm);
    if (!s.paramsHash.empty())
        o["params_hash"] = qs(s.paramsHash);
    o["ms"] = number(s.ms);
    return o;
}

ResultSummary summaryFromJson(const QJsonObject& o, const std::string& context)
{
    // `context` names the source ("FILE: frame 3 summary"); problems are appended to it.
    const Fields f(o, context, {});
    ResultSummary s;
    s.valid = f.boolean("valid", false);
    s.error = f.string("error", false);
    auto count = [&](const char* key) { return std::size_t(f.integer(key, false, 0)); };
    s.validPoints = count("valid_points");
    s.looseInliers = count("loose_inliers");
    s.tightInliers = count("tight_inliers");
    s.floorPixels = count("floor_pixels");
    s.changedPixels = count("changed_pixels");
    s.floorRmsBeforeMm = f.real("floor_rms_before_mm", false);
    s.floorRmsAfterMm = f.real("floor_rms_after_mm", false);
    s.fillRate = f.real("fill_rate", false);
    s.normalsAngleDeg = f.real("normals_angle_deg", false);
    s.axisSource = f.string("axis_source", false);
    s.axisPitchDeg = f.real("axis_pitch_deg", false);
    s.axisRollDeg = f.real("axis_roll_deg", false);
    s.floorHeightM = f.real("floor_height_m", false);
    for (const QJsonValue& text : f.array("warnings", false)) {
        if (!text.isString())
            f.fail("warnings", "is not an array of texts");
        s.warnings.push_back(text.toString().toStdString());
    }
    s.mpiBiasMm = o.contains("mpi_bias_mm") ? f.real("mpi_bias_mm", false) : -1.0;
    if (o.contains("mpi_bias_mm") && !(s.mpiBiasMm >= 0))
        f.fail("mpi_bias_mm", "is not a number >= 0");
    s.paramsHash = f.string("params_hash", false);
    s.ms = f.real("ms", false);
    return s;
}

QJsonObject modelErrorToJson(const ModelError& e)
{
    QJsonObject o;
    o["model"] = qs(e.model);
    o["params_hash"] = qs(e.paramsHash);
    o["valid"] = e.valid;
    if (!e.error.empty())
        o["error"] = qs(e.error);
    o["floor_pixels"] = double(e.floorPixels);
    o["pixels"] = double(e.pixels);
    o["floor_rms_mm"] = number(e.floorRmsMm);
    o["raw_floor_rms_mm"] = number(e.rawFloorRmsMm);
    o["rms_mm"] = number(e.rmsMm);
    o["ms"] = number(e.ms);
    return o;
}

ModelError modelErrorFromJson(const QJsonObject& o, const std::string& context)
{
    const Fields f(o, context, {});
    ModelError e;
    e.model = f.string("model", true);
    if (e.model.empty())
        f.fail("model", "is empty");
    e.paramsHash = f.string("params_hash", false);
    e.valid = f.boolean("valid", false);
    e.error = f.string("error", false);
    e.floorPixels = std::size_t(f.integer("floor_pixels", false, 0));
    e.pixels = std::size_t(f.integer("pixels", false, 0));
    e.floorRmsMm = f.real("floor_rms_mm", false);
    e.rawFloorRmsMm = f.real("raw_floor_rms_mm", false);
    e.rmsMm = f.real("rms_mm", false);
    e.ms = f.real("ms", false);
    return e;
}

QJsonObject ReviewProject::toJson() const
{
    QJsonObject o;
    o["format"] = "tofmpi-review";
    o["version"] = kFormatVersion;
    o["toolVersion"] = TOFMPI_VERSION;
    o["created"] = qs(created_);
    o["modified"] = qs(modified_);

    QJsonObject rec;
    rec["path"] = qs(recordingRelative_);
    rec["size"] = double(recordingSize_);
    rec["hash"] = qs(recordingHash_);
    rec["hashMethod"] = qs(hashMethod_);
    rec["frames"] = recordingFrames_;
    if (!recordingTopic_.empty())
        rec["topic"] = qs(recordingTopic_);
    o["recording"] = rec;
    o["defaults"] = paramsToJson(defaults_);
    if (recordingAxis_) {
        const RecordingAxis& a = *recordingAxis_;
        QJsonObject j;
        j["vector"] = QJsonArray{a.axis.x(), a.axis.y(), a.axis.z()};
        j["pitchDeg"] = a.pitchDeg;
        j["rollDeg"] = a.rollDeg;
        j["framesSampled"] = a.framesSampled;
        j["framesWithFloor"] = framesToJson(a.framesWithFloor);
        j["spreadDeg"] = a.spreadDeg;
        j["disagreeing"] = framesToJson(a.disagreeing);
        o["recordingAxis"] = j;
    }
    o["currentFrame"] = currentFrame_;

    QJsonArray frames;
    for (const FrameReview& f : frames_) {
        QJsonObject j;
        j["index"] = f.index;
        j["status"] = qs(frameStatusName(f.status));
        if (f.params)
            j["params"] = paramsToJson(*f.params);
        j["seed"] = QString::number(f.params ? f.params->seed : defaults_.seed);
        j["summary"] = summaryToJson(f.summary);
        if (!f.modelErrors.empty()) {
            QJsonArray errors;
            for (const ModelError& e : f.modelErrors)
                errors.append(modelErrorToJson(e));
            j["model_errors"] = errors;
        }
        j["note"] = qs(f.note);
        j["reviewer"] = qs(f.reviewer);
        j["timestamp"] = qs(f.timestamp);
        j["toolVersion"] = qs(f.toolVersion);
        frames.append(j);
    }
    o["frames"] = frames;

    QJsonArray history;
    for (const HistoryEvent& e : history_) {
        QJsonObject j;
        j["seq"] = double(e.seq);
        j["time"] = qs(e.time);
        j["reviewer"] = qs(e.reviewer);
        j["action"] = qs(e.action);
        j["frames"] = framesToJson(e.frames);
        if (e.from)
            j["from"] = qs(frameStatusName(*e.from));
        if (e.to)
            j["to"] = qs(frameStatusName(*e.to));
        j["note"] = qs(e.note);
        if (e.params)
            j["params"] = paramsToJson(*e.params);
        history.append(j);
    }
    o["history"] = history;
    return o;
}

ReviewProject ReviewProject::load(const std::string& projectPath)
{
    const std::string file = QFileInfo(qs(projectPath)).absoluteFilePath().toStdString();
    const QByteArray bytes = readWholeFile(file, kMaxProjectBytes);

    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError)
        throwInputError(file, "not valid JSON (" + err.errorString().toStdString() + " at byte " +
                                  std::to_string(err.offset) + " of " + std::to_string(bytes.size()) +
                                  "); not a readable tofmpi review project");
    if (!doc.isObject())
        throwInputError(file, "not a tofmpi review project (the JSON is not an object)");
    const QJsonObject root = doc.object();
    const Fields top(root, file, {});

    const QJsonValue format = root.value("format");
    if (format.toString() != QLatin1String("tofmpi-review"))
        throwInputError(file, "not a tofmpi review project (\"format\" is " + shown(format) +
                                  ", expected \"tofmpi-review\")");
    const std::int64_t version = top.integer("version", true, 1);
    if (version > kFormatVersion)
        throwInputError(file, "written by a newer tofmpi (version " + std::to_string(version) +
                                  "); this tofmpi reads version " + std::to_string(kFormatVersion));

    ReviewProject p;
    p.path_ = file;
    p.created_ = top.string("created", false);
    p.modified_ = top.string("modified", false);

    const Fields rec(top.object("recording", true), file, "recording");
    p.recordingRelative_ = rec.string("path", true);
    if (p.recordingRelative_.empty())
        rec.fail("path", "is empty");
    p.recordingSize_ = std::uint64_t(rec.integer("size", true, 0));
    p.recordingHash_ = rec.string("hash", true);
    p.hashMethod_ = rec.string("hashMethod", true);
    p.recordingFrames_ = int(rec.integer("frames", true, 0));
    p.recordingTopic_ = rec.string("topic", false);

    p.defaults_ = paramsFromJson(top.object("defaults", true), file + ": defaults");

    const QJsonArray frames = top.array("frames", true);
    const int n = frames.size();
    if (n < 1)
        throwInputError(file, "field 'frames' is empty; a project has at least one frame");
    if (top.has("recordingAxis"))
        p.recordingAxis_ = recordingAxisFromJson(Fields(top.object("recordingAxis", true), file, "recordingAxis"), n);
    p.frames_.resize(std::size_t(n));
    std::vector<int> seenAt(std::size_t(n), -1);
    for (int i = 0; i < n; ++i) {
        const std::string where = "frames[" + std::to_string(i) + "]";
        if (!frames[i].isObject())
            throwInputError(file, where + " is not an object");
        const Fields raw(frames[i].toObject(), file, where);
        const std::int64_t index = raw.integer("index", true, 0);
        if (index >= n)
            raw.fail("index", "is " + std::to_string(index) + ", outside the project's " +
                                  std::to_string(n) + " frames");
        if (seenAt[std::size_t(index)] >= 0)
            raw.fail("index", "repeats frame " + std::to_string(index) + " (already in frames[" +
                                  std::to_string(seenAt[std::size_t(index)]) + "])");
        seenAt[std::size_t(index)] = i;

        const Fields fr(frames[i].toObject(), file, "frame " + std::to_string(index));
        FrameReview& f = p.frames_[std::size_t(index)];
        f.index = int(index);
        f.status = parseFrameStatus(fr.string("status", true), fr.context("status"));
        if (fr.has("params"))
            f.params = paramsFromJson(fr.object("params", true), fr.context("params"));
        const std::string seed = fr.string("seed", false, "0");
        if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
            fr.fail("seed", "is '" + seed + "', not a decimal number");
        if (fr.has("summary"))
            f.summary = summaryFromJson(fr.object("summary", true), fr.context("summary"));
        const QJsonArray errors = fr.array("model_errors", false);
        for (int k = 0; k < errors.size(); ++k) {
            const std::string where = fr.context("model_errors") + "[" + std::to_string(k) + "]";
            if (!errors[k].isObject())
                throwInputError(where, "is not an object");
            f.modelErrors.push_back(modelErrorFromJson(errors[k].toObject(), where));
        }
        if (f.modelErrors.size() > FrameReview::kMaxModelErrors) // a cache: the newest are kept
            f.modelErrors.erase(f.modelErrors.begin(),
                                f.modelErrors.end() - std::ptrdiff_t(FrameReview::kMaxModelErrors));
        f.note = fr.string("note", false);
        f.reviewer = fr.string("reviewer", false);
        f.timestamp = fr.string("timestamp", false);
        f.toolVersion = fr.string("toolVersion", false);
    }

    const std::int64_t current = top.integer("currentFrame", false, 0, 0);
    if (current >= n)
        top.fail("currentFrame", "is " + std::to_string(current) + ", outside the project's " +
                                     std::to_string(n) + " frames");
    p.currentFrame_ = int(current);

    const QJsonArray history = top.array("history", true);
    for (int i = 0; i < history.size(); ++i) {
        const std::string where = "history[" + std::to_string(i) + "]";
        if (!history[i].isObject())
            throwInputError(file, where + " is not an object");
        const Fields h(history[i].toObject(), file, where);
        HistoryEvent e;
        e.seq = h.integer("seq", true, 1);
        if (!p.history_.empty() && e.seq <= p.history_.back().seq)
            h.fail("seq", "is " + std::to_string(e.seq) + ", not after the previous event's " +
                              std::to_string(p.history_.back().seq));
        e.time = h.string("time", false);
        e.reviewer = h.string("reviewer", false);
        e.action = h.string("action", true);
        if (e.action.empty())
            h.fail("action", "is empty");
        const QJsonArray fa = h.array("frames", false);
        for (int k = 0; k < fa.size(); ++k) {
            const double d = fa[k].toDouble(-1);
            if (!fa[k].isDouble() || d != std::floor(d) || d < 0 || d >= n)
                h.fail("frames", "holds " + shown(fa[k]) + ", not a frame index of the project's " + std::to_string(n) + " frames");
            e.frames.push_back(int(d));
        }
        if (h.has("from"))
            e.from = parseFrameStatus(h.string("from", true), h.context("from"));
        if (h.has("to"))
            e.to = parseFrameStatus(h.string("to", true), h.context("to"));
        e.note = h.string("note", false);
        if (h.has("params"))
            e.params = paramsFromJson(h.object("params", true), h.context("params"));
        p.history_.push_back(std::move(e));
    }
    p.dirty_ = false;
    p.rememberDiskState();
    return p;
}

} // namespace tofmpi
