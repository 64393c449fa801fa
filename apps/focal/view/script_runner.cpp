#include "script_runner.h"

#include <cmath>

#include <fmt/format.h>

#include <focal/core/error.h>

namespace focal::view {

namespace {

bool needs_idle(const std::string& verb) {
  return verb == "screenshot" || verb == "screenshot-window" || verb == "wait-idle" || verb == "save-scene" ||
         verb == "expect-focus-depth" || verb == "expect-frame" || verb == "expect-header";
}

bool on_off(const ScriptStep& step) {
  const std::string& v = step.args.at(0);
  if (v == "on" || v == "true" || v == "1") return true;
  if (v == "off" || v == "false" || v == "0") return false;
  throw InputError("script", fmt::format("expected on or off, got \"{}\"", v));
}

} // namespace

std::optional<std::string> ScriptRunner::take_window_capture() {
  auto c = m_capture;
  m_capture.reset();
  return c;
}

bool ScriptRunner::run(const ScriptStep& s, ScriptTarget& v) {
  const std::string& verb = s.verb;
  if (verb == "wait-frames") {
    if (m_frames_left < 0) m_frames_left = static_cast<int>(s.number(0));
    return m_frames_left-- <= 0;
  }
  if (!v.ready() || v.opening()) return false;
  if (needs_idle(verb) && !v.idle()) return false;
  if (verb == "wait-frame") return v.current_frame() == static_cast<int>(s.number(0));
  if (verb == "wait-export") {
    if (v.exporting()) return false;
    if (v.export_error()) throw InputError("script", "the export failed: " + *v.export_error());
    return true;
  }
  if (verb == "orbit")
    v.orbit(s.number(0), s.number(1));
  else if (verb == "pan")
    v.pan({s.number(0), s.number(1)});
  else if (verb == "zoom")
    v.zoom(s.number(0));
  else if (verb == "reset")
    v.reset_camera();
  else if (verb == "view") {
    const auto view = parse_enum<NamedView>(s.args[0]);
    if (!view)
      throw InputError("script", fmt::format("expected one of {}, got \"{}\"", enum_choices<NamedView>(), s.args[0]));
    v.standard_view(*view);
  } else if (verb == "click") {
    const int w = v.image_size().x, h = v.image_size().y;
    if (s.number(0) < 0 || s.number(1) < 0 || s.number(0) >= w || s.number(1) >= h)
      throw InputError("script", fmt::format("pixel {},{} is outside the {}x{} image", s.number(0), s.number(1), w, h));
    if (!v.click_focus({s.number(0), s.number(1)}))
      throw InputError("script", fmt::format("the ray of pixel {},{} never reaches opacity 0.5: nothing to focus on",
                                             s.number(0), s.number(1)));
  } else if (verb == "pick-plane") {
    v.pick_plane();
  } else if (verb == "show-focal-plane") {
    v.set_show_focal_plane(on_off(s));
  } else if (verb == "set")
    v.set(s.args[0], s.args[1]);
  else if (verb == "renderer")
    v.set_renderer(s.args[0]);
  else if (verb == "autofocus")
    v.set_autofocus(on_off(s));
  else if (verb == "frame")
    v.show_frame(static_cast<int>(s.number(0)));
  else if (verb == "step")
    v.show_frame(v.current_frame() + (s.numbers.empty() ? 1 : static_cast<int>(s.number(0))));
  else if (verb == "play")
    v.play(true);
  else if (verb == "pause")
    v.play(false);
  else if (verb == "open")
    v.open(s.args[0]);
  else if (verb == "screenshot")
    v.screenshot(s.args[0]);
  else if (verb == "screenshot-window")
    m_capture = s.args[0];
  else if (verb == "save-scene")
    v.save_scene(s.args[0]);
  else if (verb == "expect-focus-depth") {
    const double z = v.focus_depth();
    if (std::abs(z - s.number(0)) > s.number(1))
      throw InputError("script",
                       fmt::format("focus depth is {:.4g}, expected {:.4g} +- {:.4g}", z, s.number(0), s.number(1)));
  } else if (verb == "add-keyframe") {
    v.add_keyframe(s.number(0));
  } else if (verb == "remove-keyframe") {
    v.remove_keyframe(static_cast<std::size_t>(s.number(0)));
  } else if (verb == "scrub") {
    v.scrub(s.number(0));
  } else if (verb == "save-animation") {
    v.save_animation(s.args[0]);
  } else if (verb == "export-animation") {
    v.export_animation(s.args[0], s.args[1]);
  } else if (verb == "expect-frame") {
    if (v.current_frame() != static_cast<int>(s.number(0)))
      throw InputError("script", fmt::format("frame {} is shown, expected {}", v.current_frame(), s.number(0)));
  } else if (verb == "expect-header") {
    const std::string& text = s.args.at(0);
    const std::string header = v.header_text();
    if (header.find(text) == std::string::npos)
      throw InputError("script", fmt::format("the header reads \"{}\", expected it to contain \"{}\"", header, text));
  }
  return true;
}

ScriptStatus ScriptRunner::advance(ScriptTarget& viewer, double wall) {
  while (m_next < m_script.steps.size()) {
    const ScriptStep& step = m_script.steps[m_next];
    const auto fail = [&](const std::string& message) {
      m_error = fmt::format("{}: {}: {}", m_script.where(step), step.verb, message);
      return ScriptStatus::failed;
    };
    if (const auto failure = viewer.failure(); failure && step.verb != "wait-frames") return fail(*failure);
    bool finished = false;
    try {
      finished = run(step, viewer);
    } catch (const InputError& e) {
      return fail(e.source() == "script" ? e.message() : e.what());
    } catch (const std::exception& e) {
      return fail(e.what());
    }
    if (!finished) {
      if (m_waiting_since < 0.0) m_waiting_since = wall;
      if (wall - m_waiting_since > m_timeout)
        return fail(fmt::format("timed out after {:.0f} s waiting for the viewer to become idle", m_timeout));
      return ScriptStatus::running;
    }
    m_waiting_since = -1.0;
    m_frames_left = -1;
    ++m_next;
    if (step.verb == "screenshot-window" || step.verb == "open" || step.verb == "frame" || step.verb == "step")
      return ScriptStatus::running; // let a frame pass (capture, start the load)
  }
  return ScriptStatus::done;
}

} // namespace focal::view
