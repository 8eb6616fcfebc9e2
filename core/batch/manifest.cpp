#include "batch/manifest.h"

#include "batch/slurm.h"
#include "common/error.h"
#include "common/files.h"
#include "review/project.h"
#include "tofmpi/version.h"

#include <QDir>
#include <QJsonDocument>
#include <QRegularExpression>

#include <cmath>
#include <set>

namespace tofmpi {

namespace {
constexpr const char* kFormat = "tofmpi-manifest";
constexpr int kVersion = 1;

QJsonValue atPath(const QJsonObject& o, const QString& path)
{
    QJsonValue v = o;
    for (const QString& part : path.split('.')) {
        if (!v.isObject())
            return {};
        v = v.toObject().value(part);
    }
    return v;
}

QString csvCell(const QJsonValue& v)
{
    QString text;
    if (v.isDouble()) {
        const double d = v.toDouble();
        text = (std::abs(d) < 1e15 && d == double(qint64(d))) ? QString::number(qint64(d)) : QString::number(d, 'g', 10);
    } else if (v.isBool()) {
        text = v.toBool() ? "true" : "false";
    } else if (v.isString()) {
        text = v.toString();
    } else if (v.isObject() || v.isArray()) {
        text = QString::fromUtf8(v.isObject() ? QJsonDocument(v.toObject()).toJson(QJsonDocument::Compact)
                                              : QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact));
    }
    if (text.contains(',') || text.contains('"') || text.contains('\n') || text.contains('\r'))
        text = '"' + QString(text).replace("\"", "\"\"") + '"';
    return text;
}
} // namespace

std::string manifestBaseName(const Shard& shard)
{
    return shard.whole() ? "manifest" : "manifest.shard-" + shard.tag();
}

QJsonObject makeManifest(const std::string& command, const QJsonObject& identity, const Shard& shard,
                         const std::map<int, QJsonObject>& entries, const std::vector<std::string>& csvColumns)
{
    QJsonObject m;
    m["format"] = kFormat;
    m["version"] = kVersion;
    m["command"] = QString::fromStdString(command);
    m["tool_version"] = TOFMPI_VERSION;
    m["created"] = QString::fromStdString(isoTimestampNow());
    m["identity"] = identity;
    m["shard"] = shard.whole() ? QString("all") : QString("%1/%2").arg(shard.index).arg(shard.count);
    int ok = 0, failed = 0;
    std::map<QString, int> by; // "train", "test", "accepted"...: the ok entries' split / decision
    QJsonArray list;
    for (const auto& [id, e] : entries) {
        const bool isOk = e.value("status").toString() == QLatin1String("ok");
        (isOk ? ok : failed)++;
        for (const char* key : {"split", "decision"})
            if (isOk && e.value(key).isString())
                ++by[e.value(key).toString()];
        list.append(e);
    }
    QJsonObject counts;
    counts["total"] = int(entries.size());
    counts["ok"] = ok;
    counts["failed"] = failed;
    for (const auto& [k, n] : by)
        counts[k] = n;
    m["counts"] = counts;
    QJsonArray columns;
    for (const auto& c : csvColumns)
        columns.append(QString::fromStdString(c));
    m["csv_columns"] = columns;
    m["entries"] = list;
    return m;
}

std::string writeManifest(const std::string& dir, const std::string& baseName, const QJsonObject& manifest)
{
    const QDir d(QString::fromStdString(dir));
    const std::string json = d.filePath(QString::fromStdString(baseName + ".json")).toStdString();
    const std::string csv = d.filePath(QString::fromStdString(baseName + ".csv")).toStdString();
    QStringList header;
    const QJsonArray columns = manifest.value("csv_columns").toArray();
    for (const auto& c : columns)
        header << QString(c.toString()).replace('.', '_');
    QByteArray text = header.join(',').toUtf8() + "\n";
    for (const auto& e : manifest.value("entries").toArray()) {
        QStringList row;
        for (const auto& c : columns)
            row << csvCell(atPath(e.toObject(), c.toString()));
        text += row.join(',').toUtf8() + "\n";
    }
    // The CSV first: the JSON is the record that the run finished (resume, merge read it).
    writeFileAtomically(csv, text);
    writeFileAtomically(json, QJsonDocument(manifest).toJson(QJsonDocument::Indented));
    return json;
}

