"""The paper's stage-1 visual losses with real weights: CLIP visual cosine and LPIPS.

``L = α·(1 − cos(CLIP(raster), CLIP(guide))) + β·LPIPS(raster, guide)`` (the overlap
term γ lives with the optimizer).

- ``ClipVisualLoss``: a transformers CLIP vision tower (hub id or local folder), frozen;
  the preprocessing (resize, centre crop, mean/std) is done in torch so gradients reach
  the raster.
- ``LPIPSLoss``: LPIPS v0.1 (Zhang et al. 2018) in plain torch, no torchvision and no
  ``lpips`` package. The VGG16 / AlexNet trunks are written out layer by layer with
  torchvision's indices, so their state dicts load as they are.

LPIPS weights file (``LPIPSLoss(weights=PATH)``): one state dict (``torch.save``; or
``.safetensors``) holding

- the trunk under torchvision's names, ``features.<i>.weight`` / ``features.<i>.bias``
  (``torchvision.models.vgg16().state_dict()`` or ``alexnet()``; ``classifier.*`` is
  ignored), and
- the five calibrated 1x1 layers under the ``lpips`` package's names,
  ``lin<k>.model.1.weight`` (k = 0..4; the package's ``weights/v0.1/vgg.pth`` or
  ``alex.pth``).

``convert_lpips_weights(backbone, lin, out)`` builds that file from torchvision's
ImageNet checkpoint (``vgg16-397923af.pth`` / ``alexnet-owt-7be5be79.pth``, from
torchvision's model zoo) and the ``lpips`` package's lin file (``pip download lpips``,
then ``lpips/weights/v0.1/vgg.pth`` inside the wheel). A full ``lpips.LPIPS``
state dict (``net.slice<k>.<i>.*`` keys) is also accepted as it is.

transformers is imported only inside ``ClipVisualLoss``; LPIPS needs only torch.
"""

from __future__ import annotations

import contextlib
import io
import math
import os
import pickle
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

from autosketch.errors import BackendUnavailableError, InputError, ShapeError
from autosketch.hub import hub_errors

CLIP_INSTALL_HINT = "pip install 'autosketch[clip]'"
DEFAULT_CLIP_MODEL = "openai/clip-vit-base-patch32"
# OpenAI CLIP's normalisation (also used by the LAION/open_clip checkpoints on the hub).
CLIP_MEAN = (0.48145466, 0.4578275, 0.40821073)
CLIP_STD = (0.26862954, 0.26130258, 0.27577711)

# LPIPS v0.1's ScalingLayer: inputs in [-1, 1] -> ImageNet-normalised.
LPIPS_SHIFT = (-0.030, -0.088, -0.188)
LPIPS_SCALE = (0.458, 0.448, 0.450)
_LPIPS_EPS = 1e-10

# (kind, args) per torchvision ``features`` index; "conv": (in, out, kernel, stride, padding).
_VGG16_CFG = [64, 64, "M", 128, 128, "M", 256, 256, 256, "M", 512, 512, 512, "M", 512, 512, 512, "M"]
_ALEXNET_LAYERS: list[tuple[str, tuple[int, ...]]] = [
    ("conv", (3, 64, 11, 4, 2)),  # 0
    ("relu", ()),  # 1
    ("pool", (3, 2)),  # 2
    ("conv", (64, 192, 5, 1, 2)),  # 3
    ("relu", ()),  # 4
    ("pool", (3, 2)),  # 5
    ("conv", (192, 384, 3, 1, 1)),  # 6
    ("relu", ()),  # 7
    ("conv", (384, 256, 3, 1, 1)),  # 8
    ("relu", ()),  # 9
    ("conv", (256, 256, 3, 1, 1)),  # 10
    ("relu", ()),  # 11
    ("pool", (3, 2)),  # 12
]
# LPIPS taps the trunk after these many ``features`` layers (relu1_2 ... relu5_3 for VGG).
_TAPS = {"vgg": (4, 9, 16, 23, 30), "alex": (2, 5, 8, 10, 12)}
_CHANNELS = {"vgg": (64, 128, 256, 512, 512), "alex": (64, 192, 384, 256, 256)}
_MIN_SIZE = {"vgg": 16, "alex": 32}


