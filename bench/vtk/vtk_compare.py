#!/usr/bin/python3
"""Times VTK's CPU ray caster (vtkFixedPointVolumeRayCastMapper) or, with --mapper gpu, its
GPU ray caster (vtkOpenGLGPUVolumeRayCastMapper, through vtkGPUVolumeRayCastMapper) on a
focal scene.

Same volume, image size, sample distance, transfer function, shading and camera as
`focal bench`: the scene JSON (with // comments) gives the TF points, Phong coefficients,
camera eye/target/up/fov_y and render size; the volume is read from an uncompressed NRRD
written by focal_resample (FACTOR 1), so VTK sees exactly the voxels focal reads, placed in
the same world space (index -> world through the volume's user matrix). Sample distance =
focal's slice distance (render.slice_distance or half the smallest spacing, docs/design.md §3).
Opacity unit distance = focal's reference length (transfer_function.reference_length or the
smallest spacing), so both apply the same opacity correction. Light: VTK's headlight (at
the eye), as focal lights from the eye. Frames: one warm-up render (VTK computes its
gradient normals and min-max structure there), then N renders with the camera orbiting
about its up axis through the target by ORBIT degrees per frame, as `focal bench` does;
median and min ms of rw.Render().

Approximations (printed as "notes"): a 2D TF (MRI scene) is projected to 1D - VTK's CPU
mapper has no 2D TFs - as the strongest primitive at each value, gradient axis ignored.
VTK's CPU mapper always uses precomputed, quantised gradient normals; its GPU mapper takes
central differences on the fly in the shader. The GPU mapper renders through whatever GL
the X server gives (under xvfb-run: Mesa llvmpipe, the GL focal's `--renderer gl` gets
without a GPU); the frame time includes glFinish (Render() returns after the frame).

Needs python3-vtk9 and an X server (bench/vtk/run.sh uses xvfb-run). Usage:
  vtk_compare.py SCENE.json VOLUME.nhdr [--mapper cpu|gpu] [--size N] [--frames N] [--threads N] [--orbit DEG]
                 [--json] [--png OUT]
"""
import argparse
import json
import math
import re
import statistics
import sys
import time

import vtk


def load_jsonc(path):
    """JSON with // and /* */ comments outside strings (focal's scene format)."""
    text, out, i, in_str = open(path).read(), [], 0, False
    while i < len(text):
        c = text[i]
        if in_str:
            out.append(c)
            if c == "\\":
                out.append(text[i + 1]); i += 1
            elif c == '"':
                in_str = False
        elif c == '"':
            in_str = True; out.append(c)
        elif text.startswith("//", i):
            while i < len(text) and text[i] != "\n": i += 1
            continue
        elif text.startswith("/*", i):
            i = text.index("*/", i) + 2
            continue
        else:
            out.append(c)
        i += 1
    return json.loads(re.sub(r",(\s*[}\]])", r"\1", "".join(out)))


def read_nhdr(path):
    """The detached headers focal_resample writes: sizes, type, space directions/origin, data file."""
    fields = {}
    for line in open(path):
        if ":" in line and not line.startswith("#"):
            k, v = line.split(":", 1)
            fields[k.strip()] = v.strip()
    dims = [int(x) for x in fields["sizes"].split()]
    cols = [[float(x) for x in c.split(",")] for c in re.findall(r"\(([^)]*)\)", fields["space directions"])]
    origin = [float(x) for x in re.findall(r"\(([^)]*)\)", fields["space origin"])[0].split(",")]
    spacing = [math.sqrt(sum(x * x for x in c)) for c in cols]
    direction = [[c[r] / s for c, s in zip(cols, spacing)] for r in range(3)]  # rows of D (columns = axes)
    import os
    data = os.path.join(os.path.dirname(path), fields["data file"])
    assert fields.get("encoding", "raw") == "raw", "VTK side needs encoding: raw (use focal_resample ... 1)"
    return dims, fields["type"], spacing, origin, direction, data


