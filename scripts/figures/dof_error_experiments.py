#!/usr/bin/env python3
"""Where calibrated depth of field differs from the thin lens, measured apart
(docs/depth-of-field.md, "Where the error comes from").

usage: PYTHONPATH=build/release/python /usr/bin/python3 scripts/figures/dof_error_experiments.py [--out DIR]
           [--lens-samples K] [--plot]

1. Kernel shape: the point-spread function of one dim voxel at depths giving CoCs of 0.5 to 16
   px, rendered by the calibrated slice renderer and by the reference with a disk and with a
   Gaussian aperture. Per CoC: the per-axis variance over rho^2/4 and the normalised fourth
   cumulant k4/k2^2 (disk -1, Gaussian 0) of the blur, each with the pinhole image's own
   cumulants subtracted (cumulants add under convolution), and the PSNR of the calibrated PSF
   against each reference PSF (both scaled to the disk PSF's peak).
2. Occlusion: two thin layers (a 4-voxel checker plane and an opaque square occluder),
   against the Gaussian-aperture reference so that kernel shape cannot matter: the occluder out
   of focus over the plane in focus, the occluder in focus over the plane out of focus, and
   both out of focus behind the focal plane.

--plot writes DIR/psf-profiles.png (radial profiles; needs matplotlib). Images are kept in DIR
(default: a temporary folder).
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np

import focal

SIZE = 129
FOV = 30.0
EYE_HEIGHT = 70.0  # the eye above the volume's centre, looking down -z


def axis_scene(dims, tf_points, size=SIZE):
    centre = [(d - 1) / 2.0 for d in dims]  # x, y, z
    return {
        "transfer_function": {"type": "1d", "points": tf_points},
        "shading": {"model": "emission_absorption"},
        "camera": {"eye": [centre[0], centre[1], centre[2] + EYE_HEIGHT], "target": centre,
                   "up": [0, 1, 0], "fov_y": FOV},
        "render": {"width": size, "height": size, "background": [0, 0, 0, 0], "slice_distance": 0.5},
    }


def pixels_per_unit(size=SIZE):
    return (size / 2.0) / math.tan(math.radians(FOV / 2.0))


def render(scene_dict, volume, renderer, **dof):
    """Renders scene_dict with the dof keys given (rate is dof.R); none: without DOF."""
    keys = {("R" if k == "rate" else k): v for k, v in dof.items()}
    scene = focal.Scene(dict(scene_dict, dof=dict(keys, enabled=bool(dof))))
    return focal.Renderer(renderer).render(scene, volume)


def cumulants(alpha):
    """Mass, per-axis variance and fourth central moment (mean over x and y) of an image."""
    h, w = alpha.shape
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    mass = alpha.sum()
    out = []
    for c in (x, y):
        mean = (alpha * c).sum() / mass
        d = c - mean
        m2 = (alpha * d ** 2).sum() / mass
        m4 = (alpha * d ** 4).sum() / mass
        out.append((m2, m4 - 3.0 * m2 * m2))
    return 0.5 * (out[0][0] + out[1][0]), 0.5 * (out[0][1] + out[1][1])


def radial_profile(alpha, bins):
    h, w = alpha.shape
    y, x = np.mgrid[0:h, 0:w].astype(np.float64)
    mass = alpha.sum()
    cx, cy = (alpha * x).sum() / mass, (alpha * y).sum() / mass
    r = np.hypot(x - cx, y - cy)
    prof = np.zeros(len(bins) - 1)
    for i in range(len(bins) - 1):
        sel = (r >= bins[i]) & (r < bins[i + 1])
        prof[i] = alpha[sel].mean() / mass if sel.any() else np.nan
    return prof


def psnr(a, b, peak):
    mse = float(((a - b) ** 2).mean())
    return math.inf if mse == 0 else 10.0 * math.log10(peak * peak / mse)


RHOS = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0)


def psf_experiment(lens_samples, out, plot):
    dims = (65, 65, 41)  # x, y, z
    data = np.zeros(dims[::-1], np.float32)
    dot_k = 20
    data[dot_k, 32, 32] = 1.0
    volume = focal.Volume(data)
    # a dim voxel (peak opacity ~0.1 per slice) so that compositing is close to linear
    tf = [{"value": 0.0, "color": [1, 1, 1], "alpha": 0.0}, {"value": 0.05, "color": [1, 1, 1], "alpha": 0.0},
          {"value": 1.0, "color": [1, 1, 1], "alpha": 0.1}]
    base = axis_scene(dims, tf)
    centre_z = (dims[2] - 1) / 2.0
    z = EYE_HEIGHT + centre_z - dot_k  # the dot's view depth
    zf = z + 12.0  # focus behind it: the dot is in the front set
    focus = [32.0, 32.0, centre_z + EYE_HEIGHT - zf]
    s = pixels_per_unit()
    pinhole = render(base, volume, "cpu")[..., 3].astype(np.float64)
    k2_0, k4_0 = cumulants(pinhole)
    rows, profiles = [], {}
    for rho in RHOS:
        rate = rho * z / (abs(z - zf) * s)
        common = dict(rate=rate, focus=focus)
        images = {
            "calibrated": render(base, volume, "cpu", mode="calibrated", **common),
            "disk": render(dict(base, render=dict(base["render"], lens_samples=lens_samples)), volume, "reference",
                           **common),
            "gaussian": render(dict(base, render=dict(base["render"], lens_samples=lens_samples)), volume,
                               "reference", aperture="gaussian", **common),
        }
        alphas = {k: v[..., 3].astype(np.float64) for k, v in images.items()}
        row = {"rho": rho}
        for name, a in alphas.items():
            k2, k4 = cumulants(a)
            k2 -= k2_0
            k4 -= k4_0
            row[name] = (k2 / (rho * rho / 4.0), k4 / (k2 * k2))
            np.save(os.path.join(out, f"psf-rho{rho:g}-{name}.npy"), a)
        peak = alphas["disk"].max()
        row["psnr_disk"] = psnr(alphas["calibrated"], alphas["disk"], peak)
        row["psnr_gaussian"] = psnr(alphas["calibrated"], alphas["gaussian"], peak)
        row["psnr_gauss_disk"] = psnr(alphas["gaussian"], alphas["disk"], peak)
        rows.append(row)
        bins = np.arange(0.0, 2.0 * rho + 3.0, max(1.0, rho / 8.0))
        profiles[rho] = (bins, {k: radial_profile(a, bins) for k, a in alphas.items()})
    print("### Point-spread function (one voxel, front set)\n")
    print("| CoC ρ (px) | variance / (ρ²/4): calibrated, disk, Gaussian | κ4/κ2²: calibrated, disk, Gaussian |"
          " PSNR calibrated vs disk | vs Gaussian | Gaussian vs disk |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        v = ", ".join(f"{r[k][0]:.3f}" for k in ("calibrated", "disk", "gaussian"))
        c = ", ".join(f"{r[k][1]:+.2f}" for k in ("calibrated", "disk", "gaussian"))
        print(f"| {r['rho']:g} | {v} | {c} | {r['psnr_disk']:.1f} dB | {r['psnr_gaussian']:.1f} dB |"
              f" {r['psnr_gauss_disk']:.1f} dB |")
    print()
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 4, figsize=(14, 3.2))
        for ax, rho in zip(axes, (2.0, 4.0, 8.0, 16.0)):
            bins, prof = profiles[rho]
            mid = 0.5 * (bins[1:] + bins[:-1])
            for name, style in (("disk", "k-"), ("gaussian", "b--"), ("calibrated", "r-")):
                keep = ~np.isnan(prof[name])
                ax.plot(mid[keep], prof[name][keep], style, label={"disk": "reference, disk aperture",
                                                       "gaussian": "reference, Gaussian aperture",
                                                       "calibrated": "calibrated"}[name])
            ax.axvline(rho, color="0.7", lw=0.8)
            ax.set_title(f"CoC ρ = {rho:g} px")
            ax.set_xlabel("distance from the centre (px)")
        axes[0].set_ylabel("PSF (per pixel, unit mass)")
        axes[0].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "psf-profiles.png"), dpi=80)
        print(f"wrote {os.path.join(out, 'psf-profiles.png')}\n")


def layers_volume(plane_k, occluder_k):
    """A 4-voxel checker plane at index z plane_k and an opaque square (x, y in 8..40) at
    occluder_k; values 0.7 (checker light), 0.5 (checker dark), 1 (occluder)."""
    dims = (65, 65, 65)
    data = np.zeros(dims[::-1], np.float32)
    i, j = np.meshgrid(np.arange(65), np.arange(65))
    data[plane_k] = np.where(((i // 4 + j // 4) % 2) == 0, 0.7, 0.5)
    data[occluder_k, 8:41, 8:41] = 1.0
    return dims, focal.Volume(data)


def occlusion_experiment(lens_samples, out):
    tf = [{"value": 0.0, "color": [0, 0, 0], "alpha": 0.0}, {"value": 0.4, "color": [0, 0, 0], "alpha": 0.0},
          {"value": 0.5, "color": [0.3, 0.3, 0.3], "alpha": 1.0}, {"value": 0.7, "color": [1, 1, 1], "alpha": 1.0},
          {"value": 0.9, "color": [0.9, 0.5, 0.2], "alpha": 1.0}, {"value": 1.0, "color": [0.9, 0.5, 0.2], "alpha": 1.0}]
    cases = [
        ("occluder out of focus, in front of the plane in focus", 16, 48, "plane", 0.04),
        ("occluder in focus, in front of the plane out of focus", 16, 48, "occluder", 0.04),
        ("both behind the focal plane, out of focus", 16, 32, "front", 0.04),
    ]
    print("### Occlusion (two thin layers, against the Gaussian-aperture reference)\n")
    print("| case | CoC plane / occluder (px) | calibrated PSNR | SSIM | no DOF PSNR |")
    print("|---|---|---|---|---|")
    for index, (label, plane_k, occ_k, focus_on, rate) in enumerate(cases):
        dims, volume = layers_volume(plane_k, occ_k)
        base = axis_scene(dims, tf)
        centre_z = (dims[2] - 1) / 2.0
        depth = lambda k: EYE_HEIGHT + centre_z - k
        zf = {"plane": depth(plane_k), "occluder": depth(occ_k), "front": depth(occ_k) - 20.0}[focus_on]
        focus = [32.0, 32.0, centre_z + EYE_HEIGHT - zf]
        s = pixels_per_unit()
        coc = lambda z: rate * abs(z - zf) * s / z
        ref_scene = dict(base, render=dict(base["render"], lens_samples=lens_samples))
        ref = render(ref_scene, volume, "reference", rate=rate, focus=focus, aperture="gaussian")
        cal = render(base, volume, "cpu", mode="calibrated", rate=rate, focus=focus)
        sharp = render(base, volume, "cpu")
        sc = focal.Scene(base)
        a8, b8, c8 = (focal.to_srgb8(x, scene=sc) for x in (cal, ref, sharp))
        (p_cal, s_cal), (p_sharp, _) = focal.compare(a8, b8), focal.compare(c8, b8)
        for name, image in (("calibrated", a8), ("reference", b8)):
            focal.write_image(os.path.join(out, f"layers-{index}-{name}.png"), image)
        print(f"| {label} | {coc(depth(plane_k)):.1f} / {coc(depth(occ_k)):.1f} | {p_cal:.1f} dB |"
              f" {s_cal:.4f} | {p_sharp:.1f} dB |")
    print()


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=None)
    ap.add_argument("--lens-samples", type=int, default=256)
    ap.add_argument("--plot", action="store_true")
    ap.add_argument("--skip-psf", action="store_true", help="only the occlusion experiment")
    args = ap.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="focal-dof-error-")
    os.makedirs(out, exist_ok=True)
    if not args.skip_psf:
        psf_experiment(args.lens_samples, out, args.plot)
    occlusion_experiment(args.lens_samples, out)


if __name__ == "__main__":
    sys.exit(main())
