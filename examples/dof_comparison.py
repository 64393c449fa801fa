#!/usr/bin/env python3
"""A figure comparing focal's depth-of-field modes: no DOF, the paper's filter, the
calibrated filter and the thin-lens Monte Carlo reference, side by side, each titled with its
PSNR / SSIM against the reference.

    PYTHONPATH=build/release/python python3 examples/dof_comparison.py -o dof-comparison.png
    PYTHONPATH=build/release/python python3 examples/dof_comparison.py scenes/chest-ct.json --size 400

Without a scene it renders the built-in demo. The reference is the slow part (--lens-samples).
"""

import argparse

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt

import focal


def render_modes(scene, volume, lens_samples):
    """The four finished images (over the scene's background), by title."""
    renderer = focal.Renderer("cpu")
    images = {}
    for title, dof in [
        ("no DOF", {"enabled": False}),
        ("paper", {"enabled": True, "mode": "paper"}),
        ("calibrated", {"enabled": True, "mode": "calibrated"}),
    ]:
        variant = scene.copy()
        variant.update({f"dof.{key}": value for key, value in dof.items()})
        images[title] = focal.finish(renderer.render(variant, volume), variant)
    reference = focal.render(scene, volume, renderer="reference", lens_samples=lens_samples)
    images["reference"] = focal.finish(reference, scene)
    return images


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scene", nargs="?", help="scene file (default: the built-in demo)")
    parser.add_argument("-o", "--output", default="dof-comparison.png", help="figure file (PNG, PDF, SVG)")
    parser.add_argument("--size", type=int, default=320, help="image width and height in pixels")
    parser.add_argument("--lens-samples", type=int, default=64, help="reference renderer: samples per pixel")
    args = parser.parse_args()

    scene = focal.Scene(args.scene) if args.scene else focal.Scene.demo()
    scene.update({"render.width": args.size, "render.height": args.size, "dof.enabled": True})
    volume = focal.read_volume(scene)  # the scene's volume (the demo's, or volume.path)
    images = render_modes(scene, volume, args.lens_samples)

    fig, axes = plt.subplots(1, len(images), figsize=(3.2 * len(images), 3.9))
    for ax, (title, image) in zip(axes, images.items()):
        ax.imshow(focal.to_srgb8(image))
        if title != "reference":
            psnr, ssim = focal.compare(image, images["reference"])
            title = f"{title}\nPSNR {psnr:.1f} dB, SSIM {ssim:.3f}"
        else:
            title = f"reference\n{args.lens_samples} lens samples"
        ax.set_title(title, fontsize=10)
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(args.output, dpi=100, bbox_inches="tight")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
