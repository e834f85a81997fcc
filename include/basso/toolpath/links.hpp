#pragma once
/// Links: joining fitted passes into one toolpath. Between passes the tool
/// stays down when that is safe, otherwise it retracts to the safe height,
/// rapids over and enters again: down a ramp along the start of the next
/// pass when ramp_deg > 0 and a safe ramp exists, else a vertical plunge.
#include "basso/toolpath/cutting_data.hpp"
#include "basso/toolpath/drop_cutter.hpp"
#include "basso/toolpath/pass.hpp"

#include <vector>

namespace basso::toolpath {

struct LinkParams {
    double safe_z_mm = default_safe_z_mm; ///< retract height (above the stock top, Z0)
    double clearance_mm = 0.5;            ///< lift of a stay-down link; rapids descend to Z0 + this
    double offset_mm = 0.0;        ///< surface to clear = drop-cutter + this (roughing: allowance)
    double sample_mm = 0.1;        ///< spacing of the checks along a link
    double max_stay_down_mm = 1e9; ///< longer links always retract
    double feed_mm_min = default_feed_mm_min;
    double plunge_mm_min = default_plunge_mm_min;
    /// Entry ramp angle from horizontal (degrees, [0, 90)); 0 = always plunge.
    double ramp_deg = 0.0;
    /// A ramp may pass this far (mm) below drop-cutter + offset: the
    /// passes' own budget under the CL surface (10 % of the tolerance at most).
    double below_mm = 0.0007;
    /// Links up to this long (XY, mm) may go straight from a to b at the feed
    /// rate when that line is proven on or above drop-cutter + offset -
    /// below_mm (can_link_direct); 0 = never. Rest finishing has many short
    /// links, where lifting and plunging would cost more than cutting.
    double direct_max_mm = 0.0;
};

/// Whether the straight feed move from `a` to `b` stays at least
/// drop-cutter + p.offset_mm - p.below_mm at every XY: DropCutter::segment_bound
/// of each piece against the line's lower end there, halving (to 1/32 of the
/// link) where the bound is too coarse. False beyond p.direct_max_mm.
bool can_link_direct(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p);

/// A stay-down link from the end `a` of a pass to the start `b` of the next:
/// up by the clearance, straight over, down onto b. Allowed when the
/// straight part stays at least clearance/2 above drop-cutter + offset at
/// every sample (and at both ends) and is no longer than max_stay_down_mm.
bool can_stay_down(const DropCutter& drop, const Vec3& a, const Vec3& b, const LinkParams& p);

/// A ramped entry onto `pass` from `top_z` (mm, above the stock top): the
/// points, in cutting order, of a descent at exactly p.ramp_deg (every
/// segment has |dz| = tan(ramp_deg) * its XY length) along the start of the
/// pass's XY path, back and forth over its first stretch when the pass is
/// shorter than the ramp (the stretch is shortened, down to half the tool
/// diameter, until the ramp is safe); its points lie on the pass's path, its
/// chords within 0.005 mm of it (0.1 um near the pass start, where the ramp
/// runs just above the pass). The first point is at top_z, the last
/// is exactly pass.start. Safe means: at every XY of every segment the ramp
/// is at least drop-cutter + p.offset_mm - p.below_mm (checked with
/// DropCutter::segment_bound on pieces of at most 0.5 mm). Empty when
/// ramp_deg is 0, the pass starts at or above top_z, or no safe ramp exists.
std::vector<Vec3> ramp_entry(const DropCutter& drop, const FittedPass& pass, double top_z,
                             const LinkParams& p);

struct LinkStats {
    int retracts = 0;  ///< links through the safe height (the first approach included)
    int stay_down = 0; ///< links that stayed down
    int ramps = 0;     ///< entries after a retract that ramped instead of plunging
    int direct = 0;    ///< links straight at the cutting height (LinkParams::direct_max_mm)
};

/// Appends `passes` to `path`, starting from the safe height: rapid over the
/// first start (or its ramp's start), rapid down to Z0 + clearance (the
/// stock top can be no higher), ramp down at min(feed, plunge / sin(ramp))
/// or plunge at the plunge rate, cut at the feed rate, link (straight when
/// can_link_direct, else stay down when can_stay_down, else retract), and end
/// retracted at the safe height. Feed rates are set as they change.
void link_passes(Toolpath& path, const std::vector<FittedPass>& passes, const DropCutter& drop,
                 const LinkParams& params, LinkStats* stats = nullptr);

} // namespace basso::toolpath
