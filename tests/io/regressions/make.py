#!/usr/bin/env python3
"""Writes the fuzz and review findings' reproducers (docs/robustness.md "Findings") into
this folder. Standard library only and deterministic: running it again rewrites the same
bytes (gzip with mtime 0). The files are committed; tests/io/regression_test.cpp replays
each one through the public reader entry and checks the error. README.md lists them.

    python3 tests/io/regressions/make.py
"""
import gzip
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def write(name, data):
    if isinstance(data, str):
        data = data.encode("latin-1")
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data)


# --- DICOM -------------------------------------------------------------------------------


def element(group, elem, vr, value):
    """An explicit VR little endian data element with its true length."""
    return element_with_length(group, elem, vr, len(value), value)


def element_with_length(group, elem, vr, length, value):
    """An explicit VR little endian data element declaring `length` bytes, followed by `value`."""
    head = struct.pack("<HH", group, elem) + vr
    if vr in (b"OB", b"OW", b"OF", b"SQ", b"UT", b"UN"):
        return head + struct.pack("<HI", 0, length) + value
    return head + struct.pack("<H", length) + value


def meta_group():
    """What write_meta_group in tests/io/dicom_reader_test.cpp writes before the data set:
    preamble, DICM, (0002,0000) with the exact length, then four meta elements (explicit VR
    little endian transfer syntax, CT Image Storage)."""
    meta = (
        element(0x0002, 0x0001, b"OB", b"\x00\x01")
        + element(0x0002, 0x0002, b"UI", b"1.2.840.10008.5.1.4.1.1.2\x00")
        + element(0x0002, 0x0003, b"UI", b"1.2.3.4\x00")
        + element(0x0002, 0x0010, b"UI", b"1.2.840.10008.1.2.1\x00")
    )
    return b"\x00" * 128 + b"DICM" + element(0x0002, 0x0000, b"UL", struct.pack("<I", len(meta))) + meta


# --- NIfTI-1 -----------------------------------------------------------------------------


def nifti1_header(dims, vox_offset):
    """A NIfTI-1 single-file header (348 bytes): uint8 (datatype 2, bitpix 8), pixdim 1."""
    h = bytearray(348)
    struct.pack_into("<i", h, 0, 348)
    struct.pack_into("<8h", h, 40, 3, dims[0], dims[1], dims[2], 1, 1, 1, 1)
    struct.pack_into("<hh", h, 70, 2, 8)
    struct.pack_into("<8f", h, 76, *([1.0] * 8))
    struct.pack_into("<f", h, 108, vox_offset)
    h[344:348] = b"n+1\x00"
    return bytes(h)


# --- NRRD --------------------------------------------------------------------------------


def nrrd(fields, data=b"\x00" * 8):
    """An attached NRRD: a uint8 2x2x2 header with `fields` (name, value) replacing or
    joining the defaults (before `encoding: raw`), a blank line, then `data`."""
    defaults = [("type", "uint8"), ("dimension", "3"), ("sizes", "2 2 2")]
    given = dict(fields)
    lines = ["NRRD0004"]
    for key, value in defaults:
        lines.append(f"{key}: {given.pop(key, value)}")
    lines += [f"{key}: {value}" for key, value in given.items()]
    lines.append("encoding: raw")
    return ("\n".join(lines) + "\n\n").encode("latin-1") + data


def main():
    # 1. scene JSON: a number beyond double made nlohmann throw out_of_range (406)
    write("scene_number_beyond_double.json", '{"dof": {"R": 1e400}}\n')

    # 2. DICOM: a defined length beyond the end of the file (GDCM allocated it: 775 MB)
    write(
        "dicom_element_longer_than_file.dcm",
        meta_group() + element_with_length(0x0008, 0x0060, b"CS", 0xFFF0, b"CT"),
    )
    #    the same with a 4-byte length (long VR): 0x2E4E0000 = 776 MB claimed, 16 bytes held
    write(
        "dicom_long_vr_element_longer_than_file.dcm",
        meta_group() + element_with_length(0x7FE0, 0x0010, b"OB", 0x2E4E0000, b"\x00" * 16),
    )
    #    a VR outside the standard's list
    write("dicom_invalid_vr.dcm", meta_group() + element(0x0008, 0x0060, b"ZZ", b"CT"))

    # 3. DICOM: data elements out of tag order (GDCM assertion in ReadPreValue)
    write(
        "dicom_elements_out_of_order.dcm",
        meta_group() + element(0x0028, 0x0010, b"US", b"\x02\x00") + element(0x0008, 0x0060, b"CS", b"CT"),
    )

    # 4. DICOM: the file ends right after its meta information (assertion in FileMetaInformation::Read)
    write("dicom_meta_group_only.dcm", meta_group())

    # 7. NIfTI gzip: 4x4x4 uint8 whose voxel data is 36 bytes short (the fuzz timeout's input)
    write(
        "nifti_gz_data_36_bytes_short.nii.gz",
        gzip.compress(nifti1_header((4, 4, 4), 352.0) + b"\x00" * 4 + b"\x00" * 28, compresslevel=9, mtime=0),
    )

    # 14. NRRD: a garbage centerings value (NrrdIO refuses it and leaks on that path)
    write("nrrd_centerings_garbage.nrrd", nrrd([("centerings", "NNN\x01\x02")]))
    # 15. NRRD: another field value Teem refuses (the refused-field-value leak)
    write("nrrd_kinds_garbage.nrrd", nrrd([("kinds", "garbage garbage garbage")]))

    # R1. NRRD: sizes that are no integer (cast to long long for the message was UB), skips
    #     beyond 2^40 (beyond 2^63 the cast to an integer was UB)
    write("nrrd_sizes_nan.nrrd", nrrd([("sizes", "nan 2 2")]))
    write("nrrd_sizes_1e300.nrrd", nrrd([("sizes", "1e300 2 2")]))
    write("nrrd_line_skip_beyond_2_40.nrrd", nrrd([("line skip", "1099511627777")]))
    write("nrrd_byte_skip_beyond_2_40.nrrd", nrrd([("byte skip", "1099511627777")]))
    write("nrrd_byte_skip_beyond_2_63.nrrd", nrrd([("byte skip", "1e19")]))

    # R2. NIfTI-1: a float vox_offset beyond 2^64 (the cast was UB) and just beyond 2^53
    voxels = b"\x00" * 4 + bytes(range(8))
    write("nifti_vox_offset_1e20.nii", nifti1_header((2, 2, 2), 1e20) + voxels)
    write("nifti_vox_offset_9.1e15.nii", nifti1_header((2, 2, 2), 9.1e15) + voxels)

    # R3. MetaImage: a CompressedDataSize MetaIO would allocate before reading
    write(
        "metaimage_compressed_data_size_1e9.mha",
        "NDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nCompressedData = True\n"
        "CompressedDataSize = 1000000000\nElementDataFile = LOCAL\n" + "x\x9c\x00\x00\x00\x00\x00\x00\x00\x00",
    )


if __name__ == "__main__":
    main()
