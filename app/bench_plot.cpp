#include "app/bench_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/stb_easy_font_include.h"

namespace lfm::app {
namespace {

using Colour = std::array<uint8_t, 3>;
constexpr Colour kBlack{0, 0, 0}, kGrey{110, 110, 110}, kGridGrey{225, 225, 225};
constexpr int kTextScale = 2;  // stb_easy_font's glyphs are ~6 × 7 pixels: doubled to be readable
constexpr double kPointRadius = 5;
constexpr double kLineRadius = 1.2;  // lines are ~2.5 px wide

// stb_easy_font indexes a table by character − 32: anything outside printable ASCII becomes '?'.
std::vector<char> printable(const std::string& text) {
  std::vector<char> chars;
  for (char c : text) chars.push_back(c >= 32 && c <= 126 ? c : '?');
  chars.push_back('\0');
  return chars;
}

class Canvas {
 public:
  Canvas(uint32_t width, uint32_t height) {
    image_.width = width;
    image_.height = height;
    image_.pixels.assign(size_t(width) * height * 4, 255);
  }

  void fillRect(double x0, double y0, double x1, double y1, Colour colour) {
    const int ix0 = std::max(0, int(std::floor(x0))), iy0 = std::max(0, int(std::floor(y0)));
    const int ix1 = std::min(int(image_.width), int(std::ceil(x1))),
              iy1 = std::min(int(image_.height), int(std::ceil(y1)));
    for (int y = iy0; y < iy1; ++y) {
      for (int x = ix0; x < ix1; ++x) set(x, y, colour);
    }
  }

  void disc(double cx, double cy, double radius, Colour colour) {
    for (int y = int(std::floor(cy - radius)); y <= int(std::ceil(cy + radius)); ++y) {
      for (int x = int(std::floor(cx - radius)); x <= int(std::ceil(cx + radius)); ++x) {
        const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
        if (dx * dx + dy * dy <= radius * radius) set(x, y, colour);
      }
    }
  }

  // A thick line as discs every half pixel: simple, and round joins come for free.
  void line(double x0, double y0, double x1, double y1, double radius, Colour colour) {
    const int steps = std::max(1, int(std::ceil(2 * std::hypot(x1 - x0, y1 - y0))));
    for (int i = 0; i <= steps; ++i) {
      const double t = double(i) / steps;
      disc(x0 + t * (x1 - x0), y0 + t * (y1 - y0), radius, colour);
    }
  }

  // Text with its top-left corner at (x, y); `vertical` turns it 90° anticlockwise, reading
  // bottom to top, with (x, y) then its bottom-left corner.
  void text(double x, double y, const std::string& text, Colour colour, bool vertical = false) {
    std::vector<char> chars = printable(text);
    std::vector<char> vertices(chars.size() * 1200 + 64);  // 4 vertices × 16 bytes per quad, ≤ ~18 quads a glyph
    const int quads = stb_easy_font_print(0, 0, chars.data(), nullptr, vertices.data(), int(vertices.size()));
    for (int q = 0; q < quads; ++q) {
      const float* first = reinterpret_cast<const float*>(vertices.data() + q * 64);
      const float* third = reinterpret_cast<const float*>(vertices.data() + q * 64 + 32);
      const double qx0 = first[0] * kTextScale, qy0 = first[1] * kTextScale;
      const double qx1 = third[0] * kTextScale, qy1 = third[1] * kTextScale;
      if (vertical) {
        fillRect(x + qy0, y - qx1, x + qy1, y - qx0, colour);
      } else {
        fillRect(x + qx0, y + qy0, x + qx1, y + qy1, colour);
      }
    }
  }

  Rgba8Image take() { return std::move(image_); }

