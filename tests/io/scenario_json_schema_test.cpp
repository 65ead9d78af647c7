// The JSON Schema generator on shapes the shipped tables may not use yet: it writes every kind of
// field and refuses, naming the key, a field whose shape it does not know. Whether the schema
// accepts and rejects what the loader does is tests/clients/scenario_json_schema_test.py.
#include <gtest/gtest.h>

#include <stdexcept>

#include "io/scenario_schema.h"

namespace gs {
namespace {

using schema::KeyShape;
using schema::Shape;

std::string thrown_by(const std::vector<KeyShape>& keys) {
  try {
    schema::json_schema(keys, "test");
  } catch (const std::logic_error& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioJsonSchema, AFieldMadeByHandWithoutAShapeFailsNamingItsKey) {
  const schema::Field<Scenario> custom =
      schema::make_field<Scenario>("solver.custom", "number", "s", "> 0", "made by hand");
  const std::string what =
      thrown_by(schema::shapes_of(std::vector<schema::Field<Scenario>>{custom}));
  EXPECT_NE(what.find("'solver.custom'"), std::string::npos) << what;
  EXPECT_NE(what.find("Field::shape"), std::string::npos) << what;
}

TEST(ScenarioJsonSchema, AListWithoutEntryTableOrDiscriminatorFails) {
  KeyShape list{"things", "-", "a list", "", false, std::nullopt, {}};
  list.shape.kind = Shape::Kind::kList;
  EXPECT_NE(thrown_by({list}).find("'things' has no entry table"), std::string::npos);
  list.shape.entries = [] { return std::vector<schema::EntryTable>{{"a", {}}, {"b", {}}}; };
  EXPECT_NE(thrown_by({list}).find("no Shape::discriminator"), std::string::npos);
  list.shape.discriminator = "kind";
  EXPECT_NE(thrown_by({list}).find("lacks its discriminator key 'kind'"), std::string::npos);
}

TEST(ScenarioJsonSchema, AnyOfWritesEachAlternative) {
  KeyShape dt{"solver.dt", "s", "time step, or auto", "", false, std::nullopt, {}};
  dt.shape.kind = Shape::Kind::kAnyOf;
  Shape word, seconds;
  word.kind = Shape::Kind::kChoice;
  word.choices = {"auto"};
  seconds.kind = Shape::Kind::kNumber;
  seconds.range = schema::above_to(0, 1);
  dt.shape.alternatives = {word, seconds};
  const std::string json = schema::json_schema({dt}, "test");
  EXPECT_NE(json.find("\"anyOf\": [\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"enum\": [\"auto\"]"), std::string::npos) << json;
  EXPECT_NE(json.find("\"exclusiveMinimum\": 0,\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"maximum\": 1\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"description\": \"time step, or auto [s]\""), std::string::npos) << json;

  dt.shape.alternatives.clear();
  EXPECT_NE(thrown_by({dt}).find("'solver.dt' has no alternatives"), std::string::npos);
}

TEST(ScenarioJsonSchema, ShippedTablesAllHaveShapes) {
  const std::string json = scenario_json_schema();
  EXPECT_NE(json.find("\"$schema\": \"http://json-schema.org/draft-07/schema#\""),
            std::string::npos);
  for (const schema::Field<Scenario>& f : schema::scenario_fields())
    EXPECT_NE(f.shape.kind, Shape::Kind::kUnset) << f.key;
}

}  // namespace
}  // namespace gs