QJsonObject readManifest(const std::string& file)
{
    const QByteArray bytes = readWholeFile(file, std::int64_t(1) << 30);
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject())
        throwInputError(file, "is not a JSON manifest (" + err.errorString().toStdString() + " at byte " +
                                  std::to_string(err.offset) + ")");
    const QJsonObject m = doc.object();
    if (m.value("format").toString() != QLatin1String(kFormat))
        throwInputError(file, "is not a tofmpi manifest (format is not \"tofmpi-manifest\")");
    if (m.value("version").toInt(-1) < 1 || m.value("version").toInt() > kVersion)
        throwInputError(file, "has manifest version " + std::to_string(m.value("version").toInt(-1)) +
                                  "; this tofmpi reads version " + std::to_string(kVersion));
    if (!m.value("entries").isArray() || !m.value("identity").isObject() || !m.value("command").isString())
        throwInputError(file, "lacks its entries, identity or command");
    for (const auto& e : m.value("entries").toArray())
        if (!e.isObject() || !e.toObject().value("id").isDouble())
            throwInputError(file, "has an entry without an id");
    return m;
}

std::map<int, QJsonObject> manifestEntries(const QJsonObject& manifest)
{
    std::map<int, QJsonObject> out;
    for (const auto& e : manifest.value("entries").toArray())
        out[e.toObject().value("id").toInt()] = e.toObject();
    return out;
}

QJsonObject mergeShardManifests(const std::string& dir)
{
    const QDir d(QString::fromStdString(dir));
    if (!d.exists())
        throwInputError(dir, "no such folder");
    static const QRegularExpression name(QStringLiteral("^manifest\\.shard-(\\d+)-of-(\\d+)\\.json$"));
    std::map<int, std::string> files;
    int count = 0;
    for (const QString& f : d.entryList({"manifest.shard-*.json"}, QDir::Files, QDir::Name)) {
        const auto m = name.match(f);
        if (!m.hasMatch())
            continue;
        const int k = m.captured(1).toInt(), n = m.captured(2).toInt();
        if (k < 1 || k > n || m.captured(1) != QString::number(k) || m.captured(2) != QString::number(n))
            throwInputError(d.filePath(f).toStdString(), "is not a shard manifest name of this tool (manifest.shard-K-of-N.json, 1 <= K <= N)");
        if (count != 0 && n != count)
            throwInputError(dir, "holds shard manifests of runs split " + std::to_string(count) + " and " +
                                     std::to_string(n) + " ways; keep the shards of one run only");
        count = n;
        files[k] = d.filePath(f).toStdString();
    }
    if (files.empty())
        throwInputError(dir, "holds no shard manifests (manifest.shard-K-of-N.json)");
    QJsonObject first;
    std::map<int, QJsonObject> entries;
    std::map<int, QJsonObject> slurm; // the shards' Slurm jobs, by K
    for (const auto& [k, file] : files) {
        const QJsonObject m = readManifest(file);
        if (first.isEmpty()) {
            first = m;
        } else if (m.value("command") != first.value("command") || m.value("identity") != first.value("identity")) {
            throwInputError(file, "belongs to another run than " + files.begin()->second +
                                      " (other command, inputs or options)");
        }
        for (const auto& [id, e] : manifestEntries(m)) {
            if (entries.count(id))
                throwInputError(file, "repeats item " + std::to_string(id) + " of another shard");
            entries[id] = e;
        }
        slurm[k] = slurmRecordOf(m, file);
    }
    const QJsonObject report = slurmReport(slurm, count);
    std::string missing;
    for (int k = 1; k <= count; ++k)
        if (!files.count(k))
            missing += (missing.empty() ? "" : ", ") + std::to_string(k);
    if (!missing.empty()) {
        const std::string view = describeSlurmReport(report);
        throwInputError(dir, "shard(s) " + missing + " of " + std::to_string(count) +
                                 " have not finished (no manifest.shard-K-of-" + std::to_string(count) + ".json)" +
                                 (view.empty() ? "" : "; " + view));
    }
    std::vector<std::string> columns;
    for (const auto& c : first.value("csv_columns").toArray())
        columns.push_back(c.toString().toStdString());
    QJsonObject merged = makeManifest(first.value("command").toString().toStdString(),
                                      first.value("identity").toObject(), Shard{}, entries, columns);
    merged["merged_from"] = count;
    if (!report.isEmpty())
        merged["slurm_shards"] = report;
    return merged;
}

} // namespace tofmpi
