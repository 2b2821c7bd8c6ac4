"""The shipped realism settings, synthetic samples and frames tables of the realism tests."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import yaml

from aepromp import synthetic
from aepromp.frames import frames_table
from aepromp.ntu import SampleName

CONFIG = yaml.safe_load((Path(__file__).parents[1] / "config" / "config.yaml").read_text())
REFERENCE = CONFIG["realism"]["reference"]
SYNTHETIC = CONFIG["synthetic"]


def default_samples(per_action: int) -> list[SampleName]:
    """``per_action`` sample names per action of the default synthetic set, each with another
    performer and spread over the cameras and replications."""
    names = []
    for k in range(per_action):
        for j, action in enumerate(CONFIG["data"]["actions"]):
            performer = 1 + (3 * k + 8 * j) % SYNTHETIC["n_performers"]
            camera = SYNTHETIC["cameras"][(k + j) % len(SYNTHETIC["cameras"])]
            replication = 1 + k % SYNTHETIC["n_replications"]
            setup = synthetic.setup_of(performer)
            names.append(SampleName(setup, camera, performer, replication, int(action[1:])))
    return names


def generated(name: SampleName):
    """The main body and the manifest row of a fault-free sample of the default set."""
    skeleton_file, row = synthetic.generate_sample(name, seed=SYNTHETIC["seed"], fault_rate=0.0)
    return skeleton_file.bodies[0], row


def realism_inputs() -> tuple[pd.DataFrame, pd.DataFrame, dict[str, bool]]:
    """A frames table of 10 main bodies (at least one sitting) and their samples table."""
    names = default_samples(2) + [
        SampleName(synthetic.setup_of(p), 2, p, 1, 23) for p in range(1, 41)
    ]
    parts, samples, sitting = [], [], {}
    for name in names:
        body, row = generated(name)
        if len(parts) >= 8 and not row["sitting"]:
            continue
        parts.append(frames_table(str(name), [body]))
        samples.append({"sample_id": str(name), "action": name.action_id, "source": "synthetic"})
        sitting[str(name)] = row["sitting"]
        if len(parts) == 10:
            break
    assert any(sitting.values())
    kept = pd.concat(parts, ignore_index=True).sample(frac=1.0, random_state=0)
    return kept, pd.DataFrame(samples), sitting
