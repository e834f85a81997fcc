#pragma once
// report.html of `basso run` (html_report.hpp): the cut, the relief as
// designed, the deviation and, for a die, the struck coin; every operation's
// toolpath; the summary from report.json; the PNG previews of the folder.
#include "job_pipeline.hpp"
#include "job_spec.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace basso::cli {

/// Writes folder/report.html for the job: `report_json` is report.json's
/// text; the PNGs among `outputs` (already written in `folder`) are embedded.
/// Throws InputError.
void write_job_html(const std::filesystem::path& folder, const JobSpec& job, const JobResult& r,
                    const std::string& report_json, const std::vector<std::string>& outputs);

} // namespace basso::cli
