"""What is written to the picture (spec: options `output` and `dither`), in
float64: the sRGB encoding of a clamped linear value, and the 8×8 Bayer dither
that replaces round(255·x)."""
from __future__ import annotations

import numpy as np

SRGB_LINEAR_LIMIT = 0.0031308


def srgb_encode(x: np.ndarray) -> np.ndarray:
    """The sRGB transfer function of values in [0, 1]."""
    x = np.asarray(x, dtype=np.float64)
    high = 1.055 * np.power(np.maximum(x, SRGB_LINEAR_LIMIT), 1.0 / 2.4) - 0.055
    return np.where(x <= SRGB_LINEAR_LIMIT, 12.92 * x, high)


def encode_output(x: np.ndarray, output: str) -> np.ndarray:
    """The clamped linear value as it is written: unchanged, or sRGB-encoded."""
    return srgb_encode(x) if output == "srgb" else np.asarray(x, dtype=np.float64)


def bayer_matrix(size: int = 8) -> np.ndarray:
    """Bₙ built by size: B₂ = [[0, 2], [3, 1]], B₂ₙ = [[4Bₙ, 4Bₙ+2], [4Bₙ+3, 4Bₙ+1]]."""
    b = np.array([[0, 2], [3, 1]])
    while b.shape[0] < size:
        b = np.block([[4 * b, 4 * b + 2], [4 * b + 3, 4 * b + 1]])
    return b


def dithered_8bit(image: np.ndarray) -> np.ndarray:
    """min(255, floor(255·x + (B[j mod 8][i mod 8] + 0.5)/64)) for an H×W×3
    image whose row 0 is the top of the saved picture."""
    height, width = image.shape[:2]
    j, i = np.meshgrid(np.arange(height), np.arange(width), indexing="ij")
    offset = (bayer_matrix(8)[j % 8, i % 8] + 0.5) / 64.0
    return np.minimum(255.0, np.floor(255.0 * image + offset[..., None])).astype(np.uint8)


def written_levels_at(value: np.ndarray, column: int, row: int, dither: bool) -> np.ndarray:
    """The 8-bit values written for `value` (as would be written) at pixel
    (column, row) of the saved picture: dithered_8bit / round(255·x) of one pixel."""
    value = np.asarray(value, dtype=np.float64)
    if not dither:
        return np.round(255.0 * np.clip(value, 0.0, 1.0)).astype(np.uint8)
    offset = (bayer_matrix(8)[row % 8, column % 8] + 0.5) / 64.0
    return np.minimum(255.0, np.floor(255.0 * value + offset)).astype(np.uint8)


def written_8bit(image: np.ndarray, dither: bool) -> np.ndarray:
    """The saved picture's 8-bit values from the values that would be written."""
    if dither:
        return dithered_8bit(image)
    return np.round(255.0 * np.clip(image, 0.0, 1.0)).astype(np.uint8)