# ---------------------------------------------------------------------- shared helpers


def as_image_batch(image: Any, what: str = "image") -> torch.Tensor:
    """(B, 3, H, W) float tensor from (B, 3, H, W), (3, H, W) or a numpy (H, W, 3) array.

    Tensors keep their autograd history; numpy arrays are copied.
    """
    if isinstance(image, np.ndarray):
        if image.ndim != 3 or image.shape[2] != 3:
            raise ShapeError(f"{what}: a numpy image must be (H, W, 3), got {image.shape}")
        return torch.from_numpy(np.ascontiguousarray(image, dtype=np.float32)).permute(2, 0, 1)[None]
    if not isinstance(image, torch.Tensor):
        raise InputError(f"{what} must be a torch tensor or numpy array, got {type(image).__name__}")
    if image.ndim == 3:
        image = image[None]
    if image.ndim != 4 or image.shape[1] != 3:
        raise ShapeError(f"{what} must be (B, 3, H, W) or (3, H, W), got {tuple(image.shape)}")
    return image if image.is_floating_point() else image.float()


def _default_device(device: str | torch.device | None) -> torch.device:
    if device is not None:
        return torch.device(device)
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


class _GuideCache:
    """Remembers the features of the last guide tensor (guides rarely change in a run)."""

    def __init__(self) -> None:
        self._tensor: torch.Tensor | None = None
        self._version = -1
        self._value: Any = None

    def get(self, guide: torch.Tensor) -> Any:
        if guide is self._tensor and guide._version == self._version and not guide.requires_grad:
            return self._value
        return None

    def put(self, guide: torch.Tensor, value: Any) -> None:
        if guide.requires_grad:
            return
        self._tensor, self._version, self._value = guide, guide._version, value


def _batch_pair(raster: Any, guide: Any) -> tuple[torch.Tensor, torch.Tensor]:
    raster_b = as_image_batch(raster, "raster")
    guide_b = as_image_batch(guide, "guide")
    if guide_b.shape[0] not in (1, raster_b.shape[0]):
        raise ShapeError(f"guide batch must be 1 or match the raster's {raster_b.shape[0]}, got {guide_b.shape[0]}")
    return raster_b, guide_b


# ---------------------------------------------------------------------- CLIP


