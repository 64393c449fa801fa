#!/usr/bin/env python3
"""Writes the seed corpora fuzz/corpus/<target>/: small valid files of every format and
variant the readers support (python3 standard library only; deterministic output).

Run from the repository root: python3 fuzz/make_seeds.py
"""
import gzip
import json
import os
import struct
import zlib

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def put(target, name, data):
    os.makedirs(os.path.join(ROOT, target), exist_ok=True)
    if isinstance(data, str):
        data = data.encode()
    with open(os.path.join(ROOT, target, name), "wb") as f:
        f.write(data)


def gz(data):
    return gzip.compress(data, compresslevel=6, mtime=0)


def pattern(n, fmt="B", endian="<"):
    """n voxels of the tests' pattern (i + 3j + 7k) % 100 as struct format `fmt`."""
    values = [(i * 37) % 100 for i in range(n)]
    if fmt in "fd":
        values = [v * 0.5 for v in values]
    return struct.pack(endian + fmt * n, *values)


# NRRD, attached (.nrrd) ----------------------------------------------------------------
def nrrd_header(fields):
    return "NRRD0004\n# focal fuzz seed\n" + "".join(f"{k}: {v}\n" for k, v in fields) + "\n"


put("nrrd", "uint8_raw.nrrd",
    nrrd_header([("type", "uchar"), ("dimension", 3), ("sizes", "4 3 2"), ("encoding", "raw"),
                 ("spacings", "1 1 2.5")]).encode() + pattern(24))
put("nrrd", "int16_gzip_directions.nrrd",
    nrrd_header([("type", "short"), ("dimension", 3), ("space", "left-posterior-superior"),
                 ("sizes", "3 3 3"), ("space directions", "(0.5,0,0) (0,0.5,0) (0,0.1,2)"),
                 ("space origin", "(-10,20,5)"), ("endian", "little"), ("encoding", "gzip"),
                 ("kinds", "domain domain domain")]).encode() + gz(pattern(27, "h")))
put("nrrd", "float_big_skip.nrrd",
    nrrd_header([("type", "float"), ("dimension", 3), ("sizes", "2 2 2"), ("endian", "big"),
                 ("encoding", "raw"), ("byte skip", 4)]).encode() + b"\0\0\0\0" + pattern(8, "f", ">"))

# NRRD, detached (.nhdr): the harness writes data.raw / data.raw.gz (4096 bytes) beside it
put("nhdr", "raw.nhdr", nrrd_header([("type", "uint8"), ("dimension", 3), ("sizes", "16 16 16"),
                                    ("encoding", "raw"), ("data file", "data.raw")]))
put("nhdr", "gzip_int16.nhdr", nrrd_header([("type", "int16"), ("dimension", 3), ("sizes", "8 8 4"),
                                           ("endian", "little"), ("encoding", "gzip"),
                                           ("spacings", "0.7 0.7 1.5"), ("data file", "data.raw.gz")]))
put("nhdr", "skips.nhdr", nrrd_header([("type", "ushort"), ("dimension", 3), ("sizes", "4 4 4"),
                                      ("endian", "big"), ("encoding", "raw"), ("line skip", 1),
                                      ("byte skip", -1), ("datafile", "data.raw")]))


# NIfTI-1 / NIfTI-2 (.nii, single file) ---------------------------------------------------
def nifti1(dims, datatype, bitpix, voxels, sform=None, qform=None, slope=0.0, inter=0.0, pixdim=(1, 1, 1)):
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8h", h, 40, *dim)
    struct.pack_into("<hh", h, 70, datatype, bitpix)
    struct.pack_into("<8f", h, 76, -1.0 if qform else 1.0, *pixdim, 1, 1, 1, 1)
    struct.pack_into("<f", h, 108, 352.0)  # vox_offset
    struct.pack_into("<ff", h, 112, slope, inter)
    if qform:
        struct.pack_into("<h", h, 252, 1)
        struct.pack_into("<6f", h, 256, *qform)
    if sform:
        struct.pack_into("<h", h, 254, 2)
        struct.pack_into("<12f", h, 280, *sform)
    h[344:348] = b"n+1\0"
    return bytes(h) + b"\0" * 4 + voxels


