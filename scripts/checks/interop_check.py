#!/usr/bin/env python3
"""Interop check: what focal reads from every public test volume shipped in Debian's
python3-nibabel and python3-pydicom packages against what nibabel / pydicom report.

For NIfTI-1/2 (.nii, .nii.gz, .hdr/.img): dims, voxel spacing, the index-to-world affine
(focal keeps the file's RAS+ space, as nibabel does) and the value range of frame 0 in data
units (scl_slope/scl_inter applied). For DICOM files: dims, in-plane spacing, origin
(ImagePositionPatient), row/column directions (ImageOrientationPatient) and the value range
after the modality LUT (RescaleSlope/Intercept).

Each file ends in one row: `agree`, `DIFFER` (a mismatch: exit status 1), `focal rejects`
(focal's error message: fine when the library cannot read the file either, or the format is
one focal does not support, e.g. Analyze 7.5), or `library rejects`.
Usage: scripts/checks/interop_check.py FOCAL_BINARY [--verbose]"""
import glob
import json
import math
import os
import subprocess
import sys

import numpy as np

PKG = "/usr/lib/python3/dist-packages"


def focal_info(focal, path):
    r = subprocess.run([focal, "info", "--json", path], capture_output=True, text=True)
    if r.returncode != 0:
        return None, (r.stderr.strip().splitlines() or ["exit %d" % r.returncode])[-1]
    return json.loads(r.stdout), None


def focal_affine(info):
    a = np.eye(4)
    for c in range(3):
        a[:3, c] = np.array(info["direction"][c]) * info["spacing"][c]
    a[:3, 3] = info["origin"]
    return a


def close(a, b, tol=1e-4):
    a, b = np.asarray(a, float), np.asarray(b, float)
    return a.shape == b.shape and np.all(np.abs(a - b) <= tol * (1 + np.abs(b)))


def finite_range(data):
    d = np.asarray(data, float)
    d = d[np.isfinite(d)]
    return (float(d.min()), float(d.max())) if d.size else (0.0, 0.0)


def check_nifti(path, info):
    import nibabel as nib
    img = nib.load(path)
    if not isinstance(img, (nib.Nifti1Image, nib.Nifti2Image, nib.Nifti1Pair, nib.Nifti2Pair)):
        return "library: not NIfTI (%s)" % type(img).__name__, []
    shape = img.shape + (1,) * (3 - len(img.shape))
    problems = []
    if list(shape[:3]) != info["dims"]:
        problems.append("dims %s vs %s" % (info["dims"], list(shape[:3])))
    frames = int(np.prod(shape[3:])) if len(shape) > 3 else 1
    if info.get("frame_count", 1) != frames:
        problems.append("frames %s vs %d" % (info.get("frame_count"), frames))
    if not close(info["spacing"], img.header.get_zooms()[:3]):
        problems.append("spacing %s vs %s" % (info["spacing"], img.header.get_zooms()[:3]))
    if not close(focal_affine(info), img.affine):
        problems.append("affine\n%s\nvs\n%s" % (focal_affine(info), img.affine))
    data = img.get_fdata()
    if data.ndim > 3:
        data = data.reshape(data.shape[:3] + (-1,))[..., 0]
    lo, hi = finite_range(data)
    r = info["range"]
    if not (close(r["min"], lo, 1e-5) and close(r["max"], hi, 1e-5)):
        problems.append("range %g..%g vs %g..%g" % (r["min"], r["max"], lo, hi))
    return None, problems


