#pragma once
// A job's [coin] section (README.md, "Coin and medal dies"): the coin face
// composed around the job's relief (the portrait), and the struck coin seen
// from the simulated die cut.
#include "job_reader.hpp"

#include "basso/core/height_field.hpp"
#include "basso/design/coin.hpp"
#include "basso/tool/cutter.hpp"
#include "basso/toolpath/rest_region.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace basso::cli {

/// Reads [coin], [coin.rim], [coin.beads], [coin.portrait] and every
/// [[coin.legend]] of table `t` (prefix "coin"); font files resolve from
/// `folder`. Every legend is laid out with its font now, so a missing font,
/// an empty legend or one longer than its arc fails before any work, naming
/// the job file, line and key.
design::CoinSpec read_coin(JobTable& t, const std::filesystem::path& folder);

/// compose_coin for a job: errors name the job file and the [coin] key.
design::CoinFace compose_job_coin(const design::CoinSpec& spec, const HeightField& portrait,
                                  const std::filesystem::path& job_file);

/// The coin the die `cut` (the simulated stock, machine Z <= 0, mirrored in
/// X) strikes: heights -Z, mirrored back in X. Same grid as `cut`.
HeightField struck_coin(const HeightField& cut);

/// An operation's `elements` key ("lettering,beads": any of rim, beads,
/// portrait, lettering): the finishing cuts only there. Empty if absent.
/// Throws (through `t`) for an unknown element or a job without [coin].
std::vector<std::string> read_coin_elements(JobTable& t, bool job_has_coin);

/// The cells of `elements` of `face` on the machine grid `relief_z` (the
/// face centred on it, mirrored in X for a die), grown by the radius of
/// `cutter` at the elements' height plus one cell.
std::shared_ptr<const toolpath::RestRegion> coin_region(const design::CoinFace& face,
                                                        const std::vector<std::string>& elements,
                                                        const tool::Cutter& cutter,
                                                        const HeightField& relief_z, bool die);

/// How much of one element the job's tools cut: the share of its cells
/// where the final cut leaves at most the tolerance.
struct CoinElementCut {
    std::string name;
    std::size_t cells = 0;
    double cut_fraction = 0.0;
};

/// Per element of `face` (those it has): the final cut's leftover
/// (`leftover`, on the stock grid) read under each element cell.
std::vector<CoinElementCut> coin_element_cuts(const design::CoinFace& face,
                                              const HeightField& leftover,
                                              const HeightField& relief_z, bool die,
                                              double tolerance_mm);

/// report.json's "coin" value: the elements' cuts and warnings (an element
/// the tools cut less than 90 % of).
std::string coin_report_json(const std::vector<CoinElementCut>& cuts);
/// One summary line per element, with a warning where the cut is short.
std::string coin_summary_text(const std::vector<CoinElementCut>& cuts);

/// coin.png: the struck coin of `cut`, shaded as `face` (the coin face).
void write_coin_png(const std::filesystem::path& path, const HeightField& cut,
                    const HeightField& face);

} // namespace basso::cli
