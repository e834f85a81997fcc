#pragma once
/// Seeded random programs with cutter radius compensation (header-only test
/// support): closed profiles around a random convex polygon whose edges are
/// lines or arcs (bulging out, or gently in; R or I J form), cut with G41 /
/// G42 / G41.1 / G42.1 outside or inside, entered by a line or an arc, with Z
/// moves, dwells, G0 and G91 steps between, in G17 or G18, mm or inches.
/// Some of them LinuxCNC refuses (a corner or an arc the tool cannot reach):
/// those must be refused by both at the same line. table() is the tool table
/// the programs' D words name (inches, the standalone rs274's units).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace basso::test {

class CompGenerator {
public:
    explicit CompGenerator(std::uint32_t seed) : m_rng(seed) {}

    static std::string table()
    {
        return "T1 P1 Z0 D0.2 ;\nT2 P2 Z0 D0.1 ;\nT3 P3 Z0 D0.05 ;\nT4 P4 Z0 D-0.08 ;\n";
    }

    std::string program(int profiles)
    {
        m_inch = chance(0.3);
        m_xz = chance(0.2);
        m_scale = m_inch ? 1.0 / 25.4 : 1.0;
        std::string out = std::string(m_inch ? "G20" : "G21") + " G90 " + (m_xz ? "G18" : "G17") +
                          " F" + fmt(m_inch ? 20 : 500) + "\n";
        if (chance(0.5))
            out += "T" + std::to_string(uniform(1, 3)) + " M6\n";
        for (int i = 0; i < profiles; ++i)
            profile(out);
        return out + "M2\n";
    }

private:
    struct P {
        double u, v; // the plane's first and second axes (G17: X Y, G18: Z X), mm
    };

    int uniform(int a, int b) { return std::uniform_int_distribution<int>(a, b)(m_rng); }
    double real(double a, double b) { return std::uniform_real_distribution<double>(a, b)(m_rng); }
    bool chance(double p) { return real(0, 1) < p; }
    std::string fmt(double v) const
    {
        char buffer[32];
        std::snprintf(buffer, sizeof buffer, "%.4f", v);
        return buffer;
    }
    std::string len(double mm) const { return fmt(mm * m_scale); }
    char first() const { return m_xz ? 'Z' : 'X'; }
    char second() const { return m_xz ? 'X' : 'Y'; }
    char normal() const { return m_xz ? 'Y' : 'Z'; }
    std::string centre_words(double i, double j) const
    {
        return m_xz ? " K" + len(i) + " I" + len(j) : " I" + len(i) + " J" + len(j);
    }
    std::string to(const P& p) const
    {
        return std::string(" ") + first() + len(p.u) + " " + second() + len(p.v);
    }

    std::string compensation_on(bool left)
    {
        const std::string side = left ? "G41" : "G42";
        switch (uniform(0, 3)) {
        case 0:
            return side + "\n"; // the tool in the spindle (maybe none: no compensation)
        case 1:
            return side + ".1 D" + len(real(1.0, 6.0)) + "\n";
        default:
            return side + " D" + std::to_string(uniform(1, 4)) + "\n";
        }
    }

    // A polygon's corners, counter-clockwise, around (cu, cv).
    std::vector<P> polygon(double cu, double cv)
    {
        const int n = uniform(3, 7);
        std::vector<double> angles;
        for (int i = 0; i < n; ++i)
            angles.push_back(real(0, 2 * M_PI));
        std::sort(angles.begin(), angles.end());
        std::vector<P> out;
        for (const double a : angles) {
            const double r = real(12, 30);
            out.push_back({cu + r * std::cos(a), cv + r * std::sin(a)});
        }
        return out;
    }

    // An edge from a to b of a counter-clockwise polygon, walked forward or
    // backward (`ccw`): a line, or an arc bulging out (or gently in).
    std::string edge(const P& a, const P& b, bool ccw)
    {
        const double chord = std::hypot(b.u - a.u, b.v - a.v);
        if (chance(0.5) || chord < 2.0)
            return "G1" + to(b) + z_word() + "\n";
        const bool outward = chance(0.75);
        const double radius = outward ? chord * real(0.55, 2.0) : chord * real(2.0, 5.0);
        // Outward from a ccw polygon: clockwise with the centre to the left.
        const bool clockwise = outward == ccw;
        const double half = chord / 2.0;
        const double h = std::sqrt(radius * radius - half * half);
        const double mu = (a.u + b.u) / 2.0, mv = (a.v + b.v) / 2.0;
        const double nu = -(b.v - a.v) / chord, nv = (b.u - a.u) / chord; // left normal of a->b
        const double side = clockwise ? 1.0 : -1.0;
        const P c{mu + side * h * nu, mv + side * h * nv};
        std::string s = clockwise ? "G2" : "G3";
        s += to(b) + z_word();
        if (chance(0.5))
            return s + " R" + len(radius) + "\n";
        return s + centre_words(c.u - a.u, c.v - a.v) + "\n";
    }

    std::string z_word()
    {
        if (!chance(0.15))
            return "";
        m_depth -= real(0.1, 0.5);
        return std::string(" ") + normal() + len(m_depth);
    }

    void extras(std::string& out)
    {
        if (chance(0.1))
            out += "G4 P" + fmt(real(0, 1)) + "\n";
        if (chance(0.1))
            out += std::string("G1 ") + normal() + len(m_depth) + "\n";
        if (chance(0.05))
            out += "F" + fmt(m_inch ? real(5, 40) : real(100, 900)) + "\n";
    }

    void profile(std::string& out)
    {
        const double cu = real(-40, 40), cv = real(-40, 40);
        const std::vector<P> poly = polygon(cu, cv);
        const bool ccw = chance(0.5);
        const bool outside = chance(0.6);
        // Outside a ccw polygon the tool is on the right.
        const bool left = outside != ccw;
        const std::size_t n = poly.size();
        const auto corner = [&](std::size_t k) { return poly[ccw ? k % n : (n - k % n) % n]; };
        const P start = corner(0);
        const double du = start.u - cu, dv = start.v - cv, dl = std::hypot(du, dv);
        const double away = outside ? 15.0 : -0.5 * dl;
        const P lead{start.u + away * du / dl, start.v + away * dv / dl};
        m_depth = -real(0.5, 2);
        out += "G0" + to(lead) + " " + normal() + len(5) + "\n";
        out += "G1 " + std::string(1, normal()) + len(m_depth) + "\n";
        out += compensation_on(left);
        out += (chance(0.2) ? "G0" : "G1") + to(start) + "\n";
        for (std::size_t k = 1; k <= n; ++k) {
            extras(out);
            if (chance(0.1)) { // a G91 step along the edge, then back to G90
                const P a = corner(k - 1), b = corner(k);
                out += "G91 G1 " + std::string(1, first()) + len((b.u - a.u) / 2) + " " + second() +
                       len((b.v - a.v) / 2) + "\nG90\n";
                out += "G1" + to(b) + "\n";
                continue;
            }
            out += edge(corner(k - 1), corner(k), ccw);
        }
        out += "G40 " + std::string(chance(0.3) ? "G0" : "G1") + to(lead) + "\n";
        out += "G0 " + std::string(1, normal()) + len(5) + "\n";
    }

    std::mt19937 m_rng;
    bool m_inch = false;
    bool m_xz = false;
    double m_scale = 1.0;
    double m_depth = -1.0;
};

} // namespace basso::test
