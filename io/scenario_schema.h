// The scenario schema: one table per YAML map (key, type, default, SI unit, allowed values, doc).
// The loader validates against these tables, writes the resolved YAML from them, and
// docs/scenario.md is generated from them (tests/io/scenario_docs_test.cpp keeps it current).
#pragma once

#include <string>
#include <vector>

#include "io/scenario.h"
#include "io/scenario_fields.h"

namespace gs {

// docs/scenario.md: the whole schema as Markdown.
std::string scenario_schema_markdown();

// docs/scenario.schema.json: the whole schema as a JSON Schema (draft-07) for editors.
std::string scenario_json_schema();

namespace schema {

const std::vector<Field<Scenario>>& scenario_fields();  // the top-level map, in reading order

// A JSON Schema of a top-level map with these keys (and `base:`); throws std::logic_error naming
// the key for a shape it cannot write (kUnset, a list without entry table).
std::string json_schema(const std::vector<KeyShape>& top_level, const std::string& title);

inline constexpr double kAbsoluteZero = -273.15;  // [degC]
inline constexpr double kHottest = 3000.0;        // [degC] far above any glass working temperature

// The body and material sections and the bodies list (io/scenario_schema_bodies.cpp).
std::vector<Field<Scenario>> body_fields();
std::vector<Field<Scenario>> material_fields();
Field<Scenario> bodies_field();
const std::vector<Field<MoreBody>>& body_entry_fields();

// The render, outputs and falcon sections (io/scenario_schema_render.cpp).
std::vector<Field<Scenario>> render_output_falcon_fields();

// Entries of the lists (io/scenario_schema_lists.cpp).
Field<Scenario> tools_field();
const std::vector<Field<ToolTrack>>& tweezers_fields();
const std::vector<Field<ToolTrack>>& burner_fields();
const std::vector<Field<ToolKeyframe>>& tweezers_keyframe_fields();
const std::vector<Field<ToolKeyframe>>& burner_keyframe_fields();
const std::vector<Field<HeatPass>>& heat_pass_fields();
const std::vector<Field<CameraKeyframe>>& camera_keyframe_fields();
const std::vector<Field<LightKeyframe>>& light_keyframe_fields();

}  // namespace schema
}  // namespace gs
