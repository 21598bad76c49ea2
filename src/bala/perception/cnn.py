"""The CNN of the paper's visual pathway: 227x227x3 RGB frame -> 4096-d "noun vector".

Layout (variant "bala", the paper's Fig. 2): five convolutions 11x11x128 stride 4, 5x5x256,
3x3x256, 3x3x256, 3x3x256, each followed by ReLU; 3x3 max pooling (stride 2) after conv1, conv2
and conv5, as in AlexNet. The last map, 256x6x6, is max-pooled once more (3x3, stride 1) to
256x4x4 and flattened: the 4096-d noun vector. There is no fully connected layer at inference.

Variant "alexnet" has torchvision's channel layout (64/192/384/256/256, conv1 padding 2) and the
same module names (`features.0`, `features.3`, ...), so a torchvision AlexNet checkpoint's
convolutional weights load into it unchanged (bala.perception.importers); it also gives 4096-d.

Input normalisation (both variants, the torchvision/ImageNet convention, so imported weights see
what they were trained on): x = (rgb / 255 - mean) / std per channel, with
mean = (0.485, 0.456, 0.406) and std = (0.229, 0.224, 0.225), RGB order, NCHW.

Pretraining adds batch normalisation after each convolution and a temporary classifier head;
`fold_batch_norm` folds the BN statistics into the convolution weights and the head is dropped,
so the shipped network is exactly the layout above.
"""
import copy
import warnings

import numpy as np
import torch
import torch.nn as nn

INPUT_SIZE = 227
OUTPUT_DIM = 4096
MEAN = (0.485, 0.456, 0.406)
STD = (0.229, 0.224, 0.225)
VARIANTS = {
    # name: (channels of conv1..conv5, conv1 padding)
    "bala": ((128, 256, 256, 256, 256), 0),
    "alexnet": ((64, 192, 384, 256, 256), 2),
}
# Indices of the convolutions inside `features` (torchvision AlexNet's numbering).
CONV_INDICES = (0, 3, 6, 8, 10)
KERNELS = (11, 5, 3, 3, 3)
STRIDES = (4, 1, 1, 1, 1)


def _layers(variant, batch_norm):
    if variant not in VARIANTS:
        raise ValueError("unknown CNN variant %r (known: %s)" % (variant, ", ".join(sorted(VARIANTS))))
    channels, pad1 = VARIANTS[variant]
    paddings = (pad1, 2, 1, 1, 1)
    layers = []
    inputs = 3
    for number, (out, kernel, stride, padding) in enumerate(zip(channels, KERNELS, STRIDES, paddings)):
        layers.append(nn.Conv2d(inputs, out, kernel, stride, padding))
        if batch_norm:
            layers.append(nn.BatchNorm2d(out))
        layers.append(nn.ReLU(inplace=True))
        if number in (0, 1, 4):
            layers.append(nn.MaxPool2d(3, 2))
        inputs = out
    return layers


class NounCNN(nn.Module):
    """The inference network: features (torchvision numbering) + the 6x6 -> 4x4 max pool."""

    def __init__(self, variant="bala"):
        super().__init__()
        self.variant = variant
        self.features = nn.Sequential(*_layers(variant, batch_norm=False))
        self.reduce = nn.MaxPool2d(3, 1)

    def forward(self, x):
        return torch.flatten(self.reduce(self.features(x)), 1)

    def expected_shapes(self):
        return {name: tuple(t.shape) for name, t in self.state_dict().items()}


class NounCNNTrainer(nn.Module):
    """Pretraining network: the CNN with BN after each convolution, plus a temporary head."""

    def __init__(self, classes, variant="bala", dropout=0.5):
        super().__init__()
        self.variant = variant
        self.features = nn.Sequential(*_layers(variant, batch_norm=True))
        self.reduce = nn.MaxPool2d(3, 1)
        self.head = nn.Sequential(nn.Dropout(dropout), nn.Linear(OUTPUT_DIM, classes))
        for module in self.modules():
            if isinstance(module, nn.Conv2d):
                nn.init.kaiming_normal_(module.weight, mode="fan_out", nonlinearity="relu")
                nn.init.zeros_(module.bias)

    def embed(self, x):
        return torch.flatten(self.reduce(self.features(x)), 1)

    def forward(self, x):
        return self.head(self.embed(x))


