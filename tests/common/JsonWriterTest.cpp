// The result files' JSON, checked against text written by hand.
#include "ompl_formation/common/JsonWriter.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>

using ompl_formation::JsonWriter;

TEST_CASE("objects, arrays and values nest as JSON", "[json]")
{
    std::ostringstream out;
    JsonWriter json(out);
    json.beginObject()
        .field("name", "a \"b\"\n")
        .field("n", 3)
        .field("x", 0.1)
        .field("ok", true)
        .null("none")
        .field("v", Eigen::Vector2d(1.5, -2))
        .beginArray("rows");
    json.beginArray().value(1.0).value(std::string("s")).endArray();
    json.beginObject().field("k", 2.0).endObject();
    json.endArray().beginArray("empty").endArray().endObject();
    CHECK(out.str() ==
          "{\n  \"name\": \"a \\\"b\\\"\\n\",\n  \"n\": 3,\n  \"x\": 0.1,\n  \"ok\": true,\n"
          "  \"none\": null,\n  \"v\": [1.5, -2],\n  \"rows\": [\n    [\n      1,\n      \"s\"\n    ],\n"
          "    {\n      \"k\": 2\n    }\n  ],\n  \"empty\": []\n}\n");
}

TEST_CASE("numbers round-trip and non-finite ones become null", "[json]")
{
    CHECK(JsonWriter::number(0.1) == "0.1");
    CHECK(std::stod(JsonWriter::number(M_PI)) == M_PI);
    CHECK(std::stod(JsonWriter::number(1.0 / 3.0)) == 1.0 / 3.0);
    CHECK(JsonWriter::number(std::nan("")) == "null");
    CHECK(JsonWriter::number(INFINITY) == "null");
}

TEST_CASE("numbers take the fewest digits that read back exactly", "[json]")
{
    CHECK(JsonWriter::number(0.30000000000000004) == "0.30000000000000004");  // 0.1 + 0.2: 17 digits
    CHECK(JsonWriter::number(1.0 / 3.0) == "0.3333333333333333");             // 16 digits suffice
    CHECK(JsonWriter::number(123456.0) == "123456");
    CHECK(JsonWriter::number(-2.5e-9) == "-2.5e-09");
    CHECK(JsonWriter::number(1e6) == "1e+06");  // shorter than 1000000, still a JSON number
    // Doubles from every binade, as bit patterns: each reads back to the same bits.
    std::uint64_t bits = 0x9e3779b97f4a7c15ULL;
    for (int k = 0; k < 20000; ++k)
    {
        bits = bits * 6364136223846793005ULL + 1442695040888963407ULL;
        double v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v))
            continue;
        const std::string text = JsonWriter::number(v);
        REQUIRE(std::strtod(text.c_str(), nullptr) == v);
    }
}

TEST_CASE("strings stay valid JSON whatever their bytes", "[json][hostile]")
{
    using ompl_formation::JsonWriter;
    CHECK(JsonWriter::quoted("a,\"b\"\n\\") == "\"a,\\\"b\\\"\\n\\\\\"");
    CHECK(JsonWriter::quoted(std::string("\x01", 1)) == "\"\\u0001\"");
    // Well-formed UTF-8 is kept; a stray byte, an overlong form or a surrogate becomes U+FFFD.
    CHECK(JsonWriter::quoted("\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x80") ==
          "\"\xc3\xa9\xe2\x82\xac\xf0\x9f\x9a\x80\"");
    CHECK(JsonWriter::quoted("a\xff"
                             "b") == "\"a\\ufffdb\"");
    CHECK(JsonWriter::quoted("\xc0\xaf") == "\"\\ufffd\\ufffd\"");
    CHECK(JsonWriter::quoted("\xed\xa0\x80") == "\"\\ufffd\\ufffd\\ufffd\"");
    CHECK(JsonWriter::quoted("\xe2\x82") == "\"\\ufffd\\ufffd\"");  // cut short
}
