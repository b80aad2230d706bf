// Argument parsing of lfmview's benchmark and screenshot commands: every bad input is an
// InvalidArgument (exit code 2) whose message names the option.
#include <gtest/gtest.h>

#include "app/benchmark.h"
#include "app/cli_args.h"
#include "app/screenshot.h"

namespace lfm::app {
namespace {

void expectError(const Status& status, const std::string& names) {
  EXPECT_EQ(status.code(), StatusCode::InvalidArgument) << status.toString();
  EXPECT_NE(status.message().find(names), std::string::npos) << status.message() << " should name " << names;
}

TEST(CliArgs, UnsignedOptionRejectsNonNumbersAndOutOfRange) {
  for (const char* bad : {"", "abc", "-1", "5x", "1.5", " 3", "0", "10001", "99999999999999999999"}) {
    Result<uint64_t> parsed = cli::parseWholeNumber("--frames", bad, 1, 10000);
    ASSERT_FALSE(parsed.isOk()) << bad;
    expectError(parsed.status(), "--frames");
  }
  Result<uint64_t> parsed = cli::parseWholeNumber("--frames", "10000", 1, 10000);
  ASSERT_TRUE(parsed.isOk());
  EXPECT_EQ(parsed.value(), 10000u);
}

TEST(CliArgs, NameListAcceptsKnownNamesOnceEach) {
  const std::vector<std::string> allowed = {"multipass", "fused"};
  Result<std::vector<std::string>> both = cli::parseNameList("--modes", "fused,multipass", allowed);
  ASSERT_TRUE(both.isOk());
  EXPECT_EQ(both.value(), (std::vector<std::string>{"fused", "multipass"}));
  for (const char* bad : {"", "fused,", ",fused", "wireframe", "fused,fused", "Fused"}) {
    Result<std::vector<std::string>> parsed = cli::parseNameList("--modes", bad, allowed);
    ASSERT_FALSE(parsed.isOk()) << bad;
    expectError(parsed.status(), "--modes");
  }
}

Result<BenchmarkOptions> parseBenchmark(std::vector<std::string> args) {
  args.insert(args.begin(), "--benchmark");
  return parseBenchmarkArguments(args);
}

TEST(CliArgs, ParserReportsAMissingValue) {
  Result<BenchmarkOptions> parsed = parseBenchmark({"s.lfm", "--frames"});
  ASSERT_FALSE(parsed.isOk());
  expectError(parsed.status(), "--frames needs a value");
}

TEST(CliArgs, ValuesFollowTheOptionOrAnEqualsSign) {
  Result<BenchmarkOptions> parsed = parseBenchmark({"s.lfm", "--frames=5", "--warmup", "2", "--modes=fused"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  EXPECT_EQ(parsed.value().frames, 5u);
  EXPECT_EQ(parsed.value().warmup, 2u);
  EXPECT_EQ(parsed.value().modes, std::vector<std::string>{"fused"});
  Result<BenchmarkOptions> bad = parseBenchmark({"s.lfm", "--frames=0"});
  ASSERT_FALSE(bad.isOk());
  EXPECT_EQ(bad.status().message(), "--frames: '0' is not a whole number in 1 ... 10000");
}

TEST(CliArgs, DeviceIsAnIndexWhenAllDigitsElseAName) {
  Result<BenchmarkOptions> index = parseBenchmark({"s.lfm", "--device", "2"});
  ASSERT_TRUE(index.isOk()) << index.status().toString();
  EXPECT_EQ(index.value().common.device.index, 2);
  Result<BenchmarkOptions> name = parseBenchmark({"s.lfm", "--device=llvmpipe"});
  ASSERT_TRUE(name.isOk()) << name.status().toString();
  EXPECT_EQ(name.value().common.device.name, "llvmpipe");
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"s.lfm", "--device", ""}, std::vector<std::string>{"s.lfm", "--device"},
        std::vector<std::string>{"s.lfm", "--device", "1024"}}) {
    Result<BenchmarkOptions> parsed = parseBenchmark(bad);
    ASSERT_FALSE(parsed.isOk()) << bad.size();
    expectError(parsed.status(), "--device");
  }
}

TEST(CliArgs, BenchmarkDefaultsFollowTheProtocol) {
  Result<BenchmarkOptions> parsed = parseBenchmark({"scene.lfm"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  const BenchmarkOptions& o = parsed.value();
  EXPECT_EQ(o.scene, "scene.lfm");
  EXPECT_EQ(o.width, 1024u);
  EXPECT_EQ(o.height, 768u);
  EXPECT_EQ(o.modes, (std::vector<std::string>{"multipass", "fused"}));
  EXPECT_EQ(o.formats, (std::vector<std::string>{"bc1", "rgba8"}));
  EXPECT_EQ(o.culling, std::vector<std::string>{"on"});
  EXPECT_EQ(o.orbit, "framed");
  EXPECT_FALSE(o.common.validation);
}

TEST(CliArgs, BenchmarkCullingAndOrbit) {
  Result<BenchmarkOptions> parsed = parseBenchmark({"s.lfm", "--culling", "on,off", "--orbit", "half-out"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  EXPECT_EQ(parsed.value().culling, (std::vector<std::string>{"on", "off"}));
  EXPECT_EQ(parsed.value().orbit, "half-out");
  for (const std::vector<std::string>& bad :
       {std::vector<std::string>{"s.lfm", "--culling", "maybe"}, std::vector<std::string>{"s.lfm", "--culling", "on,on"},
        std::vector<std::string>{"s.lfm", "--orbit", "sideways"}}) {
    Result<BenchmarkOptions> refused = parseBenchmark(bad);
    ASSERT_FALSE(refused.isOk()) << bad[2];
    expectError(refused.status(), bad[1]);
  }
}

TEST(CliArgs, BenchmarkBackface) {
  Result<BenchmarkOptions> defaults = parseBenchmark({"s.lfm"});
  ASSERT_TRUE(defaults.isOk()) << defaults.status().toString();
  EXPECT_EQ(defaults.value().backface, (std::vector<std::string>{"on"}));
  Result<BenchmarkOptions> parsed = parseBenchmark({"s.lfm", "--backface", "on,off"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  EXPECT_EQ(parsed.value().backface, (std::vector<std::string>{"on", "off"}));
  for (const char* bad : {"maybe", "on,on", ""}) {
    Result<BenchmarkOptions> refused = parseBenchmark({"s.lfm", "--backface", bad});
    ASSERT_FALSE(refused.isOk()) << bad;
    expectError(refused.status(), "--backface");
  }
}

// --term-lod shares --culling's and --backface's on/off list rule; rows follow the order given.
TEST(CliArgs, BenchmarkTermLod) {
  Result<BenchmarkOptions> defaults = parseBenchmark({"s.lfm"});
  ASSERT_TRUE(defaults.isOk()) << defaults.status().toString();
  EXPECT_EQ(defaults.value().term_lod, (std::vector<std::string>{"off"}));
  for (const std::vector<std::string>& given :
       {std::vector<std::string>{"off", "on"}, std::vector<std::string>{"on", "off"}, std::vector<std::string>{"on"}}) {
    const std::string list = given.size() == 1 ? given[0] : given[0] + "," + given[1];
    Result<BenchmarkOptions> parsed = parseBenchmark({"s.lfm", "--term-lod", list});
    ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
    EXPECT_EQ(parsed.value().term_lod, given) << list;
  }
  for (const char* bad : {"maybe", "off,off", "", "on,", "Off"}) {
    Result<BenchmarkOptions> refused = parseBenchmark({"s.lfm", "--term-lod", bad});
    ASSERT_FALSE(refused.isOk()) << bad;
    expectError(refused.status(), "--term-lod");
  }
}

TEST(CliArgs, BenchmarkParsesEveryOption) {
  Result<BenchmarkOptions> parsed = parseBenchmark(
      {"--reference", "t.json", "s.lfm",   "--width",      "128",       "--height", "96",     "--frames", "3",
       "--warmup",    "0",      "--modes", "fused",        "--formats", "rgba8",    "--json", "b.json",   "--csv",
       "b.csv",       "--plot", "b.png",   "--validation", "--quiet",   "--device", "1"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  const BenchmarkOptions& o = parsed.value();
  EXPECT_EQ(o.reference, "t.json");
  EXPECT_EQ(o.scene, "s.lfm");
  EXPECT_EQ(o.width, 128u);
  EXPECT_EQ(o.height, 96u);
  EXPECT_EQ(o.frames, 3u);
  EXPECT_EQ(o.warmup, 0u);
  EXPECT_EQ(o.modes, std::vector<std::string>{"fused"});
  EXPECT_EQ(o.formats, std::vector<std::string>{"rgba8"});
  EXPECT_TRUE(o.formats_given);
  EXPECT_EQ(o.json_path, "b.json");
  EXPECT_EQ(o.csv_path, "b.csv");
  EXPECT_EQ(o.plot_path, "b.png");
  EXPECT_TRUE(o.common.validation);
  EXPECT_TRUE(o.common.quiet);
  EXPECT_EQ(o.common.device.index, 1);
}

// --gpu-timeout-ms wins; without it the 20 s of a 1024 x 768, 3-term frame grows with the largest
// frame's pixels and with the term count, never below 20 s and never above an hour.
TEST(CliArgs, GpuTimeoutIsTheOptionOrScalesWithTheWork) {
  Result<BenchmarkOptions> parsed = parseBenchmark({"s.lfm", "--gpu-timeout-ms", "1500"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  EXPECT_EQ(parsed.value().gpu_timeout_ms, 1500u);
  EXPECT_EQ(parseBenchmark({"s.lfm"}).value().gpu_timeout_ms, 0u);
  EXPECT_EQ(gpuTimeoutMs(1500, 4096ull * 4096, 63), 1500u);
  EXPECT_EQ(gpuTimeoutMs(0, 128 * 96, 0), 20000u);
  EXPECT_EQ(gpuTimeoutMs(0, 1024 * 768, 3), 20000u);
  EXPECT_EQ(gpuTimeoutMs(0, 2048 * 1536, 3), 80000u);  // 4 x the pixels
  EXPECT_EQ(gpuTimeoutMs(0, 1024 * 768, 7), 40000u);   // 8 layers instead of 4
  EXPECT_EQ(gpuTimeoutMs(0, 16384ull * 16384, 63), 3600000u);
}

TEST(CliArgs, BenchmarkErrorsNameTheOption) {
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{}, "scene file"},
      {{"a.lfm", "b.lfm"}, "more than one scene"},
      {{"s.lfm", "--frames", "0"}, "--frames"},
      {{"s.lfm", "--width", "0"}, "--width"},
      {{"s.lfm", "--height", "big"}, "--height"},
      {{"s.lfm", "--modes", "wireframe"}, "--modes"},
      {{"s.lfm", "--formats", "bc7"}, "--formats"},
      {{"s.lfm", "--json"}, "--json needs a value"},
      {{"s.lfm", "--fps", "3"}, "--fps"},
      {{"s.lfm", "--gpu-timeout-ms", "0"}, "--gpu-timeout-ms"},
      {{"s.lfm", "--up", "w"}, "--up"},
      {{"s.lfm", "--up", "auto-z"}, "--up"},
  };
  for (const auto& [args, names] : cases) {
    Result<BenchmarkOptions> parsed = parseBenchmark(args);
    ASSERT_FALSE(parsed.isOk()) << names;
    expectError(parsed.status(), names);
  }
}

// --up takes an axis with or without its sign, a negative one as the next argument too (--up -y),
// and defaults to auto.
TEST(CliArgs, UpAxisOfTheOrbits) {
  EXPECT_EQ(parseBenchmark({"s.lfm"}).value().up, "auto");
  for (const std::string axis : {"x", "-y", "+z", "auto"}) {
    Result<BenchmarkOptions> separate = parseBenchmark({"s.lfm", "--up", axis});
    ASSERT_TRUE(separate.isOk()) << axis << ": " << separate.status().toString();
    EXPECT_EQ(separate.value().up, axis);
    Result<BenchmarkOptions> joined = parseBenchmark({"s.lfm", "--up=" + axis});
    ASSERT_TRUE(joined.isOk()) << axis << ": " << joined.status().toString();
    EXPECT_EQ(joined.value().up, axis);
  }
  Result<ScreenshotOptions> shot =
      parseScreenshotArguments(std::vector<std::string>{"--screenshot", "o.png", "s.lfm", "--up", "-x"});
  ASSERT_TRUE(shot.isOk()) << shot.status().toString();
  EXPECT_EQ(shot.value().up, "-x");
}

TEST(CliArgs, ScreenshotParsesAndRejects) {
  Result<ScreenshotOptions> parsed = parseScreenshotArguments(std::vector<std::string>{
      "--screenshot", "out.png", "s.lfm", "--camera", "t.json", "--frame", "2", "--terms", "1", "--mode", "fused"});
  ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
  EXPECT_EQ(parsed.value().out, "out.png");
  EXPECT_EQ(parsed.value().scene, "s.lfm");
  EXPECT_EQ(parsed.value().camera, "t.json");
  EXPECT_EQ(parsed.value().frame, 2u);
  EXPECT_EQ(parsed.value().terms, 1u);
  EXPECT_TRUE(parsed.value().fused);
  const std::pair<std::vector<std::string>, std::string> cases[] = {
      {{"--screenshot", "out.png"}, "scene file"},
      {{"--screenshot"}, "--screenshot needs a value"},
      {{"--screenshot", "o.png", "s.lfm", "--mode", "deferred"}, "--mode"},
      {{"--screenshot", "o.png", "s.lfm", "--terms", "-1"}, "--terms"},
      {{"--screenshot", "o.png", "s.lfm", "--frames", "1"}, "--frames"},
      {{"--screenshot", "o.png", "s.lfm", "--up", "up"}, "--up"},
  };
  for (const auto& [args, names] : cases) {
    Result<ScreenshotOptions> bad = parseScreenshotArguments(args);
    ASSERT_FALSE(bad.isOk()) << names;
    expectError(bad.status(), names);
  }
}

// A value that looks like an option is still the value of the option before it: an output file
// may be called "--benchmark" (lfmview's main picks the command from the first argument only).
TEST(CliArgs, ValuesMayLookLikeCommands) {
  for (const std::vector<std::string>& args : {std::vector<std::string>{"s.lfm", "--json", "--benchmark"},
                                               std::vector<std::string>{"s.lfm", "--json=--benchmark"}}) {
    Result<BenchmarkOptions> parsed = parseBenchmark(args);
    ASSERT_TRUE(parsed.isOk()) << parsed.status().toString();
    EXPECT_EQ(parsed.value().json_path, "--benchmark");
    EXPECT_EQ(parsed.value().scene, "s.lfm");
  }
  Result<ScreenshotOptions> shot = parseScreenshotArguments(
      std::vector<std::string>{"--screenshot", "--benchmark", "s.lfm", "--camera=--list-devices"});
  ASSERT_TRUE(shot.isOk()) << shot.status().toString();
  EXPECT_EQ(shot.value().out, "--benchmark");
  EXPECT_EQ(shot.value().camera, "--list-devices");
  EXPECT_EQ(shot.value().scene, "s.lfm");
}

// --help and --version after the command are the command's to answer, with no scene needed.
TEST(CliArgs, HelpAndVersionAfterTheCommandAreRequests) {
  Result<BenchmarkOptions> help = parseBenchmark({"--help"});
  ASSERT_TRUE(help.isOk()) << help.status().toString();
  EXPECT_EQ(help.value().common.request, cli::Request::Help);
  Result<BenchmarkOptions> version = parseBenchmark({"s.lfm", "--version"});
  ASSERT_TRUE(version.isOk()) << version.status().toString();
  EXPECT_EQ(version.value().common.request, cli::Request::Version);
  Result<ScreenshotOptions> shot = parseScreenshotArguments(std::vector<std::string>{"--screenshot", "o.png", "-h"});
  ASSERT_TRUE(shot.isOk()) << shot.status().toString();
  EXPECT_EQ(shot.value().common.request, cli::Request::Help);
  Result<BenchmarkOptions> run = parseBenchmark({"s.lfm"});
  ASSERT_TRUE(run.isOk());
  EXPECT_EQ(run.value().common.request, cli::Request::Run);
}

TEST(CliArgs, ResizedCameraScalesIntrinsicsPerAxis) {
  renderer::ViewCamera camera;
  camera.width = 100;
  camera.height = 50;
  camera.fx = 120;
  camera.fy = 110;
  camera.cx = 49;
  camera.cy = 26;
  const renderer::ViewCamera both = resizedCamera(camera, 200, 150);
  EXPECT_EQ(both.width, 200u);
  EXPECT_EQ(both.height, 150u);
  EXPECT_DOUBLE_EQ(both.fx, 240);
  EXPECT_DOUBLE_EQ(both.cx, 98);
  EXPECT_DOUBLE_EQ(both.fy, 330);
  EXPECT_DOUBLE_EQ(both.cy, 78);
  const renderer::ViewCamera width_only = resizedCamera(camera, 50, 0);  // height follows: 25
  EXPECT_EQ(width_only.height, 25u);
  EXPECT_DOUBLE_EQ(width_only.fy, 55);
  const renderer::ViewCamera same = resizedCamera(camera, 0, 0);
  EXPECT_EQ(same.width, 100u);
  EXPECT_DOUBLE_EQ(same.fx, 120);
}

}  // namespace
}  // namespace lfm::app

namespace lfm::app {
namespace {

// With --validation, a message from the layer turns success into a failure (exit 1), and an
// earlier failure keeps its own code. No device needed: the session holds no renderer here.
TEST(CliArgs, ValidationMessagesFailTheCommand) {
  RenderSession clean;
  EXPECT_EQ(finishRenderSession(&clean, 0), 0);
  RenderSession reported;
  reported.messages->warnings_and_errors.push_back("VUID-test: a made-up message");
  EXPECT_EQ(finishRenderSession(&reported, 0), 1);
  RenderSession failed;
  failed.messages->warnings_and_errors.push_back("VUID-test: a made-up message");
  EXPECT_EQ(finishRenderSession(&failed, 4), 4);
}

}  // namespace
}  // namespace lfm::app