def tf_functions(tf, notes):
    color, opacity = vtk.vtkColorTransferFunction(), vtk.vtkPiecewiseFunction()
    if tf.get("type", "1d") == "1d":
        for p in tf["points"]:
            color.AddRGBPoint(p["value"], *p["color"])
            opacity.AddPoint(p["value"], p["alpha"])
        return color, opacity
    notes.append("2D TF projected to 1D (strongest primitive per value, gradient axis ignored)")
    prims = tf["primitives"]
    lo = min(p["center"][0] - p["half_size"][0] for p in prims) - 1
    hi = max(p["center"][0] + p["half_size"][0] for p in prims) + 1
    steps = 256
    for s in range(steps + 1):
        v = lo + (hi - lo) * s / steps
        best, rgb = 0.0, (0.0, 0.0, 0.0)
        for p in prims:
            if abs(v - p["center"][0]) <= p["half_size"][0] and p["alpha"] > best:
                best, rgb = p["alpha"], p["color"]
        color.AddRGBPoint(v, *rgb)
        opacity.AddPoint(v, best)
    return color, opacity


def gl_strings(rw):
    """The GL renderer and version VTK got (llvmpipe or a GPU)."""
    return [l.strip() for l in rw.ReportCapabilities().splitlines() if l.strip().startswith(("OpenGL renderer", "OpenGL version"))]


def gl_threads(rw):
    """llvmpipe's rasteriser threads (LP_NUM_THREADS, else one per CPU); 0 for a hardware GL."""
    import os
    if "llvmpipe" not in rw.ReportCapabilities():
        return 0
    return int(os.environ.get("LP_NUM_THREADS") or os.cpu_count())


