#pragma once
/// @file color_maps.h
/// Colour maps shared by the 2D and 3D views: Turbo (Google AI, 2019; from its published
/// degree-5 polynomial approximation), Viridis (perceptually uniform; piecewise linear through
/// its published colours at ninths), grey, and a blue-white-red diverging map for signed
/// differences. Each is a 256-entry table indexed by t in [0, 1].

#include <QRgb>
#include <QString>
#include <QStringList>

#include <opencv2/core/mat.hpp>

namespace tofmpi::gui {

enum class ColorMap { Turbo, Viridis, Grey, Diverging };

/// Display names ("Turbo", "Viridis", "Grey", "Diverging").
QString colorMapName(ColorMap map);
/// The maps offered for depth (all but Diverging).
QStringList depthColorMapNames();

/// Turbo from the polynomial approximation; t is clamped to [0, 1].
QRgb turboColor(float t);
/// The 256-entry table of a map.
const QRgb* colorTable(ColorMap map);
/// A 256-entry table of turboColor.
inline const QRgb* turboTable() { return colorTable(ColorMap::Turbo); }
/// Colour at t in [0, 1] (clamped; NaN gives t = 0).
QRgb mapColor(ColorMap map, float t);
/// The q-th quantile (0..1) of the positive values of a CV_32FC1 image; `otherwise` when none.
float positiveQuantile(const cv::Mat& values, double q, float otherwise);
/// Colour of invalid pixels (no measurement).
inline QRgb invalidDepthColor() { return qRgb(64, 64, 64); }

} // namespace tofmpi::gui