class ClipVisualLoss(nn.Module):
    """``1 − cos(CLIP(raster), CLIP(guide))`` with a frozen CLIP vision tower.

    Args:
        model: hub id or local folder of a CLIP checkpoint (a full ``CLIPModel`` or a
            ``CLIPVisionModelWithProjection``), e.g. ``openai/clip-vit-base-patch32``.
        device: where the model runs; None means CUDA when available. Inputs are moved
            there (differentiably).
        mean, std: the model's pixel normalisation (OpenAI CLIP's by default).
        local_files_only: True never touches the network; None follows ``HF_HUB_OFFLINE``.

    Raises:
        BackendUnavailableError: transformers is missing, or the weights are neither a
            local folder nor in the hub cache and cannot be downloaded.

    Shape:
        raster, guide: (B, 3, H, W) (or (3, H, W)) in [0, 1]; guide batch 1 or B.
        Output: scalar, the batch mean of 1 − cos, in [0, 2].
    """

    def __init__(
        self,
        model: str | os.PathLike = DEFAULT_CLIP_MODEL,
        device: str | torch.device | None = None,
        *,
        mean: tuple[float, float, float] = CLIP_MEAN,
        std: tuple[float, float, float] = CLIP_STD,
        local_files_only: bool | None = None,
    ) -> None:
        super().__init__()
        self.model_id = str(model)
        vision = _load_clip_vision(self.model_id, local_files_only)
        vision.requires_grad_(False)
        vision.eval()
        self.vision = vision
        self.image_size = int(vision.config.image_size)
        self.register_buffer("mean", torch.tensor(mean, dtype=torch.float32).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("std", torch.tensor(std, dtype=torch.float32).view(1, 3, 1, 1), persistent=False)
        self.device = _default_device(device)
        self.to(self.device)
        self._cache = _GuideCache()

    def preprocess(self, images: torch.Tensor) -> torch.Tensor:
        """CLIP's preprocessing, differentiable: (B, 3, H, W) in [0, 1] -> (B, 3, S, S).

        Shortest side resized to the model's image size S (bicubic, antialiased),
        centre crop S x S, then mean/std normalisation, as ``CLIPImageProcessor`` does.
        """
        images = images.to(self.device, torch.float32)
        h, w = images.shape[-2:]
        size = self.image_size
        scale = size / min(h, w)
        new_h, new_w = max(size, round(h * scale)), max(size, round(w * scale))
        if (new_h, new_w) != (h, w):
            images = F.interpolate(images, size=(new_h, new_w), mode="bicubic", align_corners=False, antialias=True)
        top, left = (new_h - size) // 2, (new_w - size) // 2
        images = images[..., top : top + size, left : left + size]
        return (images - self.mean) / self.std

    def embed(self, images: Any) -> torch.Tensor:
        """CLIP image embeddings: (B, 3, H, W) in [0, 1] -> (B, D)."""
        pixels = self.preprocess(as_image_batch(images)).to(self.vision.dtype)
        return self.vision(pixel_values=pixels).image_embeds.float()

    def forward(self, raster: Any, guide: Any) -> torch.Tensor:
        raster_b, guide_b = _batch_pair(raster, guide)
        guide_embedding = self._cache.get(guide_b) if guide_b is guide else None
        if guide_embedding is None:
            with contextlib.nullcontext() if guide_b.requires_grad else torch.no_grad():
                guide_embedding = self.embed(guide_b)
            if guide_b is guide:
                self._cache.put(guide_b, guide_embedding)
        raster_embedding = self.embed(raster_b)
        cos = F.cosine_similarity(raster_embedding, guide_embedding, dim=-1)
        return (1.0 - cos).mean()


def _load_clip_vision(source: str, local_files_only: bool | None) -> nn.Module:
    try:
        from transformers import AutoConfig, CLIPVisionModelWithProjection
    except ImportError as exc:
        raise BackendUnavailableError(
            f"the CLIP loss needs transformers ({exc.name or exc} is missing): {CLIP_INSTALL_HINT}"
        ) from exc
    path = Path(source).expanduser()
    if not path.is_dir() and (path.exists() or not _looks_like_hub_id(source)):
        raise BackendUnavailableError(
            f"the CLIP model '{source}' is neither a local folder nor a hub id like 'org/name'"
        )
    kwargs: dict[str, Any] = {}
    if local_files_only is not None:
        kwargs["local_files_only"] = bool(local_files_only)
    try:
        try:
            config = AutoConfig.from_pretrained(source, **kwargs)
        except ValueError as exc:  # a config.json transformers does not recognise
            raise BackendUnavailableError(f"'{source}' is not a CLIP checkpoint: {exc}") from exc
        model_type = getattr(config, "model_type", None)
        if model_type == "clip":
            # A full CLIPModel checkpoint: its projection size lives on the outer config.
            vision_config = config.vision_config
            vision_config.projection_dim = config.projection_dim
        elif model_type == "clip_vision_model":
            vision_config = config
        else:
            raise BackendUnavailableError(
                f"'{source}' is a {model_type!r} checkpoint, not CLIP (model_type 'clip' or 'clip_vision_model')"
            )
        with _quiet_transformers():
            model, info = CLIPVisionModelWithProjection.from_pretrained(
                source, config=vision_config, output_loading_info=True, **kwargs
            )
    except hub_errors() as exc:
        raise BackendUnavailableError(_missing_clip_message(source, exc)) from exc
    # A checkpoint without the vision tower would silently give random embeddings.
    problems = list(info.get("missing_keys") or []) + [str(k) for k in info.get("mismatched_keys") or []]
    if problems:
        shown = ", ".join(str(p) for p in problems[:4])
        raise BackendUnavailableError(
            f"the CLIP checkpoint '{source}' lacks or mismatches {len(problems)} vision weights ({shown}); "
            f"it is not a usable CLIP vision model"
        )
    return model


@contextlib.contextmanager
def _quiet_transformers():
    """Silence the unused-text-tower report when loading the vision half of a CLIPModel."""
    from transformers.utils import logging as hf_logging

    previous = hf_logging.get_verbosity()
    hf_logging.set_verbosity_error()
    try:
        yield
    finally:
        hf_logging.set_verbosity(previous)


def _missing_clip_message(source: str, exc: BaseException) -> str:
    reason = f" ({type(exc).__name__}: {str(exc).splitlines()[0][:200]})" if str(exc) else ""
    if Path(source).expanduser().is_dir():
        return f"cannot load a CLIP vision model from the folder {source}{reason}; it needs config.json and weights"
    return (
        f"the CLIP weights '{source}' are not available here (not in the Hugging Face cache and the hub "
        f"could not be reached){reason}; download them while online, e.g. `hf download {source}`, "
        f"or pass a local folder with the weights instead"
    )


def _looks_like_hub_id(source: str) -> bool:
    return re.match(r"^[A-Za-z0-9][\w.\-]*(/[\w.\-]+)?$", source) is not None


# ---------------------------------------------------------------------- LPIPS


class _NetLinLayer(nn.Module):
    """The ``lpips`` package's 1x1 layer; ``model.1.weight`` is its state-dict key."""

    def __init__(self, channels: int) -> None:
        super().__init__()
        self.model = nn.Sequential(nn.Dropout(), nn.Conv2d(channels, 1, 1, stride=1, padding=0, bias=False))

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return self.model(x)


def lpips_trunk(net: str) -> nn.Sequential:
    """torchvision's ``vgg16().features`` or ``alexnet().features``, same indices, no weights."""
    if net == "vgg":
        layers: list[nn.Module] = []
        channels = 3
        for v in _VGG16_CFG:
            if v == "M":
                layers.append(nn.MaxPool2d(kernel_size=2, stride=2))
            else:
                layers += [nn.Conv2d(channels, int(v), kernel_size=3, padding=1), nn.ReLU(inplace=False)]
                channels = int(v)
        return nn.Sequential(*layers)
    if net == "alex":
        layers = []
        for kind, args in _ALEXNET_LAYERS:
            if kind == "conv":
                cin, cout, k, s, p = args
                layers.append(nn.Conv2d(cin, cout, kernel_size=k, stride=s, padding=p))
            elif kind == "relu":
                layers.append(nn.ReLU(inplace=False))
            else:
                layers.append(nn.MaxPool2d(kernel_size=args[0], stride=args[1]))
        return nn.Sequential(*layers)
    raise InputError(f"net must be 'vgg' or 'alex', got {net!r}")


class LPIPSLoss(nn.Module):
    """LPIPS v0.1 distance, in plain torch, with weights from a local file.

    Args:
        weights: the state-dict file described in this module's docstring.
        net: ``"vgg"`` (DiffSketcher's choice) or ``"alex"``.
        device: where it runs; None means CUDA when available.

    Raises:
        BackendUnavailableError: the weights file is missing (says how to build one).
        InputError: the file is not a state dict of the expected keys and shapes.

    Shape:
        raster, guide: (B, 3, H, W) (or (3, H, W)) in [0, 1]; guide batch 1 or B;
        at least 16 px (VGG) or 32 px (AlexNet) on each side.
        Output: scalar, the batch mean of the LPIPS distance (0 for identical images).
    """

    def __init__(self, weights: str | os.PathLike, net: str = "vgg", device: str | torch.device | None = None) -> None:
        super().__init__()
        if net not in _TAPS:
            raise InputError(f"net must be 'vgg' or 'alex', got {net!r}")
        self.net = net
        self.weights_path = Path(weights)
        self.features = lpips_trunk(net)
        for k, channels in enumerate(_CHANNELS[net]):
            self.add_module(f"lin{k}", _NetLinLayer(channels))
        self.register_buffer("shift", torch.tensor(LPIPS_SHIFT).view(1, 3, 1, 1), persistent=False)
        self.register_buffer("scale", torch.tensor(LPIPS_SCALE).view(1, 3, 1, 1), persistent=False)
        state = _normalise_lpips_keys(load_state_dict_file(self.weights_path, what="LPIPS weights"))
        _check_state(self, state, self.weights_path)
        self.load_state_dict(state, strict=True)
        self.requires_grad_(False)
        self.eval()
        self.device = _default_device(device)
        self.to(self.device)
        self._cache = _GuideCache()

    @property
    def lins(self) -> list[nn.Module]:
        return [getattr(self, f"lin{k}") for k in range(len(_TAPS[self.net]))]

    def layer_features(self, images: torch.Tensor) -> list[torch.Tensor]:
        """Unit-normalised trunk activations at the five taps: (B, 3, H, W) in [0, 1] -> list of (B, C, h, w)."""
        x = (images.to(self.device, torch.float32) * 2.0 - 1.0 - self.shift) / self.scale
        taps = _TAPS[self.net]
        out: list[torch.Tensor] = []
        for index, layer in enumerate(self.features):
            if index >= taps[-1]:
                break
            x = layer(x)
            if index + 1 in taps:
                out.append(_unit_normalise(x))
        return out

    def distance(self, raster: Any, guide: Any) -> torch.Tensor:
        """Per-image LPIPS distances: (B,)."""
        raster_b, guide_b = _batch_pair(raster, guide)
        minimum = _MIN_SIZE[self.net]
        for name, t in (("raster", raster_b), ("guide", guide_b)):
            if min(t.shape[-2:]) < minimum:
                raise ShapeError(
                    f"{name} must be at least {minimum} px on each side for LPIPS-{self.net}, got {tuple(t.shape)}"
                )
        guide_feats = self._cache.get(guide_b) if guide_b is guide else None
        if guide_feats is None:
            with contextlib.nullcontext() if guide_b.requires_grad else torch.no_grad():
                guide_feats = self.layer_features(guide_b)
            if guide_b is guide:
                self._cache.put(guide_b, guide_feats)
        raster_feats = self.layer_features(raster_b)
        total = raster_b.new_zeros(raster_b.shape[0], device=self.device)
        for lin, fr, fg in zip(self.lins, raster_feats, guide_feats, strict=True):
            total = total + lin((fr - fg) ** 2).mean(dim=(1, 2, 3))
        return total

    def forward(self, raster: Any, guide: Any) -> torch.Tensor:
        return self.distance(raster, guide).mean()


def _unit_normalise(x: torch.Tensor) -> torch.Tensor:
    """lpips' ``normalize_tensor`` with the epsilon also inside the sqrt (no NaN gradient at 0)."""
    return x / (torch.sqrt((x * x).sum(dim=1, keepdim=True) + _LPIPS_EPS**2) + _LPIPS_EPS)


def load_state_dict_file(path: str | os.PathLike, what: str = "weights") -> dict[str, torch.Tensor]:
    """A state dict from a ``torch.save`` file (loaded with ``weights_only=True``) or ``.safetensors``."""
    path = Path(path)
    if not path.is_file():
        raise BackendUnavailableError(_missing_lpips_message(path, what))
    if path.suffix == ".safetensors":
        try:
            from safetensors.torch import load_file
        except ImportError as exc:
            raise BackendUnavailableError(
                f"{path} is a .safetensors file: pip install safetensors, or save the weights with torch.save"
            ) from exc
        try:
            return dict(load_file(str(path)))
        except (OSError, ValueError, RuntimeError) as exc:
            raise InputError(f"{what} file {path} is not a readable safetensors file: {exc}") from exc
    try:
        state = torch.load(path, map_location="cpu", weights_only=True)
    except (OSError, RuntimeError, ValueError, EOFError, pickle.UnpicklingError) as exc:
        first_line = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise InputError(f"{what} file {path} is not a readable torch state dict ({first_line})") from exc
    if isinstance(state, Mapping) and "state_dict" in state and isinstance(state["state_dict"], Mapping):
        state = state["state_dict"]
    if not isinstance(state, Mapping) or not all(isinstance(v, torch.Tensor) for v in state.values()):
        raise InputError(f"{what} file {path} does not hold a state dict (a mapping of names to tensors)")
    return dict(state)


def _missing_lpips_message(path: Path, what: str) -> str:
    return (
        f"{what} file {path} does not exist. LPIPS needs one local state dict with the trunk "
        f"(torchvision's vgg16 / alexnet ImageNet weights, features.* keys) and the calibrated lin "
        f"layers (lin0..lin4 from the lpips package's weights/v0.1/vgg.pth or alex.pth, "
        f"`pip download lpips`); build it with autosketch.optimize.perceptual.convert_lpips_weights("
        f"backbone, lin, out), or use the weight-free pixel losses instead"
    )


_SLICE_KEY = re.compile(r"^net\.slice\d+\.(\d+)\.(weight|bias)$")
_LINS_KEY = re.compile(r"^lins\.(\d+)\.model\.(\d+)\.weight$")
_LIN_KEY = re.compile(r"^lin(\d+)\.model\.(\d+)\.weight$")
_FEATURE_KEY = re.compile(r"^(?:features\.)?(\d+)\.(weight|bias)$")


def _normalise_lpips_keys(state: Mapping[str, torch.Tensor]) -> dict[str, torch.Tensor]:
    """Map torchvision / lpips-package key spellings onto ours; drop what LPIPS doesn't use."""
    out: dict[str, torch.Tensor] = {}
    for key, value in state.items():
        key = key.removeprefix("module.")
        if m := _SLICE_KEY.match(key):  # lpips.LPIPS: net.slice1.0.weight
            out[f"features.{m[1]}.{m[2]}"] = value
        elif m := (_LIN_KEY.match(key) or _LINS_KEY.match(key)):  # lin0.model.1.weight / lins.0.model.1.weight
            # use_dropout=False saves the conv as model.0; ours always has the dropout first.
            out[f"lin{m[1]}.model.1.weight"] = value
        elif m := _FEATURE_KEY.match(key):  # torchvision: features.0.weight (or a bare features dict)
            out[f"features.{m[1]}.{m[2]}"] = value
        # scaling_layer.*, classifier.* and anything else: not part of the metric's weights
    return out


def _check_state(module: nn.Module, state: Mapping[str, torch.Tensor], path: Path) -> None:
    expected = module.state_dict()
    for key, tensor in expected.items():
        if key in state and tuple(state[key].shape) != tuple(tensor.shape):
            raise InputError(
                f"LPIPS weights file {path}: {key} has shape {tuple(state[key].shape)}, expected {tuple(tensor.shape)} "
                f"(are they for the other trunk? net='vgg' or 'alex')"
            )
    missing = sorted(set(expected) - set(state))
    if missing:
        shown = ", ".join(missing[:6]) + (" ..." if len(missing) > 6 else "")
        raise InputError(
            f"LPIPS weights file {path} lacks {len(missing)} tensors ({shown}); it needs torchvision-style "
            f"features.* and lpips-style lin0..lin4 keys (see convert_lpips_weights)"
        )


def lpips_state_dict_keys(net: str = "vgg") -> dict[str, tuple[int, ...]]:
    """The keys and shapes a weights file for ``net`` must hold."""
    trunk = lpips_trunk(net)
    keys = {f"features.{k}": tuple(v.shape) for k, v in trunk.state_dict().items()}
    for k, channels in enumerate(_CHANNELS[net]):
        keys[f"lin{k}.model.1.weight"] = (1, channels, 1, 1)
    return keys


def convert_lpips_weights(
    backbone_state_dict_path: str | os.PathLike,
    lin_state_dict_path: str | os.PathLike,
    out: str | os.PathLike,
    net: str = "vgg",
) -> Path:
    """Merge a torchvision trunk checkpoint and the lpips package's lin weights into one file.

    Args:
        backbone_state_dict_path: torchvision's ``vgg16`` (or ``alexnet``) ImageNet state
            dict, e.g. ``vgg16-397923af.pth``; ``features.*`` keys are used.
        lin_state_dict_path: the lpips package's ``weights/v0.1/vgg.pth`` (or ``alex.pth``).
        out: where to write the merged state dict (``torch.save`` format, written
            atomically).
        net: ``"vgg"`` or ``"alex"``.

    Returns:
        The path written.
    """
    from autosketch.fileio import OutputWriter

    expected = lpips_state_dict_keys(net)
    backbone = _normalise_lpips_keys(load_state_dict_file(backbone_state_dict_path, what="LPIPS trunk"))
    lins = _normalise_lpips_keys(load_state_dict_file(lin_state_dict_path, what="LPIPS lin"))
    merged: dict[str, torch.Tensor] = {}
    for key, shape in expected.items():
        source = backbone if key.startswith("features.") else lins
        origin = backbone_state_dict_path if key.startswith("features.") else lin_state_dict_path
        if key not in source:
            raise InputError(f"{origin} has no tensor {key} (needed for LPIPS-{net})")
        if tuple(source[key].shape) != shape:
            raise InputError(f"{origin}: {key} has shape {tuple(source[key].shape)}, expected {shape}")
        merged[key] = source[key].detach().to(torch.float32).contiguous()
    buffer = io.BytesIO()
    torch.save(merged, buffer)
    OutputWriter([backbone_state_dict_path, lin_state_dict_path]).write(out, buffer.getvalue())
    return Path(out)


# ---------------------------------------------------------------------- combination


class PerceptualLoss(nn.Module):
    """``α·clip(raster, guide) + β·lpips(raster, guide)``; either term may be absent.

    ``last_parts`` holds the unweighted terms of the latest call (floats).
    """

    def __init__(
        self, alpha: float, beta: float, clip: nn.Module | None = None, lpips: nn.Module | None = None
    ) -> None:
        super().__init__()
        for name, value in (("alpha", alpha), ("beta", beta)):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise InputError(f"{name} must be a finite number >= 0, got {value!r}")
        if clip is None and lpips is None:
            raise InputError("make_perceptual_loss needs a clip loss, an lpips loss, or both")
        if clip is None and alpha > 0:
            raise InputError("a positive alpha needs a clip loss (ClipVisualLoss)")
        if lpips is None and beta > 0:
            raise InputError("a positive beta needs an lpips loss (LPIPSLoss)")
        self.alpha, self.beta = float(alpha), float(beta)
        self.clip, self.lpips = clip, lpips
        self.last_parts: dict[str, float] = {}

    def forward(self, raster: Any, guide: Any) -> torch.Tensor:
        """Scalar loss; raster, guide: (B, 3, H, W) or (3, H, W) in [0, 1]."""
        total: torch.Tensor | None = None
        parts: dict[str, float] = {}
        for name, weight, loss in (("clip", self.alpha, self.clip), ("lpips", self.beta, self.lpips)):
            if loss is None or weight == 0:
                continue
            value = loss(raster, guide)
            parts[name] = float(value.detach())
            total = weight * value if total is None else total + weight * value.to(total.device)
        self.last_parts = parts
        if total is None:  # both weights zero
            total = as_image_batch(raster, "raster").sum() * 0.0
        return total

    def bind(self, guide: Any) -> Callable[[torch.Tensor, torch.Tensor], tuple[torch.Tensor, dict[str, float]]]:
        """A stage-1 ``loss_fn(image, points) -> (loss, parts)`` against a fixed guide.

        ``guide``: (H, W, 3) numpy or a (3, H, W) / (1, 3, H, W) tensor in [0, 1].
        """
        guide_tensor = as_image_batch(guide, "guide").detach()

        def loss_fn(image: torch.Tensor, points: torch.Tensor) -> tuple[torch.Tensor, dict[str, float]]:
            loss = self(image, guide_tensor)
            return loss, dict(self.last_parts)

        return loss_fn


def make_perceptual_loss(
    alpha: float, beta: float, clip: nn.Module | None = None, lpips: nn.Module | None = None
) -> PerceptualLoss:
    """The paper's α·(1 − cos CLIP) + β·LPIPS from already-built loss modules."""
    return PerceptualLoss(alpha, beta, clip=clip, lpips=lpips)
