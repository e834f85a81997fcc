#pragma once
// The writing half of `basso run`: every output file, report.json and the
// summary on stdout.
#include "job_pipeline.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace basso::cli {

/// Writes relief.exr, relief.png, relief.stl, the G-code, cut.exr, cut.png,
/// deviation.png, toolpath.png, report.json and report.html into `folder` (which exists).
/// Adds a "write outputs" step to result.steps. Returns the file names
/// written, in order. Throws InputError.
std::vector<std::string> write_job_outputs(const JobSpec& job, JobResult& result,
                                           const std::filesystem::path& folder,
                                           const Progress& progress);

/// report.json: the job, relief, stock, per operation plan and simulation
/// figures, G-code files, final deviation, step times (lengths mm, times s).
std::string job_report_json(const JobSpec& job, const JobResult& result,
                            const std::vector<std::string>& outputs);

/// A rest operation's estimated seconds inside its rest region: its
/// feed-rate time there (MillStats::rest_use) times the operation's
/// acceleration-aware estimate over its plain feed-rate time. 0 without a
/// simulated time.
double rest_estimated_s(const OperationResult& op);

/// The human summary: one line per operation, the deviation, where time went.
void print_job_summary(const JobSpec& job, const JobResult& result,
                       const std::filesystem::path& folder);

} // namespace basso::cli
