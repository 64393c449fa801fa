// The buffer hand-off of distributed single-frame DOF rendering (docs/distributed.md): the
// running RGBA buffer passed from rank to rank in visibility order. Measures, per buffer
// size, a ping-pong between ranks 0 and 1 (one hand-off = half a round trip) and, with 3 or
// more ranks, a chain 0 → 1 → … → n−1 (what one frame's pass over n slabs costs in
// transfers). Prints a table and the model t = α + bytes/β: α the hand-off of one pixel,
// β fitted (least squares through α) to the buffers of 1 MiB and more.
//   mpirun -n 3 build/release/bench/focal_mpi_handoff
#include <algorithm>
#include <cstdio>
#include <vector>

#include <mpi.h>

namespace {

constexpr int k_repeats = 20;

// Median seconds of `repeats` runs of `step` on every rank (rank 0's clock).
template <class F> double median_seconds(F&& step) {
  std::vector<double> times;
  for (int r = 0; r < k_repeats; ++r) {
    MPI_Barrier(MPI_COMM_WORLD);
    const double start = MPI_Wtime();
    step();
    times.push_back(MPI_Wtime() - start);
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (size < 2) {
    if (rank == 0) std::fprintf(stderr, "focal_mpi_handoff: run with mpirun -n 2 or more\n");
    MPI_Finalize();
    return 2;
  }
  // RGBA float32 buffers: 16 bytes per pixel, 1 pixel and 64² … 2048²
  const int sides[] = {1, 64, 256, 512, 1024, 2048};
  if (rank == 0)
    std::printf("%-10s %12s %16s %14s %22s\n", "image", "bytes", "hand-off (ms)", "GB/s", "chain of all ranks (ms)");
  std::vector<double> xs, ys;
  for (int side : sides) {
    const std::size_t floats = static_cast<std::size_t>(side) * side * 4;
    std::vector<float> buffer(floats, 1.0f);
    const int count = static_cast<int>(floats);
    const double round_trip = median_seconds([&] {
      if (rank == 0) {
        MPI_Send(buffer.data(), count, MPI_FLOAT, 1, 0, MPI_COMM_WORLD);
        MPI_Recv(buffer.data(), count, MPI_FLOAT, 1, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      } else if (rank == 1) {
        MPI_Recv(buffer.data(), count, MPI_FLOAT, 0, 0, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        MPI_Send(buffer.data(), count, MPI_FLOAT, 0, 0, MPI_COMM_WORLD);
      }
    });
    const double chain = median_seconds([&] {
      if (rank > 0) MPI_Recv(buffer.data(), count, MPI_FLOAT, rank - 1, 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (rank + 1 < size) MPI_Send(buffer.data(), count, MPI_FLOAT, rank + 1, 1, MPI_COMM_WORLD);
      MPI_Barrier(MPI_COMM_WORLD);
    });
    const double bytes = static_cast<double>(floats * sizeof(float));
    const double handoff = round_trip / 2.0;
    xs.push_back(bytes);
    ys.push_back(handoff);
    if (rank == 0)
      std::printf("%4dx%-5d %12.0f %16.3f %14.2f %22.3f\n", side, side, bytes, handoff * 1e3, bytes / handoff * 1e-9,
                  chain * 1e3);
  }
  if (rank == 0) {
    const double alpha = ys.front();
    double sbb = 0, sbt = 0;
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (xs[i] >= 1 << 20) {
        sbb += xs[i] * xs[i];
        sbt += xs[i] * (ys[i] - alpha);
      }
    std::printf("model: alpha = %.1f us, beta = %.2f GB/s (%d ranks)\n", alpha * 1e6, sbb / sbt * 1e-9, size);
  }
  MPI_Finalize();
  return 0;
}
