// SPDX-License-Identifier: Apache-2.0
#pragma once
// Logging behind a plain interface, so spdlog's headers stay in one translation unit.
#include <string>
#include <vector>

namespace scree::log {
void info(const std::string& message);
void warn(const std::string& message);
void error(const std::string& message);
// Rewrites one status line in place on a terminal (or prints it as a line otherwise).
void progress(const std::string& line);
void endProgress();
void setQuiet(bool quiet);
// Every warning this process has issued, in order (sphprep writes them to prep.json).
std::vector<std::string> warningsIssued();
}  // namespace scree::log