 private:
  void set(int x, int y, Colour colour) {
    if (x < 0 || y < 0 || x >= int(image_.width) || y >= int(image_.height)) return;
    uint8_t* pixel = &image_.pixels[(size_t(y) * image_.width + size_t(x)) * 4];
    pixel[0] = colour[0];
    pixel[1] = colour[1];
    pixel[2] = colour[2];
    pixel[3] = 255;
  }

  Rgba8Image image_;
};

double textWidth(const std::string& text) {
  std::vector<char> chars = printable(text);
  return stb_easy_font_width(chars.data()) * kTextScale;
}
constexpr double kTextHeight = 7 * kTextScale;  // capitals and digits

// A 1-2-5 step giving about `target` intervals over [lo, hi].
double tickStep(double lo, double hi, int target) {
  const double raw = (hi - lo) / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double factor : {1.0, 2.0, 5.0}) {
    if (factor * magnitude >= raw) return factor * magnitude;
  }
  return 10 * magnitude;
}

// Widens [lo, hi] to whole tick steps, with room for a degenerate or empty range.
void niceRange(double* lo, double* hi, int target) {
  if (!(*lo <= *hi)) *lo = 0, *hi = 1;
  if (*hi - *lo < 1e-9 * std::max(1.0, std::fabs(*hi))) *lo -= 0.5, *hi += 0.5;
  const double pad = 0.04 * (*hi - *lo);  // keeps points off the frame
  const double step = tickStep(*lo - pad, *hi + pad, target);
  // A range of positive values (times) keeps 0 as its floor rather than showing negative ticks.
  const bool positive = *lo >= 0;
  *lo = std::floor((*lo - pad) / step) * step;
  if (positive) *lo = std::max(*lo, 0.0);
  *hi = std::ceil((*hi + pad) / step) * step;
}

// The 1-2-5 values (…, 0.5, 1, 2, 5, 10, …) from the largest one <= lo to the smallest >= hi.
std::vector<double> logTicks(double lo, double hi) {
  std::vector<double> ticks;
  for (double decade = std::pow(10.0, std::floor(std::log10(lo))); decade <= hi * 10; decade *= 10) {
    for (double factor : {1.0, 2.0, 5.0}) ticks.push_back(decade * factor);
  }
  while (ticks.size() > 1 && ticks[1] <= lo * (1 + 1e-9)) ticks.erase(ticks.begin());
  while (ticks.size() > 1 && ticks[ticks.size() - 2] >= hi * (1 - 1e-9)) ticks.pop_back();
  return ticks;
}

std::string tickText(double value, double step) {
  const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, std::fabs(value) < step * 1e-6 ? 0.0 : value);
  return text;
}

void drawAxes(Canvas* canvas, const PlotSpec& spec, const PlotArea& area) {
  const double x_step = tickStep(area.x_min, area.x_max, 8), y_step = tickStep(area.y_min, area.y_max, 6);
  for (double x = area.x_min; x <= area.x_max + x_step * 1e-6; x += x_step) {
    const double px = area.pixelX(x);
    canvas->line(px, area.top, px, area.bottom, 0.5, kGridGrey);
    canvas->fillRect(px - 1, area.bottom, px + 1, area.bottom + 6, kBlack);
    const std::string label = tickText(x, x_step);
    canvas->text(px - textWidth(label) / 2, area.bottom + 10, label, kBlack);
  }
  std::vector<double> y_ticks;
  if (area.log_y) {
    y_ticks = logTicks(area.y_min, area.y_max);
  } else {
    for (double y = area.y_min; y <= area.y_max + y_step * 1e-6; y += y_step) y_ticks.push_back(y);
  }
  for (double y : y_ticks) {
    const double py = area.pixelY(y);
    canvas->line(area.left, py, area.right, py, 0.5, kGridGrey);
    canvas->fillRect(area.left - 6, py - 1, area.left, py + 1, kBlack);
    char log_label[32];
    std::snprintf(log_label, sizeof log_label, "%g", y);
    const std::string label = area.log_y ? std::string(log_label) : tickText(y, y_step);
    canvas->text(area.left - 10 - textWidth(label), py - kTextHeight / 2, label, kBlack);
  }
  canvas->fillRect(area.left - 1, area.top, area.left + 1, area.bottom + 1, kBlack);
  canvas->fillRect(area.left - 1, area.bottom - 1, area.right, area.bottom + 1, kBlack);
  canvas->text((spec.width - textWidth(spec.title)) / 2, 14, spec.title, kBlack);
  canvas->text((area.left + area.right - textWidth(spec.x_label)) / 2, area.bottom + 38, spec.x_label, kBlack);
  canvas->text(18, (area.top + area.bottom + textWidth(spec.y_label)) / 2, spec.y_label, kBlack, true);
}

