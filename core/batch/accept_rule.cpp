#include "batch/accept_rule.h"

#include "review/model_scan.h"
#include "review/quality_scan.h"

#include "common/error.h"

#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>

namespace tofmpi {

namespace {
double ratio(std::size_t a, std::size_t b) { return b ? double(a) / double(b) : 0.0; }

const std::map<std::string, std::function<double(const ResultSummary&)>>& quantities()
{
    static const std::map<std::string, std::function<double(const ResultSummary&)>> q = {
        {"inlier_fraction", [](const ResultSummary& s) { return ratio(s.tightInliers, s.validPoints); }},
        {"loose_fraction", [](const ResultSummary& s) { return ratio(s.looseInliers, s.validPoints); }},
        {"floor_fraction", [](const ResultSummary& s) { return ratio(s.floorPixels, s.validPoints); }},
        {"fill_rate", [](const ResultSummary& s) { return s.fillRate; }},
        {"floor_rms_before_mm", [](const ResultSummary& s) { return s.floorRmsBeforeMm; }},
        {"floor_rms_after_mm", [](const ResultSummary& s) { return s.floorRmsAfterMm; }},
        {"normals_angle_deg", [](const ResultSummary& s) { return s.normalsAngleDeg; }},
        {"tight_inliers", [](const ResultSummary& s) { return double(s.tightInliers); }},
        {"loose_inliers", [](const ResultSummary& s) { return double(s.looseInliers); }},
        {"floor_pixels", [](const ResultSummary& s) { return double(s.floorPixels); }},
        {"changed_pixels", [](const ResultSummary& s) { return double(s.changedPixels); }},
        {"valid_points", [](const ResultSummary& s) { return double(s.validPoints); }},
        {"warnings", [](const ResultSummary& s) { return double(s.warnings.size()); }},
    };
    return q;
}

const std::map<std::string, std::function<double(const ModelError&)>>& modelQuantities()
{
    static const std::map<std::string, std::function<double(const ModelError&)>> q = {
        {"model_floor_rms_mm", [](const ModelError& e) { return e.floorRmsMm; }},
        {"model_raw_floor_rms_mm", [](const ModelError& e) { return e.rawFloorRmsMm; }},
        {"model_rms_mm", [](const ModelError& e) { return e.rmsMm; }},
    };
    return q;
}

bool holds(double v, const std::string& op, double x)
{
    if (op == "<")
        return v < x;
    if (op == "<=")
        return v <= x;
    if (op == ">")
        return v > x;
    if (op == ">=")
        return v >= x;
    if (op == "==")
        return v == x;
    return v != x;
}
} // namespace

const char* defaultAcceptRule() { return "inlier_fraction >= 0.1 && fill_rate >= 0.95 && normals_angle_deg <= 5"; }

std::vector<std::string> acceptRuleNames(bool withModel)
{
    std::vector<std::string> names;
    for (const auto& [k, f] : quantities())
        names.push_back(k);
    if (withModel)
        for (const auto& [k, f] : modelQuantities())
            names.push_back(k);
    return names;
}

bool AcceptRule::usesModel() const
{
    return std::any_of(clauses.begin(), clauses.end(),
                       [](const Clause& c) { return modelQuantities().count(c.name) > 0; });
}

AcceptRule parseAcceptRule(const std::string& text)
{
    AcceptRule rule;
    rule.text = text;
    const QString t = QString::fromStdString(text).trimmed();
    if (t == QLatin1String("always"))
        return rule;
    if (t == QLatin1String("never")) {
        rule.never = true;
        return rule;
    }
    if (t.isEmpty())
        throwUsageError("--accept-if is empty (give clauses such as 'inlier_fraction >= 0.2', or always / never)");
    static const QRegularExpression split(QStringLiteral("\\s*(?:&&|\\band\\b)\\s*"));
    static const QRegularExpression clause(
        QStringLiteral("^\\s*([a-z_]+)\\s*(<=|>=|==|!=|<|>)\\s*([-+]?[0-9]*\\.?[0-9]+(?:[eE][-+]?[0-9]+)?)\\s*$"));
    for (const QString& part : t.split(split)) {
        const auto m = clause.match(part);
        if (!m.hasMatch())
            throwUsageError("--accept-if: '" + part.toStdString() +
                            "' is not NAME OP NUMBER (OP: < <= > >= == !=; clauses joined by &&)");
        AcceptRule::Clause c{m.captured(1).toStdString(), m.captured(2).toStdString(), m.captured(3).toDouble()};
        if (!quantities().count(c.name) && !modelQuantities().count(c.name)) {
            std::string names;
            for (const auto& n : acceptRuleNames())
                names += (names.empty() ? "" : ", ") + n;
            throwUsageError("--accept-if: unknown quantity '" + c.name + "' (known: " + names + ")");
        }
        if (!std::isfinite(c.value))
            throwUsageError("--accept-if: '" + part.toStdString() + "' needs a finite number");
        rule.clauses.push_back(c);
    }
    return rule;
}

bool AcceptRule::accepts(const ResultSummary& s, std::string* why, const ModelError* model) const
{
    if (!s.valid) {
        if (why)
            *why = "no ground truth" + (s.error.empty() ? std::string() : ": " + s.error);
        return false;
    }
    if (never) {
        if (why)
            *why = "the rule is 'never'";
        return false;
    }
    // `always` (no clauses) takes warned results too; a rule of clauses does unless one judges them.
    const bool judgesWarnings =
        clauses.empty() ||
        std::any_of(clauses.begin(), clauses.end(), [](const Clause& c) { return c.name == "warnings"; });
    if (!judgesWarnings && !s.warnings.empty()) {
        if (why)
            *why = "the result carries a warning: " + s.warnings.front();
        return false;
    }
    for (const Clause& c : clauses) {
        const auto onModel = modelQuantities().find(c.name);
        if (onModel != modelQuantities().end() && (!model || !model->valid)) {
            if (why)
                *why = c.name + ": " +
                       (!model ? std::string("no error of the model for this frame with its parameters (measure it)")
                               : "the model was not measured: " + model->error);
            return false;
        }
        const double v = onModel != modelQuantities().end() ? onModel->second(*model) : quantities().at(c.name)(s);
        if (!holds(v, c.op, c.value)) {
            if (why) {
                char b[160];
                std::snprintf(b, sizeof b, "%s = %.6g, not %s %.6g", c.name.c_str(), v, c.op.c_str(), c.value);
                *why = b;
            }
            return false;
        }
    }
    return true;
}

bool AcceptRule::acceptsFrame(const ReviewProject& project, int index, std::string* why,
                              const std::string& modelKey) const
{
    if (!summaryIsCurrent(project, index)) {
        if (why)
            *why = "its quality is missing or was made with other parameters (scan it again)";
        return false;
    }
    return accepts(project.frame(index).summary, why,
                   usesModel() ? currentModelError(project, index, modelKey) : nullptr);
}

} // namespace tofmpi
