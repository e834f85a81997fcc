#include "basso/core/json.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace basso;

TEST_CASE("JSON numbers are never NaN or infinity in the text")
{
    CHECK(json_number(1.5) == "1.5");
    CHECK(json_number(0.123456789012, 6) == "0.123457");
    CHECK(json_number(-2e-7, 3) == "-2e-07");
    CHECK(json_number(std::nan("")) == "null");
    CHECK(json_number(std::numeric_limits<double>::infinity()) == "null");
}

TEST_CASE("JSON strings escape quotes, backslashes and control characters")
{
    CHECK(json_escape("plain") == "plain");
    CHECK(json_escape("a\"b\\c") == "a\\\"b\\\\c");
    CHECK(json_escape(std::string("tab\there\nnl")) == "tab\\u0009here\\u000anl");
    CHECK(json_string("x\"") == "\"x\\\"\"");
}
