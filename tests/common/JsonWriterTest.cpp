// The result files' JSON, checked against text written by hand.
#include "ompl_formation/common/JsonWriter.h"

#include <catch2/catch.hpp>

#include <cmath>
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
