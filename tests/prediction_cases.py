"""Constructed cases of the prediction-protocol tests: split tables, trajectories, a joint run."""

from __future__ import annotations

import numpy as np
import pandas as pd

from aepromp.prediction.cases import encode_cases
from aepromp.prediction.experiments import evaluate_primitive
from aepromp.spaces import JointSpace, PrompSettings

T, D = 50, 6
SETTINGS = PrompSettings(n_basis=15, width=2e-3, noise=1e-4)


def smooth_trajectory(rng: np.random.Generator) -> np.ndarray:
    """A smooth (T, D) trajectory with a turning point half way (velocity extrapolates badly)."""
    t = np.linspace(0.0, 1.0, T)[:, None]
    return np.sin(np.pi * t * rng.uniform(0.8, 1.2, D) + rng.uniform(0, 1, D))


def split_table(actions: dict[str, tuple[int, int]]) -> tuple[list[str], pd.DataFrame]:
    """Sample ids and a split table with (demos, tests) per action."""
    ids, rows = [], []
    for action, (n_demos, n_test) in actions.items():
        for i in range(n_demos + n_test):
            sample_id = f"S001C001P{i + 1:03d}R001{action}"
            ids.append(sample_id)
            rows.append({"sample_id": sample_id, "action": action,
                         "split": "train" if i < n_demos else "test",
                         "promp_demo": i < n_demos})  # fmt: skip
    return ids, pd.DataFrame(rows)


#: The columns of the rows of one space before their keys (aepromp.prediction.rows.KEY_COLUMNS).
ROW_COLUMNS = (
    "action", "action_name", "sample_id", "observed", "observed_fraction", "estimate",
    "variant", "promp_basis", "n_basis", "width", "metric", "frame", "value", "status",
)  # fmt: skip


def run_protocol(n_samples: int = 3) -> tuple[pd.DataFrame, pd.DataFrame]:
    actions = {"A007": (5, 3), "A058": (4, 2)}
    ids, split = split_table(actions)
    rng = np.random.default_rng(2)
    base = smooth_trajectory(rng)
    trajectories = base + 0.01 * rng.standard_normal((len(ids), T, D))
    cases = encode_cases(JointSpace(), ids, trajectories, split, [0.08, 0.6])
    rows = evaluate_primitive(JointSpace(), cases, SETTINGS, n_samples=n_samples, seed=0,
                          divergence_m=5.0, fps=30.0)  # fmt: skip
    return rows, split
