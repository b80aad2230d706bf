#pragma once
// lfmconvert's report: the JSON written by --report (and into the .lfm's META "stats"), and the
// summary table printed on stdout.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "offline/convert/convert.h"

namespace lfm {

struct ConvertTotals {
  uint64_t lfm_file_bytes = 0;  // the written .lfm, Draco geometry included
  double total_seconds = 0;
};

// With timings false, only what the inputs and settings determine (no times, memory or file
// size): what goes into the .lfm's META, so the file is the same bytes at any thread count.
nlohmann::json convertReportJson(const ConvertReport& report, const ConvertTotals& totals, bool timings = true);
std::string convertReportTable(const ConvertReport& report, const ConvertTotals& totals);

}  // namespace lfm