// Whether point i can be drawn: finite, and positive on a logarithmic axis.
bool drawable(const PlotSpec& spec, const PlotSeries& series, size_t i) {
  return std::isfinite(series.x[i]) && std::isfinite(series.y[i]) && (!spec.log_y || series.y[i] > 0);
}

void drawLegend(Canvas* canvas, const PlotSpec& spec, const PlotArea& area) {
  double widest = 0;
  for (const PlotSeries& series : spec.series) widest = std::max(widest, textWidth(series.name));
  // Top left: speed-against-error curves rise to the right, so that corner is the emptiest.
  const double x = area.left + 18, row_height = kTextHeight + 10;
  canvas->fillRect(x - 10, area.top + 6, x + widest + 42, area.top + 14 + row_height * spec.series.size(), kGridGrey);
  for (size_t s = 0; s < spec.series.size(); ++s) {
    const double y = area.top + 14 + row_height * s;
    canvas->line(x, y + kTextHeight / 2, x + 24, y + kTextHeight / 2, kLineRadius, spec.series[s].colour);
    canvas->text(x + 32, y, spec.series[s].name, kBlack);
  }
}

}  // namespace

std::array<uint8_t, 3> seriesColour(size_t index) {
  // Okabe & Ito's palette, darkened yellow so it shows on white.
  static const Colour kColours[] = {{0, 114, 178},  {213, 94, 0},  {0, 158, 115},   {204, 121, 167},
                                    {86, 180, 233}, {230, 159, 0}, {120, 120, 120}, {170, 150, 0}};
  return kColours[index % 8];
}

PlotArea plotArea(const PlotSpec& spec) {
  PlotArea area;
  area.left = 110;
  area.top = 44;
  area.right = double(spec.width) - 30;
  area.bottom = double(spec.height) - 64;
  double x_lo = INFINITY, x_hi = -INFINITY, y_lo = INFINITY, y_hi = -INFINITY;
  for (const PlotSeries& series : spec.series) {
    for (size_t i = 0; i < series.x.size() && i < series.y.size(); ++i) {
      if (!drawable(spec, series, i)) continue;
      x_lo = std::min(x_lo, series.x[i]), x_hi = std::max(x_hi, series.x[i]);
      y_lo = std::min(y_lo, series.y[i]), y_hi = std::max(y_hi, series.y[i]);
    }
  }
  // Room above the highest point for the legend box: about 6% of the height per entry.
  const double legend = 0.06 * double(std::max<size_t>(1, spec.series.size()));
  niceRange(&x_lo, &x_hi, 8);
  area.log_y = spec.log_y && y_lo <= y_hi;
  if (area.log_y) {
    y_hi *= std::pow(y_hi / y_lo * 1.2, legend);
    const std::vector<double> ticks = logTicks(y_lo / 1.1, y_hi);
    y_lo = ticks.front(), y_hi = ticks.back();
  } else {
    if (y_lo <= y_hi) y_hi += legend * (y_hi - y_lo);
    niceRange(&y_lo, &y_hi, 6);
  }
  area.x_min = x_lo, area.x_max = x_hi, area.y_min = y_lo, area.y_max = y_hi;
  return area;
}

