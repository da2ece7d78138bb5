// JsonValue: ViewerPage's reader of result files keeps every number's text, the members' order, and
// names the byte of the first error.
#include "viewer/JsonValue.h"

#include <catch2/catch.hpp>

using ompl_formation::apps::JsonValue;

TEST_CASE("JsonValue writes back what it read, compact and exact", "[JsonValue]")
{
    const std::string text =
        "{ \"b\": [1, -2.5e-300, 0.10000000000000001, true, null],\n"
        "  \"a\": {\"s\": \"x\\\"y\", \"e\": []}, \"z\": \"plain\" }";
    JsonValue v = JsonValue::parse(text, "test");
    std::string out;
    v.write(out);
    CHECK(out ==
          "{\"b\":[1,-2.5e-300,0.10000000000000001,true,null],\"a\":{\"s\":\"x\\\"y\",\"e\":[]},\"z\":"
          "\"plain\"}");
    REQUIRE(v.find("z") != nullptr);
    CHECK(v.find("z")->string() == "plain");
    CHECK(v.find("b")->type() == JsonValue::Type::Array);
    CHECK(v.find("b")->elements().size() == 5);
    CHECK(v.find("b")->elements()[3].type() == JsonValue::Type::Boolean);
    CHECK(v.find("missing") == nullptr);
    CHECK(v.find("a")->find("s")->string() == "x\\\"y");  // escapes kept as written
    v.erase("b");
    v.find("a")->erase("e");
    out.clear();
    v.write(out);
    CHECK(out == "{\"a\":{\"s\":\"x\\\"y\"},\"z\":\"plain\"}");
}

TEST_CASE("JsonValue names the file and byte of an error", "[JsonValue]")
{
    auto error = [](const std::string &text)
    {
        try
        {
            JsonValue::parse(text, "f.json");
        }
        catch (const std::runtime_error &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    CHECK(error("{\"a\": }") == "f.json: invalid JSON at byte 6: expected a value");
    CHECK(error("[1, 2") == "f.json: invalid JSON at byte 5: unexpected end");
    CHECK(error("{\"a\": 1} x") == "f.json: invalid JSON at byte 9: text after the value");
    CHECK(error("\"open") == "f.json: invalid JSON at byte 5: unterminated string");
    CHECK(error("[1 2]") == "f.json: invalid JSON at byte 3: expected ',' or a closing bracket");
    CHECK(error("{1: 2}") == "f.json: invalid JSON at byte 1: expected '\"'");
}

TEST_CASE("JsonValue keeps arrays of scalars as text and unpacks them when asked", "[JsonValue]")
{
    const std::string text =
        "{\"m\": [ [1.5, 2 ],\n [ -3e-2 , null, true ] ], \"s\": [1, \"x\"], \"e\": [ ]}";
    JsonValue v = JsonValue::parse(text, "test");
    std::string out;
    v.write(out);
    CHECK(out == "{\"m\":[[1.5,2],[-3e-2,null,true]],\"s\":[1,\"x\"],\"e\":[]}");
    std::vector<JsonValue> &rows = v.find("m")->elements();
    REQUIRE(rows.size() == 2);
    std::vector<JsonValue> &second = rows[1].elements();
    REQUIRE(second.size() == 3);
    CHECK(second[0].type() == JsonValue::Type::Number);
    CHECK(second[1].type() == JsonValue::Type::Null);
    CHECK(second[2].type() == JsonValue::Type::Boolean);
    out.clear();
    v.write(out);  // the same text once unpacked
    CHECK(out == "{\"m\":[[1.5,2],[-3e-2,null,true]],\"s\":[1,\"x\"],\"e\":[]}");
    CHECK(v.find("s")->elements().size() == 2);
}
