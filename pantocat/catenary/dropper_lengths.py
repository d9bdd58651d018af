"""Droppers of positive length, before the line is built and after form-finding: a dropper the
design leaves with no length (an encumbrance smaller than the messenger's sag) is a bad line file,
refused with its file and key, not an Exudyn error about a negative reference length."""
from __future__ import annotations

import numpy as np

from ..config.catenary import CatenaryModel
from ..errors import ConfigError, Problem


def refuse_non_positive(model: CatenaryModel, dropper_x, lengths, when: str) -> None:
    """ConfigError naming ``encumbrance`` if a dropper length (m) is not positive."""
    lengths = np.asarray(lengths, dtype=float)
    if not len(lengths) or np.all(lengths > 0.0):
        return
    i = int(np.argmin(lengths))
    raise ConfigError([Problem(model.file, "encumbrance",
                               f"{when}, the dropper at x = {float(dropper_x[i]):.2f} m would be {lengths[i]:.3f} m long "
                               f"({int(np.sum(lengths <= 0))} droppers not positive): the messenger wire sags more than "
                               f"the encumbrance ({model.encumbrance:g} m) leaves. Give a larger encumbrance, a higher "
                               "messenger tension or less pre-sag")])
