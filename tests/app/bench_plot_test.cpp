// The benchmark plot: the requested size, points where the area's mapping puts them, in their
// series' colour, and a PNG that reads back the same.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/bench_plot.h"
#include "app/png_io.h"

namespace lfm::app {
namespace {

std::array<uint8_t, 3> pixelAt(const Rgba8Image& image, double x, double y) {
  const size_t i = (size_t(y) * image.width + size_t(x)) * 4;
  return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]};
}

PlotSpec twoSeries() {
  PlotSpec spec;
  spec.title = "test";
  spec.x_label = "PSNR (dB)";
  spec.y_label = "ms";
  spec.width = 640;
  spec.height = 480;
  spec.series.push_back({"a", seriesColour(0), {20, 25, 30}, {1, 2, 4}, {"0", "1", "2"}});
  spec.series.push_back({"b", seriesColour(1), {21, 26, 31}, {8, 12, 20}, {"0", "1", "2"}});
  return spec;
}

TEST(BenchPlot, PointsHaveTheirSeriesColour) {
  const PlotSpec spec = twoSeries();
  const Rgba8Image image = drawPlot(spec);
  ASSERT_EQ(image.width, 640u);
  ASSERT_EQ(image.height, 480u);
  ASSERT_EQ(image.pixels.size(), 640u * 480 * 4);
  const PlotArea area = plotArea(spec);
  for (const PlotSeries& series : spec.series) {
    for (size_t i = 0; i < series.x.size(); ++i) {
      const double px = area.pixelX(series.x[i]), py = area.pixelY(series.y[i]);
      ASSERT_TRUE(px > area.left && px < area.right && py > area.top && py < area.bottom) << series.name << i;
      EXPECT_EQ(pixelAt(image, px, py), series.colour) << series.name << " point " << i;
    }
  }
  // Half way along series a's first segment the line is drawn (a point's disc is 5 px, the
  // segment much longer), and the background far from everything is white.
  const double mx = 0.5 * (area.pixelX(20) + area.pixelX(25)), my = 0.5 * (area.pixelY(1) + area.pixelY(2));
  EXPECT_EQ(pixelAt(image, mx, my), spec.series[0].colour);
  EXPECT_EQ(pixelAt(image, 2, image.height - 2), (std::array<uint8_t, 3>{255, 255, 255}));
}

TEST(BenchPlot, AreaCoversEveryPointWithRoundTicks) {
  const PlotArea area = plotArea(twoSeries());
  EXPECT_LE(area.x_min, 20);
  EXPECT_GE(area.x_max, 31);
  EXPECT_LE(area.y_min, 1);
  EXPECT_GE(area.y_max, 20);
  EXPECT_LT(area.x_max - area.x_min, 30);  // not widened beyond reason
}

TEST(BenchPlot, NonFinitePointsAndEmptySpecsDoNotBreakIt) {
  PlotSpec spec = twoSeries();
  spec.series[0].x[1] = std::numeric_limits<double>::infinity();
  spec.series[1].y[0] = NAN;
  EXPECT_EQ(drawPlot(spec).width, 640u);
  PlotSpec empty;
  const Rgba8Image image = drawPlot(empty);
  EXPECT_EQ(image.width, empty.width);
}

TEST(BenchPlot, BenchmarkPlotHasOneSeriesPerModeAndFormat) {
  BenchmarkReport report;
  report.reference = "t.json";
  for (const char* mode : {"multipass", "fused"}) {
    for (uint32_t terms = 0; terms < 3; ++terms) {
      BenchmarkRow row;
      row.terms = terms;
      row.mode = mode;
      row.format = "bc1";
      row.frame_ms_median = 1 + terms;
      row.psnr_db = 25 + terms;
      report.rows.push_back(row);
    }
  }
  const PlotSpec spec = benchmarkPlotSpec(report);
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_EQ(spec.series[1].name, "fused / bc1");
  EXPECT_EQ(spec.series[1].x, (std::vector<double>{25, 26, 27}));
  EXPECT_EQ(spec.series[1].labels, (std::vector<std::string>{"0", "1", "2"}));
  report.reference.clear();
  EXPECT_EQ(benchmarkPlotSpec(report).series[0].x, (std::vector<double>{0, 1, 2}));  // against terms
}

TEST(BenchPlot, WritesAPngThatReadsBack) {
  const std::string path =
      (std::filesystem::path(::testing::TempDir()) / ("bench_plot_" + std::to_string(::getpid()) + ".png")).string();
  const Rgba8Image image = drawPlot(twoSeries());
  ASSERT_TRUE(writePng(path, image).isOk());
  Result<Rgba8Image> read = readImageRgba8(path);
  ASSERT_TRUE(read.isOk()) << read.status().toString();
  EXPECT_EQ(read.value().width, image.width);
  EXPECT_EQ(read.value().pixels, image.pixels);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace lfm::app

namespace lfm::app {
namespace {

TEST(BenchPlot, LogAxisSpacesDecadesEvenly) {
  PlotSpec spec;
  spec.log_y = true;
  spec.series.push_back({"a", seriesColour(2), {0, 1, 2}, {1, 10, 100}, {}});
  spec.series.push_back({"b", seriesColour(3), {0, 1}, {-1, 5}, {}});  // y <= 0 cannot be drawn: left out
  const PlotArea area = plotArea(spec);
  ASSERT_TRUE(area.log_y);
  EXPECT_NEAR(area.pixelY(10), 0.5 * (area.pixelY(1) + area.pixelY(100)), 1e-9);
  const Rgba8Image image = drawPlot(spec);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(pixelAt(image, area.pixelX(spec.series[0].x[i]), area.pixelY(spec.series[0].y[i])), seriesColour(2)) << i;
  }
  EXPECT_EQ(pixelAt(image, area.pixelX(1), area.pixelY(5)), seriesColour(3));
}

}  // namespace
}  // namespace lfm::app
