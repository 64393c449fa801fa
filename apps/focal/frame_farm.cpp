#include "frame_farm.h"

#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include <focal/core/error.h>

#ifdef FOCAL_HAS_MPI
#include <mpi.h>
#endif

namespace focal::app {

namespace {

#ifdef FOCAL_HAS_MPI
enum Tag : int { tag_job = 1, tag_stop, tag_header, tag_pixels, tag_error };

struct ResultHeader {
  int frame = 0, width = 0, height = 0;
  double render_ms = 0.0;
};

// A worker's failure travels as "<kind><message>": kind 2 bad input, 3 resource limit, 1 other
// (docs/conventions.md "Errors"), so rank 0 stops with the exit code a single process would have.
[[noreturn]] void rethrow_worker_error(int rank, const std::string& text) {
  const char kind = text.empty() ? '1' : text.front();
  const std::string message = text.empty() ? std::string() : text.substr(1);
  const std::string source = fmt::format("rank {}", rank);
  if (kind == '3') throw ResourceLimitError(source, message);
  if (kind == '2') throw InputError(source, message);
  throw std::runtime_error(fmt::format("{}: {}", source, message));
}

std::string receive_text(const MPI_Status& status) {
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return text;
}

void farm_over_ranks(const ParallelRun& run, const std::vector<int>& frames, const FrameText& text_of,
                     const RenderText& render, const WriteFrame& write) {
  constexpr int k_ahead = 2; // frames queued per worker, so it never waits while rank 0 renders
  std::size_t next = 0, written = 0;
  std::map<int, FrameImage> done;
  const auto send_job = [&](int worker) {
    if (next >= frames.size()) return;
    const int frame = frames[next++];
    const std::string message = fmt::format("{}\n{}", frame, text_of(frame));
    MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, worker, tag_job, MPI_COMM_WORLD);
  };
  const auto flush = [&] {
    while (written < frames.size()) {
      const auto it = done.find(frames[written]);
      if (it == done.end()) break;
      write(it->first, it->second);
      done.erase(it);
      ++written;
    }
  };
  const auto receive = [&](const MPI_Status& status) {
    const int worker = status.MPI_SOURCE;
    if (status.MPI_TAG == tag_error) rethrow_worker_error(worker, receive_text(status));
    ResultHeader header;
    MPI_Recv(&header, sizeof header, MPI_BYTE, worker, tag_header, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    FrameImage result;
    result.render_ms = header.render_ms;
    result.image = Image(header.width, header.height);
    MPI_Recv(result.image.pixels.data(), static_cast<int>(result.image.pixels.size() * 4), MPI_FLOAT, worker,
             tag_pixels, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    done.emplace(header.frame, std::move(result));
    send_job(worker);
  };
  for (int ahead = 0; ahead < k_ahead; ++ahead)
    for (int worker = 1; worker < run.size(); ++worker) send_job(worker);
  while (written < frames.size()) {
    int arrived = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &arrived, &status);
    if (!arrived && next < frames.size()) { // nothing to collect: render a frame here
      const int frame = frames[next++];
      done.emplace(frame, render(text_of(frame)));
    } else {
      if (!arrived) MPI_Probe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      receive(status);
    }
    flush();
  }
  for (int worker = 1; worker < run.size(); ++worker) MPI_Send(nullptr, 0, MPI_CHAR, worker, tag_stop, MPI_COMM_WORLD);
}
#endif

} // namespace

void farm_frames(const ParallelRun& run, const std::vector<int>& frames, const FrameText& text_of,
                 const RenderText& render, const WriteFrame& write) {
#ifdef FOCAL_HAS_MPI
  if (run.size() > 1) return farm_over_ranks(run, frames, text_of, render, write);
#else
  (void)run;
#endif
  for (int frame : frames) write(frame, render(text_of(frame)));
}

void serve_frames(const ParallelRun& run, const RenderText& render) {
#ifdef FOCAL_HAS_MPI
  (void)run;
  ResultHeader header;
  std::vector<glm::vec4> pixels;
  MPI_Request sends[2] = {MPI_REQUEST_NULL, MPI_REQUEST_NULL};
  for (;;) {
    MPI_Status status;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
    const std::string message = receive_text(status);
    if (status.MPI_TAG == tag_stop) break;
    const std::size_t newline = message.find('\n');
    const int frame = std::stoi(message.substr(0, newline));
    FrameImage result;
    std::string failure;
    try {
      result = render(message.substr(newline + 1));
    } catch (const ResourceLimitError& e) {
      failure = fmt::format("3{}", e.what());
    } catch (const InputError& e) {
      failure = fmt::format("2{}", e.what());
    } catch (const std::exception& e) {
      failure = fmt::format("1frame {}: {}", frame, e.what());
    }
    if (!failure.empty()) { // report, then wait: rank 0 stops the run
      MPI_Send(failure.data(), static_cast<int>(failure.size()), MPI_CHAR, 0, tag_error, MPI_COMM_WORLD);
      MPI_Probe(0, tag_stop, MPI_COMM_WORLD, &status);
      return;
    }
    MPI_Waitall(2, sends, MPI_STATUSES_IGNORE); // the previous frame's buffers are free again
    header = {frame, result.image.width, result.image.height, result.render_ms};
    pixels = std::move(result.image.pixels);
    MPI_Isend(&header, sizeof header, MPI_BYTE, 0, tag_header, MPI_COMM_WORLD, &sends[0]);
    MPI_Isend(pixels.data(), static_cast<int>(pixels.size() * 4), MPI_FLOAT, 0, tag_pixels, MPI_COMM_WORLD, &sends[1]);
  }
  MPI_Waitall(2, sends, MPI_STATUSES_IGNORE);
#else
  (void)run;
  (void)render;
#endif
}

} // namespace focal::app
