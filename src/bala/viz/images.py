"""sensor_msgs/Image fields <-> numpy BGR arrays, without cv_bridge (no ROS import here)."""
import numpy as np

_CHANNELS = {"rgb8": 3, "bgr8": 3, "rgba8": 4, "bgra8": 4, "mono8": 1, "8UC1": 1, "8UC3": 3}


class BadImage(ValueError):
    """An image message that cannot be read (unknown encoding, sizes that do not match the data)."""


def to_bgr(encoding, height, width, step, data):
    """The image as a contiguous HxWx3 uint8 BGR array (a copy)."""
    channels = _CHANNELS.get(encoding)
    if channels is None:
        raise BadImage("unsupported encoding '%s' (supported: %s)" % (encoding, ", ".join(sorted(_CHANNELS))))
    if height <= 0 or width <= 0:
        raise BadImage("empty image (%dx%d)" % (width, height))
    if step < width * channels:
        raise BadImage("step %d is shorter than a row of %d x %d bytes" % (step, width, channels))
    if len(data) < step * height:
        raise BadImage("%d bytes of data for %d rows of %d bytes" % (len(data), height, step))
    rows = np.frombuffer(bytes(data[:step * height]), dtype=np.uint8).reshape(height, step)
    pixels = rows[:, :width * channels].reshape(height, width, channels)
    if channels == 1:
        return np.repeat(pixels, 3, axis=2)
    if encoding in ("rgb8", "rgba8"):
        return np.ascontiguousarray(pixels[:, :, 2::-1])
    return np.ascontiguousarray(pixels[:, :, :3])


def bgr_fields(image):
    """(height, width, step, data) of a bgr8 sensor_msgs/Image for an HxWx3 uint8 array."""
    image = np.ascontiguousarray(image, dtype=np.uint8)
    if image.ndim != 3 or image.shape[2] != 3:
        raise BadImage("expected an HxWx3 image, got shape %s" % (image.shape,))
    height, width = image.shape[:2]
    return height, width, width * 3, image.tobytes()
