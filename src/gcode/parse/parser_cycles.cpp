// Canned cycles G73 G74 G81 G82 G83 G84 G85 G86 G87 G88 G89 with G98/G99, L repeats and
// G91, in G17/G18/G19, as LinuxCNC's interpreter runs them (its
// convert_cycle_xy/_zx/_yz and CYCLE_MACRO).
#include "parser_block.hpp"

#include <cmath>

namespace basso::gcode::detail {

namespace {

double& axis(Vec3& v, int i)
{
    return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

double axis(const Vec3& v, int i)
{
    return i == 0 ? v.x : i == 1 ? v.y : v.z;
}

std::string cycle_name(int motion)
{
    // Appended, not "G" + to_string(): GCC 12 at -O3 warns (-Wrestrict) on
    // that expression, a known false positive in its char_traits.
    std::string name = "G";
    name += std::to_string(motion / 10);
    return name;
}

} // namespace

// A rapid or a feed of a cycle to `u` (program coordinates).
void Machine::cycle_move(bool feed, const Vec3& u, const Block& block, int motion)
{
    Motion m = base_motion(feed ? MotionKind::feed : MotionKind::rapid);
    m.end = to_machine(u);
    if (feed)
        m.feed = motion_feed(m, block, cycle_name(motion));
    move_to(m, u);
}

void Machine::canned_cycle(Block& block, int motion, int previous)
{
    const std::string name = cycle_name(motion);
    if (m_feed_mode == 930)
        fail(name + ": canned cycles cannot use inverse time feed (G93)");
    if (!(m_feed_units > 0.0 || m_feed > 0.0))
        fail(name + " with no feed rate (F) set");
    // The plane's first, second and normal axes (G17: X Y Z, G18: Z X Y, G19: Y Z X).
    static const int axes[3][3] = {{0, 1, 2}, {2, 0, 1}, {1, 2, 0}};
    const int* ax = axes[static_cast<int>(m_plane)];
    const char letters[3] = {'X', 'Y', 'Z'};
    const char normal = letters[ax[2]];
    const bool same = previous == motion;
    double r_word = m_cycle_r;
    if (block.has('R'))
        r_word = block.take('R');
    else if (!same)
        fail(name + " needs R (the retract plane)");
    int repeats = 1;
    if (block.has('L') && motion == 740)
        fail("G74 takes no L (repeats)"); // rs274 2.9.0 refuses it
    if (block.has('L')) {
        const double l = block.take('L');
        if (l < 1.0 || l > 1e5 || l != std::floor(l))
            fail(name + " L (repeats) must be a whole number from 1 to 100000 (" + block.text('L') +
                 ")");
        repeats = static_cast<int>(l);
    }
    if (!same && !block.has(normal))
        fail(name + std::string(" needs ") + normal + " (the bottom of the cycle)");
    double depth = m_cycle_cc;
    if (block.has(normal)) {
        depth = block.take(normal);
        length(depth);
    }
    const Vec3 current = m_units_pos;
    if (!m_cycle_il_flag) {
        m_cycle_il = axis(current, ax[2]);
        m_cycle_il_flag = true;
    }
    double old = m_cycle_il;
    double current_cc = axis(current, ax[2]);
    double a = axis(current, ax[0]), b = axis(current, ax[1]);
    double inc_a = 0.0, inc_b = 0.0, r = 0.0, cc = 0.0;
    const bool polar = block.radius || block.theta;
    if (polar && m_plane != Plane::xy)
        fail("polar coordinates (@ ^) in a canned cycle outside G17");
    for (const int i : {ax[0], ax[1]})
        if (block.has(letters[i]))
            length(*block.values[static_cast<std::size_t>(letters[i] - 'A')]);
    const double degree = 3.14159265358979323846 / 180.0;
    double inc_radius = 0.0, inc_theta = 0.0;
    if (!m_incremental) {
        r = r_word;
        cc = depth;
        if (polar) {
            const double radius = block.radius ? *block.radius : std::hypot(current.y, current.x);
            const double theta =
                block.theta ? *block.theta * degree : std::atan2(current.y, current.x);
            a = radius * std::cos(theta);
            b = radius * std::sin(theta);
        } else {
            if (block.has(letters[ax[0]]))
                a = block.take(letters[ax[0]]);
            if (block.has(letters[ax[1]]))
                b = block.take(letters[ax[1]]);
        }
    } else {
        if (block.has(letters[ax[0]]))
            inc_a = block.take(letters[ax[0]]);
        if (block.has(letters[ax[1]]))
            inc_b = block.take(letters[ax[1]]);
        if (block.radius)
            inc_radius = *block.radius;
        if (block.theta)
            inc_theta = *block.theta * degree;
        r = r_word + old;
        cc = r + depth;
    }
    if (r < cc)
        fail(name + ": R is below the bottom (" + std::string(1, normal) + ") of the cycle");
    check_rotary(block);
    const auto point = [&](double pa, double pb, double pc) {
        Vec3 p = m_units_pos;
        axis(p, ax[0]) = pa;
        axis(p, ax[1]) = pb;
        axis(p, ax[2]) = pc;
        return p;
    };
    if (old < r) { // below the R plane: straight up to it first
        cycle_move(false, point(axis(current, ax[0]), axis(current, ax[1]), r), block, motion);
        old = current_cc = r;
    }
    const double clear = m_retract_r_plane ? r : old;

    // The words of each cycle, kept for the next blocks of the same cycle.
    double p = m_cycle_p, q = m_cycle_q;
    if (motion == 740 || motion == 840 || motion == 820 || motion == 860 || motion == 880 ||
        motion == 890) {
        // G74/G84 dwell for the last P of any cycle when they have none.
        if (!same && !block.has('P') && motion != 740 && motion != 840)
            fail(name + " needs P (the dwell, seconds)");
        if (block.has('P'))
            p = block.take('P');
        if (p < 0.0 || p > max_dwell_s)
            fail(name + " P (dwell) out of range");
        m_cycle_p = p;
    }
    if (motion == 730 || motion == 830) {
        if (!same && !block.has('Q'))
            fail(name + " needs Q (the peck depth)");
        if (block.has('Q'))
            q = block.take('Q');
        if (!(q > 0.0))
            fail(name + " Q (the peck depth) must be > 0");
        m_cycle_q = q;
    }
    double ci = m_cycle_i, cj = m_cycle_j, ck = m_cycle_k;
    if (motion == 870) {
        if (!same)
            for (const char w : {'I', 'J', 'K'})
                if (!block.has(w))
                    fail(std::string("G87 needs ") + w);
        if (block.has('I'))
            ci = block.take('I');
        if (block.has('J'))
            cj = block.take('J');
        if (block.has('K'))
            ck = block.take('K');
        m_cycle_i = ci, m_cycle_j = cj, m_cycle_k = ck;
    }
    if ((motion == 860 || motion == 870 || motion == 880) && !(m_spindle == 3 || m_spindle == 4))
        fail(name + " needs the spindle turning (M3 or M4)");
    if ((motion == 740 || motion == 840) && m_plane != Plane::xy)
        fail(name + " outside the XY plane (G17) is not simulated: LinuxCNC 2.9 feeds its G18 "
                    "and G19 tapping along the wrong axes");
    if (motion == 840 && m_spindle != 3)
        fail(m_spindle == 4 ? "G84 with the spindle turning counterclockwise (M4): right-hand "
                              "tapping needs M3"
                            : "G84 needs the spindle turning (M3)");
    if (motion == 740 && m_spindle != 4)
        fail(m_spindle == 3 ? "G74 with the spindle turning clockwise (M3): left-hand tapping "
                              "needs M4"
                            : "G74 needs the spindle turning (M4)");
    if ((motion == 730 || motion == 830) && (r - cc) / q * repeats > 1e6)
        fail(name + ": more than a million pecks (Q too small for the depth)");
    const double unit = m_inches ? 25.4 : 1.0;
    const double peck_clearance = 0.010 * 25.4 / unit; // LinuxCNC's default, 0.010 inch
    const auto dwell_for = [&](double seconds) {
        Motion d = base_motion(MotionKind::dwell);
        d.dwell_s = seconds;
        m_program.motions.push_back(d);
        m_spline_chain = false;
    };

    for (int repeat = repeats; repeat > 0; --repeat) {
        a += inc_a;
        b += inc_b;
        for (int k = 0; k < 2; ++k) { // LinuxCNC's order: the radius, then the angle
            const double inc = k == 0 ? inc_radius : inc_theta;
            if (inc == 0.0)
                continue;
            if (a == 0.0 && b == 0.0)
                fail("incremental (G91) polar coordinates (@ ^) at the origin");
            double theta = std::atan2(b, a), radius = std::hypot(b, a);
            if (k == 0)
                radius += inc;
            else
                theta += inc;
            a = radius * std::cos(theta);
            b = radius * std::sin(theta);
        }
        if (repeat == repeats && current_cc > r) {
            cycle_move(false, point(a, b, current_cc), block, motion);
            cycle_move(false, point(a, b, r), block, motion);
        } else {
            cycle_move(false, point(a, b, clear), block, motion);
            if (clear > r)
                cycle_move(false, point(a, b, r), block, motion);
        }
        switch (motion) {
        case 810:
            cycle_move(true, point(a, b, cc), block, motion);
            cycle_move(false, point(a, b, clear), block, motion);
            break;
        case 820:
        case 860:
            cycle_move(true, point(a, b, cc), block, motion);
            dwell_for(p);
            cycle_move(false, point(a, b, clear), block, motion);
            break;
        case 730:
        case 830: {
            double at = r - q;
            for (; at > cc; at -= q) {
                cycle_move(true, point(a, b, at), block, motion);
                if (motion == 830)
                    cycle_move(false, point(a, b, r), block, motion);
                cycle_move(false, point(a, b, at + peck_clearance), block, motion);
            }
            cycle_move(true, point(a, b, cc), block, motion);
            cycle_move(false, point(a, b, clear), block, motion);
            break;
        }
        case 740: // tapping: in, reverse the spindle, dwell, out at the feed rate
        case 840:
            cycle_move(true, point(a, b, cc), block, motion);
            dwell_for(p);
            cycle_move(true, point(a, b, clear), block, motion);
            break;
        case 880: // in, dwell, stop: the operator retracts by hand
            cycle_move(true, point(a, b, cc), block, motion);
            dwell_for(p);
            // LinuxCNC then takes the tool to be at the clear plane, as after
            // every cycle: the next move starts down here but reads that.
            axis(m_units_pos, ax[2]) = clear;
            break;
        case 850:
            cycle_move(true, point(a, b, cc), block, motion);
            cycle_move(true, point(a, b, r), block, motion);
            cycle_move(false, point(a, b, clear), block, motion);
            break;
        case 870: {
            // The offsets along the plane's two axes, then the back bore's
            // height along its normal: G17 I J K, G18 K I J, G19 J K I.
            const double words[3][3] = {{ci, cj, ck}, {ck, ci, cj}, {cj, ck, ci}};
            const double* w = words[static_cast<int>(m_plane)];
            const double top = m_incremental ? cc + w[2] : w[2];
            const double oa = a + w[0], ob = b + w[1];
            cycle_move(false, point(oa, ob, r), block, motion);
            cycle_move(false, point(oa, ob, cc), block, motion);
            cycle_move(false, point(a, b, cc), block, motion);
            cycle_move(true, point(a, b, top), block, motion);
            cycle_move(true, point(a, b, cc), block, motion);
            cycle_move(false, point(oa, ob, cc), block, motion);
            cycle_move(false, point(oa, ob, clear), block, motion);
            cycle_move(false, point(a, b, clear), block, motion);
            break;
        }
        default: // 890
            cycle_move(true, point(a, b, cc), block, motion);
            dwell_for(p);
            cycle_move(true, point(a, b, clear), block, motion);
            break;
        }
    }
    m_cycle_cc = depth;
    m_cycle_r = r_word;
}

} // namespace basso::gcode::detail
