// The `scene:` section of a scene experiment: explicit fibers (a straight tip-to-tip
// segment or a polyline of cap centres) with their initial motion, fixed elements and
// loads, and plane walls. Used by io/config_parser.cpp; not part of the public API.
#pragma once

#include "io/config.h"
#include "io/yaml_reader.h"

namespace fiberdem {

/// Validates and reads `scene` (required: a non-empty `fibers` list). Element counts
/// given as `auto` are resolved here, so every SceneFiber::elements of a start/end fiber
/// is >= 1; wall normals come out unit length.
SceneConfig parse_scene_section(const YamlReader& scene);

}  // namespace fiberdem