def nifti2(dims, datatype, bitpix, voxels, pixdim=(1, 1, 1)):
    h = bytearray(540)
    struct.pack_into("<i", h, 0, 540)
    h[4:12] = b"n+2\0\r\n\x1a\n"
    struct.pack_into("<hh", h, 12, datatype, bitpix)
    dim = [len(dims)] + list(dims) + [1] * (7 - len(dims))
    struct.pack_into("<8q", h, 16, *dim)
    struct.pack_into("<8d", h, 104, 1.0, *pixdim, 1, 1, 1, 1)
    struct.pack_into("<q", h, 168, 544)  # vox_offset
    struct.pack_into("<dd", h, 176, 2.0, -1.0)  # scl_slope, scl_inter
    return bytes(h) + b"\0" * 4 + voxels


n1_sform = nifti1((4, 3, 2), 2, 8, pattern(24),
                  sform=(0.9, 0, 0, -12, 0, 1.1, 0.2, 30, 0, 0, 2.5, -4))
n1_qform = nifti1((3, 3, 2), 4, 16, pattern(18, "h"), qform=(0.0, 0.0, 0.38268343, 1, 2, 3),
                  slope=0.5, inter=-100, pixdim=(0.5, 0.5, 2))
n1_4d = nifti1((2, 2, 2, 3), 16, 32, pattern(24, "f"), pixdim=(1, 2, 3))
n2_float = nifti2((3, 2, 2), 16, 32, pattern(12, "f"), pixdim=(0.8, 0.8, 1.2))
put("nifti", "uint8_sform.nii", n1_sform)
put("nifti", "int16_qform_scaled.nii", n1_qform)
put("nifti", "float_4d.nii", n1_4d)
put("nifti", "nifti2_float.nii", n2_float)
put("nifti_gz", "uint8_sform.nii.gz", gz(n1_sform))
put("nifti_gz", "nifti2_float.nii.gz", gz(n2_float))
put("nifti_gz", "int16_qform_plain.nii", n1_qform)  # no gzip magic: the harness compresses it


# MetaImage (.mha, LOCAL data) ----------------------------------------------------------
def mha(fields, data):
    return ("".join(f"{k} = {v}\n" for k, v in fields) + "ElementDataFile = LOCAL\n").encode() + data


put("metaimage", "uchar.mha", mha([("ObjectType", "Image"), ("NDims", 3), ("DimSize", "4 3 2"),
                                   ("ElementSpacing", "1 1 2"), ("ElementType", "MET_UCHAR")], pattern(24)))
put("metaimage", "short_zlib.mha",
    mha([("ObjectType", "Image"), ("NDims", 3), ("BinaryData", "True"), ("BinaryDataByteOrderMSB", "False"),
         ("CompressedData", "True"), ("CompressedDataSize", len(zlib.compress(pattern(27, "h")))),
         ("TransformMatrix", "0 1 0 -1 0 0 0 0 1"), ("Offset", "-5 6 7"), ("ElementSpacing", "0.5 0.5 1"),
         ("DimSize", "3 3 3"), ("ElementType", "MET_SHORT")], zlib.compress(pattern(27, "h"))))
put("metaimage", "float_4d.mha", mha([("NDims", 4), ("DimSize", "2 2 2 2"), ("ElementType", "MET_FLOAT"),
                                      ("BinaryDataByteOrderMSB", "True")], pattern(16, "f", ">")))

# raw with a name_WxHxD_type.raw name: first line is the name (see volume_fuzzer.cpp) ------
put("raw", "uint8", b"head_4x3x2_uint8\n" + pattern(24))
put("raw", "float32", b"ct_2x2x2_float32\n" + pattern(8, "f"))
put("raw", "uint16_two_frames", b"series_3x2x2_uint16\n" + pattern(24, "H"))
put("raw", "int16", b"x_2x3x1_int16\n" + pattern(6, "h"))


