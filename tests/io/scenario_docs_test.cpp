// docs/scenario.md and docs/scenario.schema.json are generated from the schema tables; this fails
// when they drift apart. Regenerate on purpose with GLASSSIM_UPDATE_DOCS=1 glasssim_io_tests
// --gtest_filter='ScenarioDocs.*'.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "io/scenario_schema.h"

namespace gs {
namespace {

const std::string kDocsDir = GS_TEST_DATA_DIR "/../../docs/";

// Fails, naming the first line that differs, unless the file holds `generated`.
void expect_current(const std::string& path, const std::string& generated) {
  if (std::getenv("GLASSSIM_UPDATE_DOCS") != nullptr) {
    std::ofstream(path, std::ios::binary) << generated;
    GTEST_SKIP() << "wrote " << path;
  }
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path << " is missing";
  std::ostringstream text;
  text << in.rdbuf();
  if (text.str() == generated) return;
  std::istringstream file(text.str()), schema(generated);
  std::string file_line, schema_line;
  int line = 1;
  while (std::getline(file, file_line) && std::getline(schema, schema_line) &&
         file_line == schema_line)
    ++line;
  ADD_FAILURE() << path << " is out of date with the schema from line " << line
                << "; regenerate it with GLASSSIM_UPDATE_DOCS=1\n  file:   " << file_line
                << "\n  schema: " << schema_line;
}

TEST(ScenarioDocs, MarkdownMatchesTheSchemaTable) {
  expect_current(kDocsDir + "scenario.md", scenario_schema_markdown());
}

TEST(ScenarioDocs, JsonSchemaMatchesTheSchemaTable) {
  expect_current(kDocsDir + "scenario.schema.json", scenario_json_schema());
}

TEST(ScenarioDocs, EveryKeyOfTheTableIsDocumentedWithItsUnitAndRange) {
  const std::string md = scenario_schema_markdown();
  for (const schema::Field<Scenario>& f : schema::scenario_fields()) {
    const std::string row = "| `" + f.key + "` | " + f.type + " | ";
    EXPECT_NE(md.find(row), std::string::npos) << f.key;
    EXPECT_FALSE(f.unit.empty()) << f.key;
    EXPECT_FALSE(f.allowed.empty()) << f.key;
    EXPECT_FALSE(f.doc.empty()) << f.key;
  }
  EXPECT_NE(md.find("| `body.spacing` | number | `0.001` | m | 0 < x <= 0.1 | lattice spacing; "
                    "the same for every body |"),
            std::string::npos);
  EXPECT_NE(md.find("| `shape` | choice | `cube` | - | cube, box, sphere, ellipsoid, rod, tube |"),
            std::string::npos);
  EXPECT_NE(md.find("| `solver.end_time` | number | none | s | > 0 |"), std::string::npos);
  EXPECT_NE(md.find("| `heat` | bool | `false` | - | true, false |"), std::string::npos);
}

}  // namespace
}  // namespace gs
