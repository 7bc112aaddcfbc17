#pragma once
// Plots of a trace over time, drawn with OpenCV: stacked panels sharing the time axis, like the
// paper's Figure 6. Used for state.png.

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "outputs/trace.h"

namespace mexi {

struct PlotSeries {
  std::string column;  // trace column
  std::string label;   // legend text (the column if empty)
  cv::Scalar color_bgr;
};

struct PlotPanel {
  std::string title;
  std::vector<PlotSeries> series;
  double y_min = 0.0, y_max = 1.0;  // fixed axis range; y_min == y_max: fit the data
};

/// Draws the panels (columns the trace lacks are skipped) and writes a PNG, whole or not at all
/// (a temporary name, flushed, renamed). @returns true. @throws WriteError when it cannot be
/// written.
bool WritePlot(const Trace& trace, const std::vector<PlotPanel>& panels, const std::string& title,
               const std::string& path);

}  // namespace mexi
