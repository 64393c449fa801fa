#!/usr/bin/env python3
"""Calling overhead of the Python module: a small render (64x64 by default) of the demo
through focal.Renderer.render, against the time the C++ Renderer::render reports for the
same call (FrameStats setup_ms + draw_ms, measured inside the library). The difference is
what Python adds: the Python layer, argument conversion, releasing and retaking the GIL,
the SIGINT watch, wrapping the image as a numpy array.

    PYTHONPATH=build/release/python python3 python/benchmarks/call_overhead.py [--size 64] [--calls 300]
"""

import argparse
import statistics
import time

import focal


def measure(call, calls):
    """Per-call wall times (ms) and the C++ times (ms) the calls report."""
    wall, inner = [], []
    for _ in range(calls):
        t0 = time.perf_counter()
        stats = call()
        wall.append((time.perf_counter() - t0) * 1e3)
        inner.append(stats["setup_ms"] + stats["draw_ms"])
    return wall, inner


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=64, help="image width and height")
    parser.add_argument("--calls", type=int, default=300, help="renders per measurement")
    parser.add_argument("--dof", action="store_true", help="keep the demo's depth of field (default: off)")
    args = parser.parse_args()

    scene = focal.Scene.demo()
    scene.update({"render.width": args.size, "render.height": args.size, "dof.enabled": args.dof})
    volume = focal.demo_volume()
    renderer = focal.Renderer("cpu")
    core_scene, core_volume = scene._impl, volume._impl

    def through_python():
        renderer.render(scene, volume)
        return renderer.last_stats

    def through_core():  # the extension alone, without the pure-Python layer
        return renderer._impl.render(core_scene, core_volume, None)[1]

    for _ in range(20):  # warm: caches, thread pool
        through_python()
    print(f"{args.size}x{args.size} demo render, cpu renderer, {focal.thread_count()} threads, {args.calls} calls")
    print(f"{'path':<28} {'median ms':>10} {'min ms':>8} {'C++ median':>11} {'overhead median':>16} {'overhead min':>13}")
    for name, call in [("focal.Renderer.render", through_python), ("focal._core (extension)", through_core)]:
        wall, inner = measure(call, args.calls)
        overhead = [w - i for w, i in zip(wall, inner)]
        print(
            f"{name:<28} {statistics.median(wall):>10.3f} {min(wall):>8.3f} {statistics.median(inner):>11.3f}"
            f" {statistics.median(overhead) * 1e3:>13.0f} us {min(overhead) * 1e3:>10.0f} us"
        )


if __name__ == "__main__":
    main()
