#include "cli/commands.h"

#include "common/error.h"
#include "io/describe.h"
#include "io/reader_table.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cstdio>
#include <iostream>

namespace tofmpi::cli {

int runInfo(const std::vector<std::string>& argv)
{
    Args a("tofmpi info", "Describe a recording: format, frames, size, planes, intrinsics and their\n"
                          "source, depth kind, and depth statistics of the first frame.");
    a.positional("FILE", "recording file, PNG folder or PCD file", false)
        .flag("json", "print JSON")
        .flag("formats", "list the formats the tool reads (with --json: their names, titles, notes and "
                         "file patterns) instead of describing a recording");
    addOpenOptions(a);
    a.epilog("Formats read (detected from the content; --format NAME forces one):\n" + formatListText() + "\n" +
             exitCodesHelp());
    if (!a.parse(argv))
        return 0;
    if (a.has("formats")) {
        if (a.has("json")) {
            QJsonArray list;
            for (const ReaderEntry& e : readerTable()) {
                QJsonObject o;
                o["name"] = e.name;
                o["title"] = e.title;
                o["notes"] = e.notes;
                QJsonArray patterns;
                for (const char* x : e.extensions)
                    patterns.append(x);
                o["patterns"] = patterns;
                list.append(o);
            }
            std::cout << QJsonDocument(list).toJson(QJsonDocument::Indented).toStdString();
        } else {
            std::cout << formatListText();
        }
        return 0;
    }
    if (a.positionalValue("FILE").empty())
        throwUsageError("tofmpi info: FILE is required (or --formats)");
    const auto rec = openForCli(a.positionalValue("FILE"), a);
    const QJsonObject d = describeRecording(*rec);
    if (a.has("json")) {
        std::cout << QJsonDocument(d).toJson(QJsonDocument::Indented).toStdString();
        return 0;
    }
    const QJsonObject k = d["intrinsics"].toObject();
    const QJsonObject s = d["first_frame"].toObject();
    QStringList planes;
    for (const auto& p : d["planes"].toArray())
        planes << p.toString();
    std::printf("file:        %s (%.0f bytes)\n", qPrintable(d["path"].toString()), d["bytes"].toDouble());
    std::printf("format:      %s - %s\n", qPrintable(d["format"].toString()),
                qPrintable(d["format_detail"].toString()));
    std::printf("frames:      %d of %dx%d\n", d["frames"].toInt(), d["width"].toInt(), d["height"].toInt());
    std::printf("planes:      %s\n", qPrintable(planes.join(", ")));
    std::printf("depth kind:  %s\n", qPrintable(d["depth_kind"].toString()));
    std::printf("intrinsics:  fx %.3f fy %.3f cx %.3f cy %.3f (%s: %s)\n", k["fx"].toDouble(),
                k["fy"].toDouble(), k["cx"].toDouble(), k["cy"].toDouble(),
                qPrintable(k["source"].toString()), qPrintable(k["source_detail"].toString()));
    const QJsonObject dist = k["distortion"].toObject();
    if (dist["model"].toString() != "none")
        std::printf("distortion:  %s k1 %.6g k2 %.6g p1 %.6g p2 %.6g k3 %.6g%s\n",
                    qPrintable(dist["model"].toString()), dist["k1"].toDouble(), dist["k2"].toDouble(),
                    dist["p1"].toDouble(), dist["p2"].toDouble(), dist["k3"].toDouble(),
                    k["undistort"].toBool() ? "" : " (metadata only; depth already undistorted)");
    std::printf("frame 0:     %.1f%% valid, depth %.0f..%.0f mm, mean %.1f, median %.0f, std %.1f\n",
                100 * s["valid_fraction"].toDouble(), s["min_mm"].toDouble(), s["max_mm"].toDouble(),
                s["mean_mm"].toDouble(), s["median_mm"].toDouble(), s["std_mm"].toDouble());
    const QJsonObject h = d["header"].toObject();
    for (auto it = h.begin(); it != h.end(); ++it)
        std::printf("header:      %s = %s\n", qPrintable(it.key()), qPrintable(it.value().toString()));
    return 0;
}

} // namespace tofmpi::cli
