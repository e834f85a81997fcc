#include "job_html.hpp"

#include "job_coin.hpp"

#include <algorithm>

namespace basso::cli {

namespace {

/// The cut as the deviation compared it (on the relief's grid: relief +
/// leftover - gouge), and the signed deviation (leftover - gouge).
void cut_on_relief_grid(const JobResult& r, HeightField& cut, HeightField& deviation)
{
    cut = r.relief_z;
    deviation = r.relief_z;
    for (std::size_t i = 0; i < cut.size(); ++i) {
        const float d = r.deviation.leftover.heights()[i] - r.deviation.gouge.heights()[i];
        deviation.heights()[i] = d;
        cut.heights()[i] += d;
    }
}

} // namespace

PageData job_page_data(const JobSpec& job, const JobResult& r)
{
    PageInput page;
    const double base = -r.stock.thickness;
    HeightField cut, deviation;
    cut_on_relief_grid(r, cut, deviation);
    page.surfaces.push_back({"cut", "Simulated cut", &r.cut, 0.0, 0.0, false, nullptr, base});
    page.surfaces.push_back(
        {"relief", "Relief as designed", &r.relief_z, 0.0, 0.0, false, nullptr, base});
    // Full colour at the leftover 95 % of the cells inside the boundary keep
    // (outside it the stock is left on purpose) and at the deepest gouge.
    const double tol2 = 2.0 * job.tolerance_mm;
    page.surfaces.push_back({"deviation", "Deviation", &cut, 0.0, 0.0, false, &deviation, base,
                             std::max(r.final_deviation.p95_leftover, tol2),
                             std::max(r.final_deviation.max_gouge, tol2)});
    HeightField coin;
    if (job.die) {
        coin = struck_coin(r.cut);
        page.surfaces.push_back({"coin", "Struck coin", &coin, 0.0, 0.0, false, nullptr, -1.0});
    }
    for (std::size_t k = 0; k < r.planned.operation_programs.size() && k < job.operations.size();
         ++k)
        page.paths.push_back({job.operations[k].label(), &r.planned.operation_programs[k], -1});
    return page_data(page);
}

void write_job_html(const std::filesystem::path& folder, const JobSpec& job,
                    const std::string& report_json, const std::vector<std::string>& outputs,
                    const PageData& data)
{
    PageInput page;
    page.title = job.name;
    page.kind = "job";
    page.report_json = report_json;
    page.tolerance_mm = job.tolerance_mm;
    read_previews(page, folder, outputs);
    write_html_page(folder / "report.html", page, data);
}

} // namespace basso::cli