def fold_batch_norm(trainer):
    """Returns the NounCNN equivalent (in eval mode) to `trainer` without BN and head."""
    cnn = NounCNN(trainer.variant)
    convs = [m for m in trainer.features if isinstance(m, nn.Conv2d)]
    norms = [m for m in trainer.features if isinstance(m, nn.BatchNorm2d)]
    with torch.no_grad():
        for index, conv, norm in zip(CONV_INDICES, convs, norms):
            scale = norm.weight / torch.sqrt(norm.running_var + norm.eps)
            target = cnn.features[index]
            target.weight.copy_(conv.weight * scale[:, None, None, None])
            target.bias.copy_((conv.bias - norm.running_mean) * scale + norm.bias)
    return cnn.eval()


def conv_flops(variant="bala", size=INPUT_SIZE):
    """Floating-point operations (2 per multiply-add) of the convolutions for one frame."""
    cnn = NounCNN(variant)
    flops = 0
    x = torch.zeros(1, 3, size, size)
    with torch.no_grad():
        for layer in cnn.features:
            y = layer(x)
            if isinstance(layer, nn.Conv2d):
                k = layer.kernel_size[0] * layer.kernel_size[1] * layer.in_channels
                flops += 2 * k * y.numel()
            x = y
    return flops


# RGB -> YIQ: Y is brightness, (I, Q) the chroma plane, so a rotation of (I, Q) turns the hue.
_RGB_TO_YIQ = np.array([[0.299, 0.587, 0.114], [0.596, -0.274, -0.322], [0.211, -0.523, 0.312]])
_YIQ_TO_RGB = np.linalg.inv(_RGB_TO_YIQ)


def colour_jitter_matrices(rng, count, strength):
    """`count` random 3x3 RGB -> RGB colour transforms (float32 [count, 3, 3]) for training.

    Each turns the hue by up to +-180 deg x strength, scales the saturation by 1 +- 0.5 x strength
    and the brightness by 1 +- 0.3 x strength, and with probability 0.2 x strength drops the
    colour altogether. Hue, saturation and brightness are linear in RGB through YIQ, so one
    matrix per image does all three. Why: a person's shirt and trousers take any hue per clip
    (config/variations.yaml), and with a few clips per scene a CNN can tell scenes apart by who
    performs them rather than by what is done."""
    strength = float(strength)
    angle = rng.uniform(-np.pi, np.pi, count) * strength
    saturation = rng.uniform(1 - 0.5 * strength, 1 + 0.5 * strength, count)
    saturation[rng.random(count) < 0.2 * strength] = 0.0
    brightness = rng.uniform(1 - 0.3 * strength, 1 + 0.3 * strength, count)
    matrices = np.zeros((count, 3, 3))
    for i in range(count):
        c, s = np.cos(angle[i]) * saturation[i], np.sin(angle[i]) * saturation[i]
        chroma = np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
        matrices[i] = brightness[i] * (_YIQ_TO_RGB @ chroma @ _RGB_TO_YIQ)
    return matrices.astype(np.float32)


def normalise_jittered(frames, matrices):
    """uint8 [N, H, W, 3] RGB and [N, 3, 3] colour transforms -> normalised float32 [N, 3, H, W]
    (channels_last), as normalise() of the transformed frames, clipped to the displayable range."""
    x = torch.from_numpy(np.ascontiguousarray(frames)).float().div_(255.0)  # [N, H, W, 3]
    x = torch.einsum("nhwc,ndc->nhwd", x, torch.from_numpy(matrices)).clamp_(0.0, 1.0)
    mean = torch.tensor(MEAN).view(1, 1, 1, 3)
    std = torch.tensor(STD).view(1, 1, 1, 3)
    return ((x - mean) / std).permute(0, 3, 1, 2)


