"""Images: 8-bit sRGB, finishing, files and metrics."""

import numpy as np
import pytest

import focal


def test_to_srgb8_of_linear_values():
    image = np.zeros((1, 3, 4), np.float32)
    image[0, :, :] = [[0, 0, 0, 1], [1, 1, 1, 1], [0.5, 0.5, 0.5, 1]]
    codes = focal.to_srgb8(image)
    assert codes.dtype == np.uint8 and codes.shape == (1, 3, 4)
    assert codes[0, :, 0].tolist() == [0, 255, 188] and codes[0, :, 3].tolist() == [255] * 3


def test_finish_composites_over_the_background():
    image = np.zeros((2, 2, 4), np.float32)  # nothing drawn
    white = focal.finish(image, background=(1, 1, 1))
    assert np.array_equal(white, np.ones((2, 2, 4), np.float32))
    assert focal.to_srgb8(image, background=(1, 0, 0, 1))[0, 0].tolist() == [255, 0, 0, 255]


def test_write_and_read_back(tmp_path, small_demo):
    image = focal.finish(focal.render(small_demo), small_demo)
    focal.write_image(tmp_path / "x.exr", image)
    assert np.array_equal(focal.read_image(tmp_path / "x.exr"), image)
    focal.write_image(tmp_path / "x.png", image)
    assert np.array_equal(focal.to_srgb8(focal.read_image(tmp_path / "x.png")), focal.to_srgb8(image))
    focal.write_image(tmp_path / "y.png", focal.to_srgb8(image))  # opaque uint8: the same codes
    assert np.array_equal(focal.to_srgb8(focal.read_image(tmp_path / "y.png")), focal.to_srgb8(image))


def test_compare_is_the_clis(tmp_path, cli, small_demo):
    a = focal.finish(focal.render(small_demo), small_demo)
    small_demo.dof.enabled = False
    b = focal.finish(focal.render(small_demo), small_demo)
    assert focal.compare(a, a) == (float("inf"), 1.0)
    psnr, ssim = focal.compare(a, b)
    assert 10 < psnr < 100 and 0 < ssim < 1
    focal.write_image(tmp_path / "a.png", a)
    focal.write_image(tmp_path / "b.png", b)
    out = cli("compare", tmp_path / "a.png", tmp_path / "b.png").stdout
    assert f"PSNR: {psnr:.3f} dB" in out and f"SSIM: {ssim:.6f}" in out


@pytest.mark.parametrize("shape", [(4, 4), (4, 4, 2), (0, 4, 4)])
def test_bad_images_are_clear_errors(shape):
    with pytest.raises(ValueError, match=r"expected an \(H, W, 4\) or \(H, W, 3\) array"):
        focal.to_srgb8(np.zeros(shape, np.float32))
    with pytest.raises(focal.InputError):
        focal.compare(np.zeros((4, 4, 4), np.float32), np.zeros((5, 4, 4), np.float32))
