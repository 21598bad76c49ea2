"""Reads an X Window Dump (XWD, version 7), the format of Xvfb's -fbdir screen file, as a BGR
array: screenshots of rviz under Xvfb without any X client tool installed."""
import struct

import numpy as np

_HEADER = struct.Struct(">25I")  # header_size .. window_bdrwidth, big-endian


def read_xwd(data):
    """The image in data (bytes of an XWD file) as an HxWx3 uint8 BGR array."""
    if len(data) < _HEADER.size:
        raise ValueError("not an XWD file: %d bytes" % len(data))
    (header_size, version, _pixmap_format, depth, width, height, _xoffset, byte_order, _unit, _bit_order, _pad,
     bits_per_pixel, bytes_per_line, _visual, red_mask, green_mask, blue_mask, _bits_rgb, _entries, ncolours,
     *_window) = _HEADER.unpack_from(data)
    if version != 7:
        raise ValueError("XWD version %d, expected 7" % version)
    if bits_per_pixel != 32 or depth not in (24, 32):
        raise ValueError("only 24-bit TrueColor screens in 32-bit pixels are read (got depth %d, %d bpp)"
                         % (depth, bits_per_pixel))
    start = header_size + 12 * ncolours
    if len(data) < start + bytes_per_line * height:
        raise ValueError("XWD file cut short: %d bytes for %dx%d" % (len(data), width, height))
    rows = np.frombuffer(data, dtype=np.uint8, count=bytes_per_line * height, offset=start).reshape(height, -1)
    pixels = rows[:, :width * 4].copy().view(">u4" if byte_order == 1 else "<u4").reshape(height, width)
    out = np.empty((height, width, 3), dtype=np.uint8)
    for channel, mask in ((2, red_mask), (1, green_mask), (0, blue_mask)):
        shift = (mask & -mask).bit_length() - 1
        out[..., channel] = ((pixels & mask) >> shift).astype(np.uint8)
    return out
