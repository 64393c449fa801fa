#pragma once
// ImGui widgets for scene keys, their kind and span read from the key table
// (scene/scene_keys.h): the viewer's sliders cover the table's slider span, clamped to the
// key's own range, so a slider can never set a value the scene file would reject.
#include <string_view>

#include <focal/scene/scene.h>

namespace focal::view {

/// A checkbox (boolean), combo (choice), integer slider, number slider or three drags (vec3)
/// for the key at `path`; `format` is the number's printf format. Returns whether the value
/// changed. An unset optional key shows nothing (the panel offers its own way to set it).
bool key_widget(Scene& scene, std::string_view path, const char* label, const char* format = "%.3f");

} // namespace focal::view
