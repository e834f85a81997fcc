// The simulation report's contract (sim/report.hpp): report_json writes one
// JSON object that a strict parser reads, keys in a fixed order, holding the
// numbers of the result, the tool, the stock, the options and (when given)
// the deviation. The result is made by hand with distinct, awkward numbers so
// that each one can be found again; the parser below rejects anything that is
// not JSON (trailing commas, NaN, bare control characters, text after it).
#include "basso/sim/report.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

using namespace basso;
using namespace basso::sim;

namespace {

struct Json {
    enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
    bool boolean = false;
    double number = 0.0;
    std::string text;
    std::vector<Json> items;                           // array
    std::vector<std::pair<std::string, Json>> members; // object, in order

    const Json& operator[](const std::string& key) const
    {
        REQUIRE(kind == Kind::object);
        for (const auto& m : members)
            if (m.first == key)
                return m.second;
        FAIL("no key " << key);
        return *this;
    }
    bool has(const std::string& key) const
    {
        for (const auto& m : members)
            if (m.first == key)
                return true;
        return false;
    }
    std::vector<std::string> keys() const
    {
        std::vector<std::string> k;
        for (const auto& m : members)
            k.push_back(m.first);
        return k;
    }
    double num() const
    {
        REQUIRE(kind == Kind::number);
        return number;
    }
    const std::string& str() const
    {
        REQUIRE(kind == Kind::string);
        return text;
    }
};

/// A strict JSON reader (RFC 8259), enough for the report.
class JsonReader {
public:
    explicit JsonReader(const std::string& s) : m_s(s) {}
    Json document()
    {
        Json v = value();
        space();
        if (m_i != m_s.size())
            fail("text after the value");
        return v;
    }

private:
    [[noreturn]] void fail(const std::string& what) const
    {
        throw std::runtime_error(what + " at offset " + std::to_string(m_i));
    }
    void space()
    {
        while (m_i < m_s.size() &&
               (m_s[m_i] == ' ' || m_s[m_i] == '\n' || m_s[m_i] == '\t' || m_s[m_i] == '\r'))
            ++m_i;
    }
    bool eat(char c)
    {
        space();
        if (m_i < m_s.size() && m_s[m_i] == c) {
            ++m_i;
            return true;
        }
        return false;
    }
    void expect(char c)
    {
        if (!eat(c))
            fail(std::string("expected '") + c + "'");
    }
    bool word(const char* w)
    {
        const std::string s(w);
        if (m_s.compare(m_i, s.size(), s) != 0)
            return false;
        m_i += s.size();
        return true;
    }
    std::string string_body()
    {
        expect('"');
        std::string out;
        for (;;) {
            if (m_i >= m_s.size())
                fail("unterminated string");
            const char c = m_s[m_i++];
            if (c == '"')
                return out;
            if (static_cast<unsigned char>(c) < 0x20)
                fail("control character in a string");
            if (c != '\\') {
                out += c;
                continue;
            }
            const char e = m_i < m_s.size() ? m_s[m_i++] : '\0';
            switch (e) {
            case '"':
                out += '"';
                break;
            case '\\':
                out += '\\';
                break;
            case '/':
                out += '/';
                break;
            case 'b':
                out += '\b';
                break;
            case 'f':
                out += '\f';
                break;
            case 'n':
                out += '\n';
                break;
            case 'r':
                out += '\r';
                break;
            case 't':
                out += '\t';
                break;
            case 'u': {
                if (m_i + 4 > m_s.size())
                    fail("short \\u escape");
                const long code = std::strtol(m_s.substr(m_i, 4).c_str(), nullptr, 16);
                m_i += 4;
                if (code >= 0x80)
                    fail("the test reader takes ASCII \\u escapes only");
                out += static_cast<char>(code);
                break;
            }
            default:
                fail("bad escape");
            }
        }
    }
    Json number()
    {
        const std::size_t begin = m_i;
        if (m_s[m_i] == '-')
            ++m_i;
        const auto digits = [&] {
            const std::size_t d = m_i;
            while (m_i < m_s.size() && std::isdigit(static_cast<unsigned char>(m_s[m_i])))
                ++m_i;
            if (m_i == d)
                fail("expected digits");
        };
        if (m_i < m_s.size() && m_s[m_i] == '0')
            ++m_i;
        else
            digits();
        if (m_i < m_s.size() && m_s[m_i] == '.') {
            ++m_i;
            digits();
        }
        if (m_i < m_s.size() && (m_s[m_i] == 'e' || m_s[m_i] == 'E')) {
            ++m_i;
            if (m_i < m_s.size() && (m_s[m_i] == '+' || m_s[m_i] == '-'))
                ++m_i;
            digits();
        }
        Json v;
        v.kind = Json::Kind::number;
        v.number = std::strtod(m_s.substr(begin, m_i - begin).c_str(), nullptr);
        return v;
    }
    Json value()
    {
        space();
        if (m_i >= m_s.size())
            fail("expected a value");
        Json v;
        const char c = m_s[m_i];
        if (c == '{') {
            ++m_i;
            v.kind = Json::Kind::object;
            if (eat('}'))
                return v;
            do {
                space();
                std::string key = string_body();
                expect(':');
                v.members.emplace_back(std::move(key), value());
            } while (eat(','));
            expect('}');
        } else if (c == '[') {
            ++m_i;
            v.kind = Json::Kind::array;
            if (eat(']'))
                return v;
            do
                v.items.push_back(value());
            while (eat(','));
            expect(']');
        } else if (c == '"') {
            v.kind = Json::Kind::string;
            v.text = string_body();
        } else if (word("true") || word("false")) {
            v.kind = Json::Kind::boolean;
            v.boolean = m_s[m_i - 1] == 'e' && m_s[m_i - 2] == 'u';
        } else if (word("null")) {
            v.kind = Json::Kind::null;
        } else if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
            v = number();
        } else {
            fail(std::string("unexpected '") + c + "'");
        }
        return v;
    }

