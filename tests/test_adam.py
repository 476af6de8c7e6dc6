"""Stage 1's Adam takes torch.optim.Adam's steps."""

import torch

from autosketch.optimize.adam import Adam


def _loss(a: torch.Tensor, b: torch.Tensor, step: int) -> torch.Tensor:
    # A loss whose gradients change sign and scale from step to step.
    return ((a - step * 0.1).pow(2) * torch.arange(1.0, a.numel() + 1).view_as(a)).sum() + (b.sin() * step).sum()


def test_the_trajectory_is_torch_optims_including_a_parameter_left_without_a_gradient():
    torch.manual_seed(0)
    start_a, start_b = torch.randn(5, 2), torch.randn(3)
    ours_a, ours_b = start_a.clone().requires_grad_(True), start_b.clone().requires_grad_(True)
    ref_a, ref_b = start_a.clone().requires_grad_(True), start_b.clone().requires_grad_(True)
    ours = Adam([(ours_a, 0.3), (ours_b, 0.01)])
    reference = torch.optim.Adam([{"params": [ref_a], "lr": 0.3}, {"params": [ref_b], "lr": 0.01}])
    for step in range(40):
        for optimizer, a, b in ((ours, ours_a, ours_b), (reference, ref_a, ref_b)):
            optimizer.zero_grad()
            # Every fifth step b gets no gradient: its moments and step count must stand still.
            loss = _loss(a, b, step) if step % 5 else _loss(a, b.detach(), step)
            loss.backward()
            optimizer.step()
    torch.testing.assert_close(ours_a, ref_a, rtol=1e-5, atol=1e-6)
    torch.testing.assert_close(ours_b, ref_b, rtol=1e-5, atol=1e-6)
    assert not torch.equal(ours_a, start_a) and not torch.equal(ours_b, start_b)


def test_zero_grad_forgets_the_gradients():
    a = torch.ones(3, requires_grad=True)
    optimizer = Adam([(a, 0.1)])
    a.sum().backward()
    optimizer.zero_grad()
    assert a.grad is None
    optimizer.step()  # no gradient: nothing moves
    assert torch.equal(a.detach(), torch.ones(3))
