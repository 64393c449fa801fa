#pragma once
// Which frame of a time series is shown and which is wanted next: stepping, and playback at
// `fps` frames per second. A wanted frame is shown once it has loaded (FrameLoader), so the
// two differ while it loads.
namespace focal::view {

struct FramePlayback {
  int shown = 0;  ///< the frame on screen
  int wanted = 0; ///< the frame asked for
  bool playing = false;
  double fps = 10.0;
  double next_time = 0.0; ///< when playback moves on, seconds

  /// Shows `frame` of a new series at once.
  void reset(int frame) { shown = wanted = frame; }
  /// Asks for `frame` of `count`, wrapped into [0, count).
  void request(int frame, int count);
  /// The frame to show at `now` of `count`: while playing, the one after the shown frame
  /// once its time has come.
  int want(double now, int count);
  /// The wanted frame has loaded and is shown from `now`.
  void show_wanted(double now);
  /// Loading the wanted frame failed: stay on the shown one and stop.
  void fail() {
    playing = false;
    wanted = shown;
  }
  /// Nothing to load or play.
  bool settled() const { return wanted == shown && !playing; }
};

} // namespace focal::view
