#pragma once
// A job's [coin] section (README.md, "Coin and medal dies"): the coin face
// composed around the job's relief (the portrait), and the struck coin seen
// from the simulated die cut.
#include "job_reader.hpp"

#include "basso/core/height_field.hpp"
#include "basso/design/coin.hpp"

#include <filesystem>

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

/// coin.png: the struck coin of `cut`, shaded as `face` (the coin face).
void write_coin_png(const std::filesystem::path& path, const HeightField& cut,
                    const HeightField& face);

} // namespace basso::cli
