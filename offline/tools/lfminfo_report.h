#pragma once
// What `lfminfo` prints: version, chunk table, sizes and the META statistics of an .lfm file,
// as text or JSON; with validate, the result of a full strict read (every checksum and
// cross-reference) as well.

#include <iosfwd>
#include <string>

namespace lfm {

struct InfoOptions {
  bool json = false;
  bool validate = false;
};

// Writes the report to out and any error to err; returns the process exit code (exit_codes.h).
int runLfmInfo(const std::string& path, const InfoOptions& options, std::ostream& out, std::ostream& err);

}  // namespace lfm