    const std::string& m_s;
    std::size_t m_i = 0;
};

Json parse(const std::string& text)
{
    try {
        return JsonReader(text).document();
    } catch (const std::exception& e) {
        FAIL("the report is not JSON: " << e.what() << "\n" << text);
    }
    return {};
}

/// Equal to the 9 significant digits the report writes.
bool same(double written, double value)
{
    return std::fabs(written - value) <= 1e-8 * std::max(1.0, std::fabs(value));
}

struct Inputs {
    SimResult result;
    tool::Cutter cutter = tool::Cutter::ball(3.175);
    StockSpec stock;
    SimOptions options;
    Deviation deviation;
};

std::unique_ptr<Inputs> make_inputs()
{
    auto in = std::make_unique<Inputs>();
    in->stock.width = 80.25;
    in->stock.height = 54.5;
    in->stock.thickness = 10.125;
    in->stock.pixel = 0.1;
    in->result.cut = HeightField(545, 803, 0.1, 0.0f);
    SimStats& s = in->result.stats;
    s.time.feed_s = 1234.56789;
    s.time.rapid_s = 12.3456789;
    s.time.dwell_s = 2.5;
    s.time.total_s = 1249.41357;
    s.time.accelerated_s = 1301.0625;
    s.time.feed_mm = 98765.4321;
    s.time.rapid_mm = 1020.304;
    s.removed_mm3 = 31415.9265;
    s.lowest_z = -3.21875;
    s.motions = 4321;
    s.segments = 98765;
    s.warning_counts[0] = 3;
    s.warning_counts[1] = 0;
    s.warning_counts[2] = 1;
    s.warning_counts[3] = 7;
    s.warning_counts[4] = 2;
    in->result.warnings = {{WarningKind::rapid_cut, 17, 0.375, "G0 cuts \"0.375 mm\" deep"},
                           {WarningKind::tool_change, 0, 0.0, "tab\tand back\\slash"}};
    in->options.time.rapid_mm_min = 4321.5;
    in->options.time.acceleration_mm_s2 = 275.25;
    in->options.time.junction_deviation_mm = 0.0125;
    Deviation& d = in->deviation;
    d.tolerance = 0.02;
    d.cells = 437635;
    d.max_gouge = 0.123456789;
    d.max_leftover = 1.5;
    d.mean_leftover = 0.0421;
    d.rms = 0.0876;
    d.gouged_cells = 321;
    d.leftover_cells = 65432;
    for (int i = 0; i < 7; ++i)
        d.lines.push_back({100 + 10 * i, 0.1 - 0.01 * i, static_cast<std::size_t>(5 + i)});
    return in;
}

ReportInput report_input(const Inputs& in, const Deviation* deviation)
{
    ReportInput r;
    r.program_name = "my \"part\"\\v2.nc";
    r.result = &in.result;
    r.cutter = &in.cutter;
    r.stock = &in.stock;
    r.options = &in.options;
    r.deviation = deviation;
    return r;
}

} // namespace

