#pragma once
// A small line/point chart drawn into an RGBA8 image by the program itself (no plotting library):
// axes with ticks, curves with a point and a label at each sample, a legend, and text from
// stb_easy_font. Used for the benchmark's speed-against-error plot.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "app/bench_output.h"
#include "app/png_io.h"

namespace lfm::app {

struct PlotSeries {
  std::string name;                 // legend entry
  std::array<uint8_t, 3> colour{};  // RGB of its line and points
  std::vector<double> x, y;         // data coordinates, same length; non-finite points are left out
  std::vector<std::string> labels;  // written beside each point; empty or one per point
};

struct PlotSpec {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
  uint32_t width = 1000, height = 680;  // pixels, at least 200 × 150
  bool log_y = false;                   // logarithmic y axis (1-2-5 ticks); points with y <= 0 are left out
};

// Where data lands in the image: the plot rectangle's pixel bounds and the data range it shows
// (the series' range widened to round tick values).
struct PlotArea {
  double left = 0, top = 0, right = 0, bottom = 0;  // pixels
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  bool log_y = false;
  double pixelX(double x) const { return left + (x - x_min) / (x_max - x_min) * (right - left); }
  double pixelY(double y) const {
    const double t = log_y ? std::log10(y / y_min) / std::log10(y_max / y_min) : (y - y_min) / (y_max - y_min);
    return bottom - t * (bottom - top);
  }
};

PlotArea plotArea(const PlotSpec& spec);
// White background; every finite point is a filled disc of its series' colour centred on
// (pixelX, pixelY), drawn over all lines.
Rgba8Image drawPlot(const PlotSpec& spec);

// Distinct, colour-blind-friendly colours for series 0, 1, 2, ... (cycling after eight).
std::array<uint8_t, 3> seriesColour(size_t index);

// The benchmark's chart: median frame time (ms) against PSNR (dB) when the report has a
// reference, else against the term count; one curve per mode/format, each point labelled with
// its term count; a logarithmic time axis when the times span more than 8:1 (fused vs multi-pass
// on lavapipe). Rows with a non-finite PSNR (identical images) are left out.
PlotSpec benchmarkPlotSpec(const BenchmarkReport& report);
Rgba8Image drawBenchmarkPlot(const BenchmarkReport& report);

}  // namespace lfm::app
