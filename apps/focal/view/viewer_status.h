#pragma once
// What the viewer tells the user over the image: the load error, and a message of a UI
// action shown for a few seconds.
#include <string>

namespace focal::view {

struct ViewerStatus {
  std::string load_error;         ///< the last load's error ("" when it succeeded)
  bool first_load_failed = false; ///< fatal for scripts: there is nothing to show
  std::string message;
  double message_until = 0.0; ///< seconds

  /// Shows `text` from `now` for `seconds`.
  void show(std::string text, double now, double seconds) {
    message = std::move(text);
    message_until = now + seconds;
  }
  bool message_visible(double now) const { return message_until > now; }
};

} // namespace focal::view
