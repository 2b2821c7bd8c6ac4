"""Choose the learned baselines' hidden size on the validation performers.

On one latent space, the main autoencoder ``--model`` of AE seed ``--seed`` of a finished run
(its ``results/``), it trains LSTM-3LR and the residual GRU (the layers of the config) for
every hidden size of ``--sizes`` exactly as the ``train_baseline`` rule does: on the training
split without ``split.validation_performers``, early stopping on their next-frame MSE
(``baselines.max_epochs``, ``patience``, ``lr``, ``batch_size``), seeded with the AE seed.
It prints, per method and size, the best validation MSE, the epoch it was reached, the epochs
run and the training seconds; ``--curves`` writes the per-epoch histories (the columns of
``baseline_history``) to check that the runs converged::

    bash workflow/scripts/venv-run python benchmarks/baseline_size.py --sizes 64 128 256

The split is recomputed from the run's filter report and trims with the config's ``split``
settings (as the ``split`` rule does), so a run made before the validation column works too.
``--ae`` names another ``model.pt`` (a run of another main setting); its directory under
``results/ae/`` gives the run's parameters.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd
import torch
from snakemake.utils import Paramspace

from aepromp import layout
from aepromp.baseline_training import train_latent_baseline
from aepromp.config import load_config
from aepromp.grid import runs_of, typed_run
from aepromp.models.autoencoders import load_model
from aepromp.split import baseline_tensors, split_aligned_samples
from aepromp.tables import FILTER_REPORT, TRAJECTORIES, TRIMS, read_table


def in_results(results: Path, path: str) -> Path:
    """``path`` (a :mod:`aepromp.layout` path under ``results/``) under ``results``."""
    return results / Path(path).relative_to(layout.RESULTS)


def main_run(config: dict, model: str, seed: int) -> str:
    """The directory part of the main run of ``model`` and ``seed`` (``model~lstm/...``)."""
    runs = runs_of(config["autoencoders"], ["main"], model=model, seed=seed)
    if len(runs) != 1:
        raise SystemExit(f"no main run of {model} with seed {seed} in the config")
    return next(iter(Paramspace(runs).instance_patterns))


def run_of(ae: Path) -> dict:
    """The run parameters of the autoencoder whose ``model.pt`` is ``ae``: the ``name~value``
    parts of its directory."""
    return typed_run(dict(part.split("~", 1) for part in ae.parent.parts if "~" in part))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=Path(layout.RESULTS),
                        help="the results/ of a finished run")  # fmt: skip
    parser.add_argument("--config", default=layout.CONFIG,
                        help="merged over config/config.yaml (split, baselines)")  # fmt: skip
    parser.add_argument("--model", default="lstm", help="main autoencoder of the latent space")
    parser.add_argument("--seed", type=int, default=0, help="AE seed (and baselines' seed)")
    parser.add_argument("--ae", type=Path, help="model.pt of the autoencoder (default: main run)")
    parser.add_argument("--sizes", type=int, nargs="+", default=[64, 128, 256])
    parser.add_argument("--methods", nargs="+", default=["lstm3lr", "gru"])
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--curves", type=Path, help="output: per-epoch histories (.parquet)")
    args = parser.parse_args()

    config = load_config(layout.CONFIG, [args.config], layout.CONFIG_SCHEMA)
    torch.set_num_threads(args.threads)
    results, settings = args.results, config["baselines"]
    ae = args.ae or in_results(results, layout.ae_file(main_run(config, args.model, args.seed),
                                                       layout.MODEL_FILE))  # fmt: skip
    split = split_aligned_samples(
        read_table(in_results(results, layout.data_table("filter_report")), FILTER_REPORT),
        read_table(in_results(results, layout.data_table("trims")), TRIMS), **config["split"],
    )  # fmt: skip
    trajectories = read_table(in_results(results, layout.data_table("trajectories")), TRAJECTORIES)
    fit, validation = baseline_tensors(trajectories, split)
    run, autoencoder = run_of(ae), load_model(ae)
    print(f"{ae}: {len(fit)} training, {len(validation)} validation trajectories;"
          f" max_epochs {settings['max_epochs']}, patience {settings['patience']}")  # fmt: skip
    rows, curves = [], []
    for method in args.methods:
        for hidden in args.sizes:
            sized = {**settings, method: {**settings[method], "hidden": hidden}}
            result = train_latent_baseline(method, autoencoder, fit, validation, sized, run,
                                           args.threads)  # fmt: skip
            history = result.history.assign(hidden=hidden)
            rows.append({"method": method, "layers": settings[method]["layers"],
                         "hidden": hidden, "val_mse": history["val_mse"].min(),
                         "best_epoch": int(history["best_epoch"].iloc[0]),
                         "epochs": len(history), "seconds": round(result.seconds, 1)})  # fmt: skip
            print(", ".join(f"{k} {v:.4g}" if k == "val_mse" else f"{k} {v}"
                            for k, v in rows[-1].items()), flush=True)  # fmt: skip
            curves.append(history)
    print(pd.DataFrame(rows).to_markdown(index=False, floatfmt=".4g"))
    if args.curves:
        pd.concat(curves, ignore_index=True).to_parquet(args.curves)


if __name__ == "__main__":
    main()