TEST_CASE("the report is JSON holding the result's numbers, keys in a fixed order", "[report]")
{
    const auto in = make_inputs();
    const std::string text = report_json(report_input(*in, nullptr));
    const Json j = parse(text);
    REQUIRE(j.kind == Json::Kind::object);
    CHECK(j.keys() == std::vector<std::string>{"program", "tool", "stock", "motions", "segments",
                                               "time", "length", "material_removed_mm3",
                                               "lowest_z_mm", "warning_counts", "warnings"});
    CHECK(j["program"].str() == "my \"part\"\\v2.nc");
    CHECK(j["tool"].str() == in->cutter.spec());
    const Json& stock = j["stock"];
    CHECK(same(stock["width_mm"].num(), 80.25));
    CHECK(same(stock["height_mm"].num(), 54.5));
    CHECK(same(stock["thickness_mm"].num(), 10.125));
    CHECK(same(stock["pixel_mm"].num(), 0.1));
    CHECK(stock["cols"].num() == 803);
    CHECK(stock["rows"].num() == 545);
    CHECK(j["motions"].num() == 4321);
    CHECK(j["segments"].num() == 98765);
    const Json& time = j["time"];
    CHECK(same(time["feed_s"].num(), 1234.56789));
    CHECK(same(time["rapid_s"].num(), 12.3456789));
    CHECK(same(time["dwell_s"].num(), 2.5));
    CHECK(same(time["total_s"].num(), 1249.41357));
    CHECK(same(time["accelerated_s"].num(), 1301.0625));
    CHECK(same(time["rapid_rate_mm_min"].num(), 4321.5));
    CHECK(same(time["acceleration_mm_s2"].num(), 275.25));
    CHECK(same(time["junction_deviation_mm"].num(), 0.0125));
    CHECK(same(j["length"]["feed_mm"].num(), 98765.4321));
    CHECK(same(j["length"]["rapid_mm"].num(), 1020.304));
    CHECK(same(j["material_removed_mm3"].num(), 31415.9265));
    CHECK(same(j["lowest_z_mm"].num(), -3.21875));
    const Json& counts = j["warning_counts"];
    REQUIRE(counts.members.size() == 5);
    const std::size_t expected_counts[5] = {3, 0, 1, 7, 2};
    for (int k = 0; k < 5; ++k) {
        INFO("kind " << k);
        CHECK(counts.members[k].first == warning_name(static_cast<WarningKind>(k)));
        CHECK(counts.members[k].second.num() == static_cast<double>(expected_counts[k]));
    }
    const Json& warnings = j["warnings"];
    REQUIRE(warnings.kind == Json::Kind::array);
    REQUIRE(warnings.items.size() == 2);
    CHECK(warnings.items[0]["kind"].str() == "rapid_cut");
    CHECK(warnings.items[0]["line"].num() == 17);
    CHECK(same(warnings.items[0]["depth_mm"].num(), 0.375));
    CHECK(warnings.items[0]["message"].str() == "G0 cuts \"0.375 mm\" deep");
    CHECK(warnings.items[1]["kind"].str() == "tool_change");
    CHECK(warnings.items[1]["message"].str() == "tab\tand back\\slash");
}

TEST_CASE("the report's deviation holds the statistics and the deepest gouging lines", "[report]")
{
    const auto in = make_inputs();
    ReportInput input = report_input(*in, &in->deviation);
    for (std::size_t max_lines : {std::size_t(200), std::size_t(3), std::size_t(0)}) {
        INFO("max_gouge_lines " << max_lines);
        input.max_gouge_lines = max_lines;
        const Json j = parse(report_json(input));
        REQUIRE(j.has("deviation"));
        CHECK(j.keys().back() == "deviation");
        const Json& d = j["deviation"];
        CHECK(same(d["tolerance_mm"].num(), 0.02));
        CHECK(d["cells"].num() == 437635);
        CHECK(same(d["max_gouge_mm"].num(), 0.123456789));
        CHECK(same(d["max_leftover_mm"].num(), 1.5));
        CHECK(same(d["mean_leftover_mm"].num(), 0.0421));
        CHECK(same(d["rms_mm"].num(), 0.0876));
        CHECK(d["gouged_cells"].num() == 321);
        CHECK(d["leftover_cells"].num() == 65432);
        CHECK(d["gouging_line_count"].num() == 7); // all of them, however many are listed
        const Json& lines = d["gouging_lines"];
        REQUIRE(lines.kind == Json::Kind::array);
        REQUIRE(lines.items.size() == std::min<std::size_t>(7, max_lines));
        for (std::size_t i = 0; i < lines.items.size(); ++i) {
            CHECK(lines.items[i]["line"].num() == in->deviation.lines[i].line);
            CHECK(same(lines.items[i]["depth_mm"].num(), in->deviation.lines[i].depth));
            CHECK(lines.items[i]["cells"].num() ==
                  static_cast<double>(in->deviation.lines[i].cells));
        }
    }
}

TEST_CASE("a report with no warnings and non-finite numbers is still JSON", "[report]")
{
    auto in = make_inputs();
    in->result.warnings.clear();
    in->result.stats.time.accelerated_s = std::numeric_limits<double>::infinity();
    in->result.stats.lowest_z = std::numeric_limits<double>::quiet_NaN();
    const Json j = parse(report_json(report_input(*in, nullptr)));
    CHECK(j["warnings"].kind == Json::Kind::array);
    CHECK(j["warnings"].items.empty());
    CHECK(j["time"]["accelerated_s"].kind == Json::Kind::null);
    CHECK(j["lowest_z_mm"].kind == Json::Kind::null);
}
