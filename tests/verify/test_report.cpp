// JSON pieces of the report.
#include "verify/report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace {

using lqverify::json_number;
using lqverify::json_string;

TEST(Report, JsonStringEscapes)
{
    EXPECT_EQ(json_string("plain"), "\"plain\"");
    EXPECT_EQ(json_string("a\"b\\c"), "\"a\\\"b\\\\c\"");
    EXPECT_EQ(json_string("line\nnext\t"), "\"line\\nnext\\t\"");
    EXPECT_EQ(json_string(std::string("\x01", 1)), "\"\\u0001\"");
    EXPECT_EQ(json_string("°"), "\"°\"");  // UTF-8 passes through
}

TEST(Report, JsonNumbersRoundTripAndNonFiniteIsNull)
{
    EXPECT_EQ(json_number(0.5), "0.5");
    EXPECT_EQ(json_number(1e-4), "0.0001");
    EXPECT_EQ(std::strtod(json_number(0.1 + 0.2).c_str(), nullptr), 0.1 + 0.2);
    EXPECT_EQ(json_number(INFINITY), "null");
    EXPECT_EQ(json_number(NAN), "null");
}

TEST(Report, EmptyReportIsDifferentAndWellFormed)
{
    lqverify::RunReport r;
    r.mode = "checks";
    EXPECT_FALSE(r.passed());  // nothing checked proves nothing
    EXPECT_EQ(r.rays_per_second(), 0.0);
    std::ostringstream out;
    lqverify::write_json(out, r);
    const std::string s = out.str();
    EXPECT_EQ(s.rfind("{\"verdict\":\"different\"", 0), 0u) << s;
    EXPECT_EQ(s.back(), '\n');
    EXPECT_NE(s.find("\"comparisons\":[]"), std::string::npos);
}

}  // namespace