def normalise(frames, device=torch.device("cpu")):
    """uint8 [N, H, W, 3] RGB (numpy or tensor) -> float32 [N, 3, H, W], channels_last in memory.

    The permute is a view: the NHWC bytes become an NCHW tensor with channels_last strides, which
    is the layout the fast CPU kernels want, so no copy other than the float conversion happens."""
    if isinstance(frames, np.ndarray):
        frames = np.ascontiguousarray(frames)
        with warnings.catch_warnings():
            # A ROS message buffer is read-only; this tensor is only read (.float() below copies).
            warnings.filterwarnings("ignore", message="The given NumPy array is not writable")
            frames = torch.from_numpy(frames)
    x = frames.to(device).permute(0, 3, 1, 2).float()
    scale = torch.tensor([1.0 / (255.0 * s) for s in STD], device=device).view(1, 3, 1, 1)
    shift = torch.tensor([m / s for m, s in zip(MEAN, STD)], device=device).view(1, 3, 1, 1)
    return x.mul_(scale).sub_(shift)


def fold_input_normalisation(cnn):
    """Folds the input normalisation into conv1 in place, so that the network takes rgb values
    0..255 directly (one pass less over every frame). Exact only without padding in conv1 (the
    paper layout): padded zeros would mean black instead of the mean colour. Returns whether it folded."""
    conv1 = cnn.features[0]
    if tuple(conv1.padding) != (0, 0):
        return False
    with torch.no_grad():
        mean = torch.tensor(MEAN).view(1, 3, 1, 1)
        std = torch.tensor(STD).view(1, 3, 1, 1)
        conv1.bias -= (conv1.weight * (mean / std)).sum((1, 2, 3))
        conv1.weight /= 255.0 * std
    return True


class NounEncoder:
    """Runs a NounCNN for inference: frames -> noun vectors, on the chosen device and CPU backend.

    CPU backends: "mkldnn" (oneDNN blocked layout, the fastest here: the weights are reordered once
    at construction), "channels_last" (NHWC tensors), "plain" (NCHW). On CUDA the network runs as is.
    All give the same vectors up to float rounding. For the paper layout the input normalisation
    is folded into conv1's weights (fold_input_normalisation): frames go in as plain 0..255 floats."""

    BACKENDS = ("mkldnn", "channels_last", "plain")

    def __init__(self, cnn, device=torch.device("cpu"), backend="mkldnn"):
        if backend not in self.BACKENDS:
            raise ValueError("unknown CNN backend %r (%s)" % (backend, ", ".join(self.BACKENDS)))
        if backend == "mkldnn" and not torch.backends.mkldnn.is_available():
            backend = "channels_last"
        self.device = device
        self.backend = backend if device.type == "cpu" else "cuda"
        net = copy.deepcopy(cnn).eval()
        self.folded = fold_input_normalisation(net)
        net = net.to(device)
        if self.backend == "mkldnn":
            from torch.utils import mkldnn as mkldnn_utils
            net = mkldnn_utils.to_mkldnn(net)
        elif self.backend in ("channels_last", "cuda"):
            net = net.to(memory_format=torch.channels_last)
        self.net = net

    def prepare(self, frames):
        """uint8 [N, H, W, 3] RGB -> the network's input tensor for this backend."""
        if not self.folded:
            x = normalise(frames, self.device)
        else:
            if isinstance(frames, np.ndarray):
                with warnings.catch_warnings():  # see normalise()
                    warnings.filterwarnings("ignore", message="The given NumPy array is not writable")
                    frames = torch.from_numpy(np.ascontiguousarray(frames))
            x = frames.to(self.device).permute(0, 3, 1, 2)
            if self.backend in ("mkldnn", "plain"):
                x = x.contiguous()  # NCHW, transposed as bytes: cheaper than as floats
            x = x.float()
        if self.backend == "mkldnn":
            return x.contiguous().to_mkldnn()
        if self.backend == "plain":
            return x.contiguous()
        return x.contiguous(memory_format=torch.channels_last)

    @torch.no_grad()
    def forward(self, x):
        """The network on a prepared input -> float32 [N, 4096] (on the device)."""
        y = self.net.reduce(self.net.features(x))
        if self.backend == "mkldnn":
            y = y.to_dense()
        return torch.flatten(y, 1)

    @torch.no_grad()
    def encode(self, frames):
        """uint8 [N, H, W, 3] RGB -> float32 [N, 4096] on the CPU."""
        return self.forward(self.prepare(frames)).float().cpu()
