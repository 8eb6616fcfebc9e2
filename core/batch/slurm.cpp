#include "batch/slurm.h"

#include "common/error.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <set>
#include <utility>
#include <vector>

namespace tofmpi {

namespace {
/// The integer fields of a record and the variables they come from.
const std::pair<const char*, const char*> kNumbers[] = {
    {"job_id", "SLURM_JOB_ID"},
    {"array_job_id", "SLURM_ARRAY_JOB_ID"},
    {"array_task_id", "SLURM_ARRAY_TASK_ID"},
    {"array_task_count", "SLURM_ARRAY_TASK_COUNT"},
    {"array_task_min", "SLURM_ARRAY_TASK_MIN"},
    {"array_task_max", "SLURM_ARRAY_TASK_MAX"},
    {"array_task_step", "SLURM_ARRAY_TASK_STEP"},
    {"restart_count", "SLURM_RESTART_COUNT"},
};
const std::pair<const char*, const char*> kStrings[] = {
    {"node", "SLURMD_NODENAME"},
    {"cluster", "SLURM_CLUSTER_NAME"},
};
constexpr qint64 kMaxId = qint64(1) << 53; // exact in a JSON number

/// A decimal variable (digits only, below kMaxId), or -1.
qint64 envNumber(const char* name)
{
    const char* v = std::getenv(name);
    if (!v || !*v)
        return -1;
    qint64 n = 0;
    for (const char* c = v; *c; ++c) {
        if (*c < '0' || *c > '9' || n > kMaxId / 10)
            return -1;
        n = n * 10 + (*c - '0');
    }
    return n < kMaxId ? n : -1;
}

qint64 integer(const QJsonObject& o, const char* key)
{
    return qint64(o.value(key).toDouble(-1));
}

/// "1-3, 5, 7-8".
std::string ranges(std::vector<qint64> ids)
{
    std::sort(ids.begin(), ids.end());
    std::string out;
    for (std::size_t i = 0; i < ids.size();) {
        std::size_t j = i;
        while (j + 1 < ids.size() && ids[j + 1] == ids[j] + 1)
            ++j;
        out += (out.empty() ? "" : ", ") + std::to_string(ids[i]);
        if (j > i)
            out += (j == i + 1 ? ", " : "-") + std::to_string(ids[j]);
        i = j + 1;
    }
    return out;
}

std::vector<qint64> ints(const QJsonArray& a)
{
    std::vector<qint64> out;
    for (const auto& v : a)
        out.push_back(qint64(v.toDouble()));
    return out;
}

std::string plural(std::size_t n, const char* one, const char* many)
{
    return n == 1 ? one : many;
}
} // namespace

QJsonObject slurmJobFromEnvironment()
{
    QJsonObject o;
    if (envNumber("SLURM_JOB_ID") < 0)
        return o;
    for (const auto& [key, var] : kNumbers)
        if (const qint64 n = envNumber(var); n >= 0)
            o[key] = n;
    for (const auto& [key, var] : kStrings) {
        const char* v = std::getenv(var);
        if (v && *v)
            o[key] = QString::fromLocal8Bit(v).left(256);
    }
    return o;
}

QJsonObject slurmRecordOf(const QJsonObject& manifest, const std::string& file)
{
    if (!manifest.contains("slurm"))
        return {};
    const QJsonValue v = manifest.value("slurm");
    if (!v.isObject())
        throwInputError(file, "has a \"slurm\" record that is not an object");
    const QJsonObject o = v.toObject();
    for (const auto& [key, var] : kNumbers) {
        (void)var;
        if (!o.contains(key))
            continue;
        const double d = o.value(key).toDouble(-1);
        if (!o.value(key).isDouble() || d < 0 || d >= double(kMaxId) || d != std::floor(d))
            throwInputError(file, std::string("has a \"slurm\" record whose ") + key + " is not a job or task number");
    }
    if (!o.contains("job_id"))
        throwInputError(file, "has a \"slurm\" record without its job_id");
    if (o.contains("array_task_id") != o.contains("array_job_id"))
        throwInputError(file, "has a \"slurm\" record with only one of array_job_id and array_task_id");
    for (const auto& [key, var] : kStrings) {
        (void)var;
        if (o.contains(key) && !o.value(key).isString())
            throwInputError(file, std::string("has a \"slurm\" record whose ") + key + " is not a string");
    }
    return o;
}

QJsonObject slurmReport(const std::map<int, QJsonObject>& records, int shardCount)
{
    struct Group {
        bool array = false;
        qint64 id = 0;
        QJsonObject first; ///< the array's size, from its first shard
        std::vector<std::pair<qint64, int>> tasks; ///< (task id or job id, K)
        QJsonArray restarts;
        std::set<QString> nodes;
    };
    std::map<std::pair<bool, qint64>, Group> groups;
    QJsonArray without, missingShards;
    for (int k = 1; k <= shardCount; ++k)
        if (!records.count(k))
            missingShards.append(k);
    for (const auto& [k, r] : records) {
        if (r.isEmpty()) {
            without.append(k);
            continue;
        }
        const bool array = r.contains("array_job_id");
        const qint64 id = integer(r, array ? "array_job_id" : "job_id");
        Group& g = groups[{array, id}];
        if (g.tasks.empty()) {
            g.array = array;
            g.id = id;
            g.first = r;
        }
        const qint64 task = array ? integer(r, "array_task_id") : integer(r, "job_id");
        g.tasks.emplace_back(task, k);
        if (integer(r, "restart_count") > 0)
            g.restarts.append(QJsonObject{{"task", task}, {"restarts", integer(r, "restart_count")}});
        if (r.value("node").isString())
            g.nodes.insert(r.value("node").toString());
    }
    if (groups.empty())
        return {};
    QJsonArray jobs;
    for (auto& [key, g] : groups) {
        std::sort(g.tasks.begin(), g.tasks.end());
        QJsonObject j;
        j["job_id"] = g.id;
        j["array"] = g.array;
        QJsonArray tasks, shards, nodes;
        std::set<qint64> present;
        for (const auto& [task, k] : g.tasks) {
            tasks.append(task);
            shards.append(k);
            present.insert(task);
        }
        j["tasks"] = tasks;
        j["shards"] = shards;
        if (g.array) {
            const qint64 count = integer(g.first, "array_task_count"), min = integer(g.first, "array_task_min"),
                         max = integer(g.first, "array_task_max"), step = integer(g.first, "array_task_step");
            if (count >= 0)
                j["task_count"] = count;
            // The missing ids are known when the array is a range min-max:step of `count` tasks.
            if (count > 0 && count <= 1000000 && min >= 0 && max >= min && step > 0 && (max - min) / step + 1 == count) {
                QJsonArray missing;
                for (qint64 t = min; t <= max; t += step)
                    if (!present.count(t))
                        missing.append(t);
                j["task_min"] = min;
                j["task_max"] = max;
                j["missing_tasks"] = missing;
            }
        }
        j["restarts"] = g.restarts;
        for (const QString& n : g.nodes)
            nodes.append(n);
        j["nodes"] = nodes;
        jobs.append(j);
    }
    QJsonObject report;
    report["jobs"] = jobs;
    report["shards_without_slurm"] = without;
    report["missing_shards"] = missingShards;
    return report;
}

std::string describeSlurmReport(const QJsonObject& report)
{
    if (report.isEmpty())
        return "";
    std::string out;
    for (const auto& v : report.value("jobs").toArray()) {
        const QJsonObject j = v.toObject();
        const std::vector<qint64> tasks = ints(j.value("tasks").toArray());
        const std::string id = std::to_string(qint64(j.value("job_id").toDouble()));
        std::string part;
        if (j.value("array").toBool()) {
            part = "Slurm array job " + id + ": " + plural(tasks.size(), "task ", "tasks ") + ranges(tasks);
            if (j.contains("task_min"))
                part += " of " + std::to_string(qint64(j.value("task_min").toDouble())) + "-" +
                        std::to_string(qint64(j.value("task_max").toDouble()));
            part += tasks.size() == 1 ? " wrote its shard" : " wrote their shards";
            const std::vector<qint64> missing = ints(j.value("missing_tasks").toArray());
            if (!missing.empty())
                part += ", " + plural(missing.size(), "task ", "tasks ") + ranges(missing) + " did not";
        } else {
            const std::vector<qint64> shards = ints(j.value("shards").toArray());
            part = "Slurm job " + id + " wrote " + plural(shards.size(), "shard ", "shards ") + ranges(shards);
        }
        for (const auto& r : j.value("restarts").toArray()) {
            const qint64 n = qint64(r.toObject().value("restarts").toDouble());
            part += "; " + std::string(j.value("array").toBool() ? "task " : "job ") +
                    std::to_string(qint64(r.toObject().value("task").toDouble())) + " was restarted " +
                    std::to_string(n) + plural(std::size_t(n), " time", " times");
        }
        out += (out.empty() ? "" : "; ") + part;
    }
    const std::vector<qint64> without = ints(report.value("shards_without_slurm").toArray());
    if (!without.empty())
        out += "; " + plural(without.size(), "shard ", "shards ") + ranges(without) + " not run by Slurm";
    return out;
}

} // namespace tofmpi
