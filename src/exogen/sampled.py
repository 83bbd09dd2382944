"""Sampled-data simulation: the plant by RK4 at h, the generated embedded controller at controller.rate_hz.

(Being rewritten for every model: see issue 14.)
"""


class Controller:
    """The generated embedded controller of a model (NAME_controller.c)."""

    def __init__(self, *args, **kwargs):
        raise NotImplementedError("the per-model embedded controller is being integrated")


def sampler(scenario):
    raise NotImplementedError("controller.rate_hz: the per-model embedded controller is being integrated")
