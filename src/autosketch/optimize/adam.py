"""Adam (Kingma & Ba 2015) for stage 1's few parameter tensors, without ``torch.optim``.

``torch.optim``'s first optimiser imports ``torch._dynamo``: 1.1 s on a 2-core CPU, more
than the whole ``fast`` preset's stage 1 once warm (0.5 s). Stage 1 needs plain Adam on
three tensors and nothing else ``torch.optim`` offers, so this is that update, step for
step the one ``torch.optim.Adam`` takes with its defaults (no weight decay, no amsgrad);
``tests/test_adam.py`` holds the two to the same trajectory.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import torch

# Adam's defaults (the paper's and torch.optim.Adam's): moment decay rates and the
# denominator's guard against division by zero.
BETAS = (0.9, 0.999)
EPS = 1e-8


@dataclass
class _Slot:
    """One parameter, its step size, its running first and second moments and how many
    updates it has had."""

    param: torch.Tensor
    lr: float
    steps: int = 0
    mean: torch.Tensor = field(init=False)
    square: torch.Tensor = field(init=False)

    def __post_init__(self) -> None:
        self.mean = torch.zeros_like(self.param, memory_format=torch.preserve_format)
        self.square = torch.zeros_like(self.param, memory_format=torch.preserve_format)


class Adam:
    """Adam over ``(parameter, learning rate)`` pairs; a parameter without a gradient
    is left alone (its moments do not decay), as in ``torch.optim``."""

    def __init__(self, groups: list[tuple[torch.Tensor, float]]) -> None:
        self.slots = [_Slot(param, lr) for param, lr in groups]

    def zero_grad(self) -> None:
        """Forget every parameter's gradient (set it to None)."""
        for slot in self.slots:
            slot.param.grad = None

    @torch.no_grad()
    def step(self) -> None:
        """One update of every parameter that has a gradient."""
        beta1, beta2 = BETAS
        for slot in self.slots:
            grad = slot.param.grad
            if grad is None:
                continue
            slot.steps += 1
            correction1 = 1.0 - beta1**slot.steps
            root_correction2 = (1.0 - beta2**slot.steps) ** 0.5
            slot.mean.lerp_(grad, 1.0 - beta1)
            slot.square.mul_(beta2).addcmul_(grad, grad, value=1.0 - beta2)
            denominator = (slot.square.sqrt() / root_correction2).add_(EPS)
            slot.param.addcdiv_(slot.mean, denominator, value=-slot.lr / correction1)
