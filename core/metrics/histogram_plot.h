#pragma once
/// @file histogram_plot.h
/// Histograms of several series (raw, ground truth, corrected) written headless as CSV, SVG and
/// PNG: grouped bars over the common bins, a legend with each series' n, mean and standard
/// deviation. The studio draws the same histograms with Qt Charts; batch commands use these.
/// Every file is written through a temporary name and a rename.

#include "metrics/curvature.h"

#include <array>
#include <string>
#include <vector>

namespace tofmpi {

struct HistogramSeries {
    std::string name;                 ///< "raw", "ground truth", "corrected"...
    Histogram histogram;              ///< all series share lo, hi and the bin count
    std::array<unsigned char, 3> rgb{80, 80, 80};
};

/// bin_lo,bin_hi,<name> count... then n, mean and std rows. Throws Error(Usage) when the series
/// do not share their bins, Error(Output) naming the file when it cannot be written.
void writeHistogramCsv(const std::string& path, const std::vector<HistogramSeries>& series);
void writeHistogramSvg(const std::string& path, const std::string& title,
                       const std::vector<HistogramSeries>& series);
void writeHistogramPng(const std::string& path, const std::string& title,
                       const std::vector<HistogramSeries>& series, int width = 900, int height = 520);

/// The series' colours the studio uses too: raw grey-blue, ground truth green, corrected orange.
std::array<unsigned char, 3> seriesColor(int index);

} // namespace tofmpi
