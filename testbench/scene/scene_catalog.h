// Where `--scene S` finds its scene: S names a built-in scene (testbench/scene/scene.h) or is the path
// of a scene file (a .toml file, docs/scenes.md). One function, used by every command that
// renders (run, compare, replay, sweeps through run).
#pragma once

#include "model/render/scene_data.h"
#include "testbench/config/parameters.h"
#include "testbench/scene/scene_builder.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace bumpsim {

// The built-in scene names `--scene` accepts.
const std::vector<std::string>& scene_names();

// The run parameters' part in a scene (docs/scenes.md, "Run parameters"): light.intensity and
// light.ambient always; frame.width, frame.height, scene.map_size, scene.grid_cells,
// scene.bump_scale and material.* only when the user set them (their source is not "default");
// scene.bump_map = false always.
scene_run_settings scene_run_settings_from(const parameters& params);

// The scene `arg` names, with the run parameters that shape it: a built-in name first, else an
// existing file (a scene file, TOML), else a user_error listing the names. Throws user_error
// naming the scene (or file, line and key) when it cannot be built. Warnings (dropped
// degenerate triangles, the world map's stand-in, ...) go to `warnings` as
// "bumpsim: warning: ..." lines.
scene_data resolve_scene(const std::string& arg, const parameters& params);
scene_data resolve_scene(const std::string& arg, const parameters& params, std::ostream& warnings);

}  // namespace bumpsim
