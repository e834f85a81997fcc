#pragma once
// report.html of `basso run` (html_report.hpp): the cut, the relief as
// designed, the deviation and, for a die, the struck coin; every operation's
// toolpath; the summary from report.json; the PNG previews of the folder.
#include "html_report.hpp"
#include "job_pipeline.hpp"
#include "job_spec.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace basso::cli {

/// report.html's slow part: the surfaces (cut, relief, deviation, struck coin)
/// and every operation's toolpath, sampled and encoded. Needs no output file,
/// so it runs beside the writing of the others. Throws InputError.
PageData job_page_data(const JobSpec& job, const JobResult& r);

/// Writes folder/report.html for the job with `data` (job_page_data):
/// `report_json` is report.json's text; the PNGs among `outputs` (already
/// written in `folder`) are embedded. Throws InputError.
void write_job_html(const std::filesystem::path& folder, const JobSpec& job,
                    const std::string& report_json, const std::vector<std::string>& outputs,
                    const PageData& data);

} // namespace basso::cli