Rgba8Image drawPlot(const PlotSpec& spec_in) {
  PlotSpec spec = spec_in;
  spec.width = std::max(spec.width, 200u);
  spec.height = std::max(spec.height, 150u);
  Canvas canvas(spec.width, spec.height);
  const PlotArea area = plotArea(spec);
  drawAxes(&canvas, spec, area);
  for (const PlotSeries& series : spec.series) {
    const size_t n = std::min(series.x.size(), series.y.size());
    for (size_t i = 1; i < n; ++i) {
      if (!drawable(spec, series, i - 1) || !drawable(spec, series, i)) continue;
      canvas.line(area.pixelX(series.x[i - 1]), area.pixelY(series.y[i - 1]), area.pixelX(series.x[i]),
                  area.pixelY(series.y[i]), kLineRadius, series.colour);
    }
  }
  drawLegend(&canvas, spec, area);
  for (const PlotSeries& series : spec.series) {
    for (size_t i = 0; i < std::min(series.x.size(), series.y.size()); ++i) {
      if (drawable(spec, series, i))
        canvas.disc(area.pixelX(series.x[i]), area.pixelY(series.y[i]), kPointRadius, series.colour);
    }
  }
  // Labels last, beside (not on) their points, so they stay legible and the points stay whole.
  for (const PlotSeries& series : spec.series) {
    for (size_t i = 0; i < std::min(series.x.size(), series.labels.size()); ++i) {
      if (!drawable(spec, series, i)) continue;
      canvas.text(area.pixelX(series.x[i]) + kPointRadius + 3,
                  area.pixelY(series.y[i]) - kPointRadius - kTextHeight - 1, series.labels[i], kGrey);
    }
  }
  return canvas.take();
}

PlotSpec benchmarkPlotSpec(const BenchmarkReport& report) {
  PlotSpec spec;
  const bool against_psnr = !report.reference.empty();
  char title[256];
  std::snprintf(title, sizeof title, "%s, %ux%u: frame time against %s", report.device_name.c_str(), report.width,
                report.height, against_psnr ? "error" : "term count");
  spec.title = title;
  if (!report.complete) spec.title += " (INCOMPLETE: " + std::to_string(report.rows.size()) + " rows, see the error)";
  const bool all_pixels = std::string(psnrPixels(report)) == "all";
  spec.x_label = !against_psnr ? "terms"
                 : all_pixels ? "PSNR (dB) over all pixels of the reference views (no background marked); labels: terms"
                              : "PSNR (dB) over the reference views' foreground; labels: terms";
  spec.y_label = "frame time (ms, median)";
  double fastest = INFINITY, slowest = 0;
  for (const BenchmarkRow& row : report.rows) {
    if (row.frame_ms_median > 0) fastest = std::min(fastest, row.frame_ms_median);
    slowest = std::max(slowest, row.frame_ms_median);
  }
  spec.log_y = slowest > 8 * fastest;
  if (spec.log_y) spec.y_label = "frame time (ms, median, log scale)";
  for (const BenchmarkRow& row : report.rows) {
    const std::string name = row.mode + " / " + row.format + (row.culling ? "" : " / no culling") +
                             (row.backface ? "" : " / back faces drawn");
    auto it = std::find_if(spec.series.begin(), spec.series.end(), [&](const PlotSeries& s) { return s.name == name; });
    if (it == spec.series.end()) {
      spec.series.push_back({name, seriesColour(spec.series.size()), {}, {}, {}});
      it = spec.series.end() - 1;
    }
    it->x.push_back(against_psnr ? row.psnr_db : double(row.terms));
    it->y.push_back(row.frame_ms_median);
    it->labels.push_back(std::to_string(row.terms));
  }
  return spec;
}

Rgba8Image drawBenchmarkPlot(const BenchmarkReport& report) { return drawPlot(benchmarkPlotSpec(report)); }

}  // namespace lfm::app