# DICOM, one file (explicit VR little endian, CT image) ---------------------------------
def element(group, elem, vr, value):
    if isinstance(value, str):
        value = value.encode()
        if len(value) % 2:
            value += b"\0" if vr == "UI" else b" "
    tag = struct.pack("<HH", group, elem) + vr.encode()
    if vr in ("OB", "OW", "SQ", "UN", "UT"):
        return tag + b"\0\0" + struct.pack("<I", len(value)) + value
    return tag + struct.pack("<H", len(value)) + value


def dicom(rows, cols, pixels, frames=None):
    sop_class, sop = "1.2.840.10008.5.1.4.1.1.2", "1.2.826.0.1.3680043.2.1125.1.1"
    meta_body = (element(0x0002, 0x0001, "OB", b"\0\1") + element(0x0002, 0x0002, "UI", sop_class) +
                 element(0x0002, 0x0003, "UI", sop) + element(0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1"))
    meta = element(0x0002, 0x0000, "UL", struct.pack("<I", len(meta_body))) + meta_body
    ds = [element(0x0008, 0x0016, "UI", sop_class), element(0x0008, 0x0018, "UI", sop),
          element(0x0008, 0x0060, "CS", "CT"),
          element(0x0020, 0x000D, "UI", "1.2.826.0.1.3680043.2.1125.1.2"),
          element(0x0020, 0x000E, "UI", "1.2.826.0.1.3680043.2.1125.1.3"),
          element(0x0020, 0x0013, "IS", "1"), element(0x0020, 0x0032, "DS", "-10\\20\\5"),
          element(0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0"), element(0x0028, 0x0002, "US", struct.pack("<H", 1)),
          element(0x0028, 0x0004, "CS", "MONOCHROME2")]
    if frames:
        ds.append(element(0x0028, 0x0008, "IS", str(frames)))
    ds += [element(0x0028, 0x0010, "US", struct.pack("<H", rows)),
           element(0x0028, 0x0011, "US", struct.pack("<H", cols)), element(0x0028, 0x0030, "DS", "0.75\\0.5"),
           element(0x0028, 0x0100, "US", struct.pack("<H", 16)), element(0x0028, 0x0101, "US", struct.pack("<H", 16)),
           element(0x0028, 0x0102, "US", struct.pack("<H", 15)), element(0x0028, 0x0103, "US", struct.pack("<H", 1)),
           element(0x0028, 0x1052, "DS", "-1024"), element(0x0028, 0x1053, "DS", "1"),
           element(0x7FE0, 0x0010, "OW", pixels)]
    return b"\0" * 128 + b"DICM" + meta + b"".join(ds)


put("dicom", "ct_int16.dcm", dicom(3, 4, pattern(12, "h")))
put("dicom", "ct_multiframe.dcm", dicom(2, 2, pattern(8, "h"), frames=2))

# Scene files -----------------------------------------------------------------------------
scenes = {
    "full.json": {
        "volume": {"path": "head.nrrd", "frame": 0},
        "transfer_function": {"type": "1d", "reference_length": 0.5,
                              "points": [{"value": 0, "color": [0, 0, 0], "alpha": 0},
                                         {"value": 100, "color": [1, 0.5, 0.2], "alpha": 0.8}]},
        "shading": {"model": "phong", "ambient": 0.3, "diffuse": 0.7, "specular": 0.3, "shininess": 32,
                    "gradients": "precomputed"},
        "camera": {"eye": [0, 0, 500], "target": [0, 0, 0], "up": [0, 1, 0], "fov_y": 30},
        "dof": {"enabled": True, "mode": "calibrated", "focus": [0, 0, 10], "R": 0.05, "grid": 3},
        "render": {"width": 64, "height": 48, "slice_distance": 0.5, "background": [0, 0, 0, 1],
                   "backend": "cpu", "renderer": "reference", "lens_samples": 4, "seed": 7,
                   "tonemap": "aces", "exposure": 1.5}},
    "tf2d_view.json": {
        "volume": {"demo": True},
        "transfer_function": {"type": "2d", "primitives": [
            {"shape": "gaussian", "center": [50, 10], "half_size": [20, 5], "color": [1, 1, 1], "alpha": 0.5},
            {"shape": "triangle", "center": [10, 1], "half_size": [2, 2]}]},
        "camera": {"view": "left", "fov_y": 45},
        "shading": {"model": "emission_absorption"}},
    "preset.json": {
        "transfer_function": {"paraview_preset": "preset.json", "preset_name": "Cool to Warm",
                              "preset_range": [-100, 300]},
        "dof": {"enabled": False, "R": 0}},
}
for name, scene in scenes.items():
    put("scene", name, json.dumps(scene, indent=1))
put("scene", "comments.json", '// a comment\n{"render": {"width": 8 /* inline */, "height": 8}}\n')

# ParaView presets ----------------------------------------------------------------------
presets = {
    "cool_warm.json": [{"Name": "Cool to Warm", "ColorSpace": "Diverging", "NanColor": [1, 1, 0],
                        "RGBPoints": [0, 0.23, 0.299, 0.754, 0.5, 0.865, 0.865, 0.865, 1, 0.706, 0.016, 0.15],
                        "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}],
    "two_presets.json": [{"Name": "A", "RGBPoints": [-1000, 0, 0, 0, 2000, 1, 1, 1]},
                         {"Name": "B", "RGBPoints": [0, 1, 0, 0, 1, 0, 0, 1], "Points": [0, 0.2, 0.5, 0]}],
    "object.json": {"Name": "single", "RGBPoints": [5, 0.1, 0.2, 0.3]},
}
for name, preset in presets.items():
    put("paraview_preset", name, json.dumps(preset))

# Animation files -------------------------------------------------------------------------
# The shipped animation files verbatim (comments included; their base scene files are copied
# beside each input by the fuzzer), and inline ones with every kind of focus key and length.
SCENES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scenes")
for name in sorted(os.listdir(SCENES)):
    with open(os.path.join(SCENES, name)) as f:
        text = f.read()
    if '"tracks"' in text:
        put("animation", name, text)
small_demo = {"volume": {"demo": True}, "camera": {"view": "anterior", "fov_y": 30},
              "transfer_function": {"type": "1d", "points": [{"value": 0.4, "color": [1, 1, 1], "alpha": 0},
                                                             {"value": 0.6, "color": [1, 0.7, 0.4], "alpha": 1}]},
              "dof": {"enabled": True, "mode": "calibrated", "R": 0.04},
              "render": {"width": 16, "height": 12}}
animations = {
    "focus_kinds.json": {
        "scene": small_demo, "fps": 4, "frames": 9,
        "tracks": [{"key": "dof.focus", "interpolation": "smooth",
                    "keys": [{"time": 0, "value": {"pixel": [8, 6]}}, {"time": 1, "value": "auto"},
                             {"time": 2, "value": [0, 0, 0]}]},
                   {"key": "dof.R", "keys": [{"time": 0, "value": 0.02}, {"time": 2, "value": 0.06}]}]},
    "orbit_fit.json": {
        "scene": small_demo, "fps": 2, "duration": 1.5,
        "tracks": [{"key": "camera.eye", "interpolation": "catmull_rom",
                    "keys": [{"time": 0, "value": [300, 0, 300]}, {"time": 0.5, "value": [0, -300, 300]},
                             {"time": 1.5, "value": [-300, 0, 300]}]},
                   {"key": "camera.target", "keys": [{"time": 0, "value": [0, 0, 0]}]},
                   {"key": "transfer_function.points[1].alpha", "keys": [{"time": 0, "value": 0.5}]}]},
    "series.json": {
        "scene": {"volume": {"path": "series_8x8x8_uint8.raw"}, "render": {"width": 8, "height": 8}},
        "fps": 24, "duration": 0.5,
        "tracks": [{"key": "volume.frame", "keys": [{"time": 0, "value": 0}, {"time": 0.5, "value": 3}]}]},
}
for name, anim in animations.items():
    put("animation", name, json.dumps(anim, indent=1))
