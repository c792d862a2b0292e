// `maic report DIR`: runs the report program shipped with maic (report/maic_report.py) on
// DIR/results.h5. What a table means and how it is plotted lives in that program, not in the
// core; the core only finds it, finds a Python that can run it, and passes DIR on.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace maic::cli {

struct ReportOptions {
  std::string dir;     // the output directory of `maic run`
  std::string output;  // where the report goes; empty: the program's default (DIR/report)
  std::string python;  // interpreter to use; empty: MAIC_PYTHON, else the first usable python3
};

// Where the report program is looked for, in order: the build tree's source tree for a maic
// run from its build tree, then <prefix>/share/maic/report beside the running binary.
std::vector<std::filesystem::path> report_program_candidates();

// Exit status: 0 written; 2 DIR or results.h5 missing (or the program refused its input);
// 1 no report program, no usable Python (the message names the Debian packages), or the
// program failed; 130 interrupted.
int cmd_report(const ReportOptions& opts, const std::atomic<bool>& cancel);

}  // namespace maic::cli
