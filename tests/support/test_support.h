#pragma once
/// @file test_support.h
/// Helpers shared by the Qt Test programs: where the shared data lives, skipping when it is
/// absent, and small file utilities.

#include <QByteArray>
#include <QString>
#include <QStringList>
#include <QtTest>

#include "common/error.h"

#include <opencv2/core/mat.hpp>

#include <functional>
#include <string>
#include <vector>

namespace tofmpi::test {

/// The shared folder (`../shared` relative to the repository, or $TOFMPI_SHARED), or an empty
/// string when it does not exist.
QString sharedDir();
/// Absolute path of a file under shared/ (may not exist).
std::string sharedPath(const QString& relative);
QByteArray readBytes(const std::string& path);
void writeBytes(const std::string& path, const QByteArray& bytes);
/// The build folder (screenshots and artefacts go under it).
QString buildDir();
/// The largest absolute difference of two images of the same size, any type and channel count
/// (compared as float).
double maxDiff(const cv::Mat& a, const cv::Mat& b);
/// Whether one of `texts` (warnings, messages) contains every one of `parts`.
bool anyContainsAll(const std::vector<std::string>& texts, const std::vector<std::string>& parts);
/// The files under `dir`, recursively and hidden ones included, as paths relative to it, sorted
/// (for "no partial output" and "the same files as").
QStringList filesUnder(const QString& dir);
/// Runs f; returns the message of the tofmpi::Error it throws (and its code), or "" if none.
std::string errorOf(const std::function<void()>& f, ErrorCode* code = nullptr);

} // namespace tofmpi::test

/// Skips the current test with a clear message when shared/<relative> is missing.
#define TOFMPI_REQUIRE_SHARED(relative)                                                            \
    do {                                                                                           \
        if (!QFileInfo::exists(QString::fromStdString(tofmpi::test::sharedPath(relative))))        \
            QSKIP(qPrintable(QStringLiteral("shared data %1 not found (looked in '%2'); "          \
                                            "skipping the test that needs it")                     \
                                 .arg(QStringLiteral(relative),                                    \
                                      QString::fromStdString(tofmpi::test::sharedPath({})))));    \
    } while (0)