def orbit(eye, target, up, degrees):
    a = math.radians(degrees)
    n = math.sqrt(sum(x * x for x in up)); k = [x / n for x in up]
    v = [e - t for e, t in zip(eye, target)]
    kxv = [k[1] * v[2] - k[2] * v[1], k[2] * v[0] - k[0] * v[2], k[0] * v[1] - k[1] * v[0]]
    kv = sum(p * q for p, q in zip(k, v))
    r = [v[i] * math.cos(a) + kxv[i] * math.sin(a) + k[i] * kv * (1 - math.cos(a)) for i in range(3)]
    return [t + x for t, x in zip(target, r)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene"); ap.add_argument("volume")
    ap.add_argument("--size", type=int); ap.add_argument("--frames", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0); ap.add_argument("--orbit", type=float, default=0.5)
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--mapper", choices=["cpu", "gpu"], default="cpu",
                    help="cpu: vtkFixedPointVolumeRayCastMapper; gpu: vtkOpenGLGPUVolumeRayCastMapper")
    ap.add_argument("--png", help="also write the last frame here (to compare with focal render --no-dof)")
    ap.add_argument("--sample-distance", type=float,
                    help="world units between samples (default: the scene's render.slice_distance, or half the smallest spacing)")
    args = ap.parse_args()
    scene, notes = load_jsonc(args.scene), []
    dims, vtype, spacing, origin, direction, data = read_nhdr(args.volume)
    render = scene.get("render", {})
    w = h = args.size if args.size else None
    w = w or render.get("width", 512); h = h or render.get("height", 512)
    delta = args.sample_distance or render.get("slice_distance", 0) or 0.5 * min(spacing)
    ref_len = scene["transfer_function"].get("reference_length") or min(spacing)

    reader = vtk.vtkImageReader2()
    reader.SetFileName(data); reader.SetFileDimensionality(3)
    reader.SetDataExtent(0, dims[0] - 1, 0, dims[1] - 1, 0, dims[2] - 1)
    {"uint8": reader.SetDataScalarTypeToUnsignedChar, "float": reader.SetDataScalarTypeToFloat}[vtype]()
    reader.SetDataByteOrderToLittleEndian(); reader.SetNumberOfScalarComponents(1)
    reader.SetDataSpacing(*spacing); reader.SetDataOrigin(0, 0, 0)
    reader.FileLowerLeftOn()  # rows as stored (x fastest, then y, then z), no flip
    reader.Update()

    color, opacity = tf_functions(scene["transfer_function"], notes)
    prop = vtk.vtkVolumeProperty()
    prop.SetColor(color); prop.SetScalarOpacity(opacity)
    prop.SetInterpolationTypeToLinear(); prop.SetScalarOpacityUnitDistance(ref_len)
    sh = scene.get("shading", {})
    if sh.get("model", "phong") == "phong":
        prop.ShadeOn()
        prop.SetAmbient(sh.get("ambient", 0.3)); prop.SetDiffuse(sh.get("diffuse", 0.7))
        prop.SetSpecular(sh.get("specular", 0.3)); prop.SetSpecularPower(sh.get("shininess", 32))
    if sh.get("gradients", "on_the_fly") == "on_the_fly" and sh.get("model", "phong") == "phong":
        notes.append("VTK precomputes (quantised) gradient normals; the scene asks focal for on-the-fly gradients")

    if args.mapper == "cpu":
        mapper = vtk.vtkFixedPointVolumeRayCastMapper()
        mapper.SetInteractiveSampleDistance(delta)
        if args.threads > 0:
            mapper.SetNumberOfThreads(args.threads)
    else:
        mapper = vtk.vtkOpenGLGPUVolumeRayCastMapper()
        mapper.UseJitteringOff()
    mapper.SetInputConnection(reader.GetOutputPort())
    mapper.SetBlendModeToComposite()
    mapper.AutoAdjustSampleDistancesOff(); mapper.LockSampleDistanceToInputSpacingOff()
    mapper.SetSampleDistance(delta); mapper.SetImageSampleDistance(1.0)

    volume = vtk.vtkVolume(); volume.SetMapper(mapper); volume.SetProperty(prop)
    m = vtk.vtkMatrix4x4()
    for r in range(3):
        for c in range(3):
            m.SetElement(r, c, direction[r][c])
        m.SetElement(r, 3, origin[r])
    volume.SetUserMatrix(m)

    ren = vtk.vtkRenderer(); ren.AddVolume(volume)
    bg = render.get("background", [0, 0, 0, 1]); ren.SetBackground(*bg[:3])
    rw = vtk.vtkRenderWindow(); rw.SetOffScreenRendering(1); rw.AddRenderer(ren); rw.SetSize(w, h)
    cam_cfg = scene.get("camera", {})
    if "eye" not in cam_cfg:
        sys.exit("vtk_compare.py: the scene needs an explicit camera (eye/target/up)")
    eye, target, up = cam_cfg["eye"], cam_cfg["target"], cam_cfg["up"]
    cam = ren.GetActiveCamera()
    cam.SetViewAngle(cam_cfg.get("fov_y", 30))

    def place(e):
        cam.SetPosition(*e); cam.SetFocalPoint(*target); cam.SetViewUp(*up)
        ren.ResetCameraClippingRange()

    place(eye)
    t0 = time.perf_counter(); rw.Render(); warm = (time.perf_counter() - t0) * 1e3
    ms = []
    for f in range(args.frames):
        place(orbit(eye, target, up, args.orbit * (f + 1)))
        t0 = time.perf_counter(); rw.Render(); ms.append((time.perf_counter() - t0) * 1e3)
    threads = mapper.GetNumberOfThreads() if args.mapper == "cpu" else gl_threads(rw)
    if args.png:
        grab = vtk.vtkWindowToImageFilter(); grab.SetInput(rw); grab.ReadFrontBufferOff(); grab.Update()
        png = vtk.vtkPNGWriter(); png.SetFileName(args.png); png.SetInputConnection(grab.GetOutputPort()); png.Write()
    out = {"peer": mapper.GetClassName(), "gl": gl_strings(rw) if args.mapper == "gpu" else [], "vtk": vtk.vtkVersion.GetVTKVersion(), "width": w, "height": h,
           "dims": dims, "sample_distance": delta, "threads": threads, "frames": args.frames, "warmup_ms": warm,
           "median_ms": statistics.median(ms), "min_ms": min(ms), "fps": 1e3 / statistics.median(ms), "notes": notes}
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"VTK {out['vtk']} {out['peer']}: {w}x{h}, {threads} threads, sample distance {delta:g}, "
              f"median {out['median_ms']:.1f} ms, min {out['min_ms']:.1f} ms (warm-up {warm:.0f} ms)")
        for n in notes:
            print("note:", n)


if __name__ == "__main__":
    main()