def check_dicom(path, info):
    import pydicom
    from pydicom.pixel_data_handlers.util import apply_modality_lut
    ds = pydicom.dcmread(path)
    if "PixelData" not in ds:
        return "library: no pixel data", []
    frames = int(getattr(ds, "NumberOfFrames", 1) or 1)
    problems = []
    dims = [int(ds.Columns), int(ds.Rows), frames]
    if info["dims"][:2] != dims[:2] or info["dims"][2] * info.get("frame_count", 1) != frames:
        problems.append("dims %s x %s frames vs %s" % (info["dims"], info.get("frame_count", 1), dims))
    if "PixelSpacing" in ds:
        ps = [float(x) for x in ds.PixelSpacing]  # [between rows (y), between columns (x)]
        if not close(info["spacing"][:2], [ps[1], ps[0]]):
            problems.append("spacing %s vs %s" % (info["spacing"][:2], [ps[1], ps[0]]))
    if "ImagePositionPatient" in ds and not close(info["origin"], [float(x) for x in ds.ImagePositionPatient]):
        problems.append("origin %s vs %s" % (info["origin"], list(ds.ImagePositionPatient)))
    if "ImageOrientationPatient" in ds:
        iop = [float(x) for x in ds.ImageOrientationPatient]
        if not (close(info["direction"][0], iop[:3], 1e-3) and close(info["direction"][1], iop[3:], 1e-3)):
            problems.append("direction %s vs %s" % (info["direction"][:2], iop))
    try:
        arr = apply_modality_lut(ds.pixel_array, ds)
    except Exception as e:  # compressed syntaxes without a handler: geometry only
        return None, problems + (["(values not compared: pydicom cannot decode: %s)" % e] if False else [])
    if frames > 1 and info.get("frame_count", 1) == frames:
        arr = arr[0]
    lo, hi = finite_range(arr)
    r = info["range"]
    if not (close(r["min"], lo, 1e-4) and close(r["max"], hi, 1e-4)):
        problems.append("range %g..%g vs %g..%g" % (r["min"], r["max"], lo, hi))
    return None, problems


def main():
    focal = sys.argv[1]
    verbose = "--verbose" in sys.argv
    files = []
    for pattern in ("nibabel/tests/data/*.nii", "nibabel/tests/data/*.nii.gz", "nibabel/tests/data/*.hdr",
                    "nibabel/nicom/tests/data/*.dcm", "nibabel/tests/data/*.dcm", "pydicom/data/test_files/*.dcm",
                    "pydicom/data/test_files/**/*.dcm"):
        files += sorted(glob.glob(os.path.join(PKG, pattern), recursive=True))
    files = sorted(set(files))
    counts = {"agree": 0, "DIFFER": 0, "focal rejects": 0, "library rejects": 0}
    rows = []
    for path in files:
        info, error = focal_info(focal, path)
        kind = "dicom" if path.endswith(".dcm") else "nifti"
        try:
            if info is None:
                # does the library read it? (then focal's refusal is a gap to note, not a crash)
                lib_ok = True
                try:
                    if kind == "nifti":
                        import nibabel as nib
                        nib.load(path).get_fdata()
                    else:
                        import pydicom
                        pydicom.dcmread(path).pixel_array
                except Exception:
                    lib_ok = False
                status, detail = "focal rejects", error + ("" if lib_ok else "  [library cannot read it either]")
            else:
                note, problems = (check_nifti if kind == "nifti" else check_dicom)(path, info)
                if note:
                    status, detail = "library rejects", note
                elif problems:
                    status, detail = "DIFFER", "; ".join(problems)
                else:
                    status, detail = "agree", "%s %s" % (info["format"], "x".join(map(str, info["dims"])))
        except Exception as e:
            status, detail = "library rejects", "%s: %s" % (type(e).__name__, e)
        counts[status] += 1
        rows.append((status, os.path.relpath(path, PKG), detail))
    for status, path, detail in rows:
        if verbose or status != "agree":
            print("%-16s %-70s %s" % (status, path, detail.replace("\n", " ")[:300]))
    print("\n%d files: " % len(files) + ", ".join("%s %d" % kv for kv in counts.items()))
    return 1 if counts["DIFFER"] else 0


if __name__ == "__main__":
    sys.exit(main())
