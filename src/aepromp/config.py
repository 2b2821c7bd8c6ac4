"""Validation of the pipeline configuration against ``workflow/schemas/config.schema.yaml``.

Errors name the config key (dotted path) and what is allowed, e.g.
``config key 'split.n_promp_demos': -1 is too small; expected an integer >= 2``.
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import jsonschema
import yaml


class ConfigError(ValueError):
    """The configuration is invalid; the message names the key and what is expected."""


def load_config(
    base: str | Path, overrides: Sequence[str | Path], schema: str | Path
) -> dict[str, Any]:
    """The config as the Snakefile sees it: ``base`` (its ``configfile``) with every file
    of ``overrides`` merged over it in order (as ``snakemake --configfile`` merges them),
    validated against the schema file ``schema`` (:func:`validate_config`)."""
    from snakemake.utils import update_config

    paths = [Path(base), *map(Path, overrides)]
    for path in [*paths, Path(schema)]:
        if not path.is_file():
            raise ConfigError(f"no config file {path} (run from the repository root)")
    config: dict[str, Any] = {}
    for path in paths:
        update_config(config, yaml.safe_load(path.read_text(encoding="utf-8")) or {})
    return validate_config(config, load_schema(schema))


#: PyYAML's safe loader, the C one (LibYAML, ten times faster) where PyYAML has it.
SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def load_schema(path: str | Path) -> dict[str, Any]:
    """Read a YAML JSON-schema file."""
    with open(path, encoding="utf-8") as fh:
        return yaml.load(fh, Loader=SAFE_LOADER)


def validate_config(config: dict[str, Any], schema: Mapping[str, Any]) -> dict[str, Any]:
    """Fill schema defaults into ``config`` (in place) and validate it.

    Raises :class:`ConfigError` listing every violation, one per line, each with its key.
    Also checks what a schema cannot: the real-data directory must exist, the synthetic
    source can only generate the actions it has scripts for, and ``figures.actions``
    names single-action figures of the registry (:mod:`aepromp.figures.registry`).
    """
    _fill_defaults(config, schema)
    validator = jsonschema.Draft202012Validator(schema)
    problems = sorted(_describe(error) for error in validator.iter_errors(config))
    problems += _check_paths(config) + _check_synthetic_actions(config)
    problems += _check_figure_actions(config) + _check_prediction_runs(config)
    if problems:
        raise ConfigError("invalid configuration:\n  " + "\n  ".join(problems))
    return config


def _fill_defaults(config: dict[str, Any], schema: Mapping[str, Any]) -> None:
    for key, sub in schema.get("properties", {}).items():
        if key not in config and "default" in sub:
            config[key] = json.loads(json.dumps(sub["default"]))
        if isinstance(config.get(key), dict):
            _fill_defaults(config[key], sub)


def _key(path: Iterator[Any]) -> str:
    parts = []
    for part in path:
        parts.append(f"[{part}]" if isinstance(part, int) else f".{part}")
    return "".join(parts).lstrip(".") or "<top level>"


def _describe(error: jsonschema.ValidationError) -> str:
    key = _key(error.absolute_path)
    schema = error.schema
    value = error.instance
    match error.validator:
        case "additionalProperties":
            allowed = ", ".join(sorted(schema.get("properties", {})))
            unknown = ", ".join(sorted(set(value) - set(schema.get("properties", {}))))
            return f"config key '{key}': unknown key(s) {unknown}; allowed: {allowed}"
        case "enum":
            allowed = ", ".join(map(str, schema["enum"]))
            return f"config key '{key}': {value!r} is not allowed; expected one of {allowed}"
        case "minimum" | "exclusiveMinimum" | "maximum" | "exclusiveMaximum":
            return f"config key '{key}': {value!r} is out of range; expected {_range(schema)}"
        case "type":
            return f"config key '{key}': {value!r} has the wrong type; expected {schema['type']}"
        case "required":
            return f"config key '{key}': {error.message}"
        case "pattern" if "description" in schema:
            return f"config key '{key}': {value!r} is not allowed; expected {schema['description']}"
        case _:
            return f"config key '{key}': {error.message}"


def _range(schema: Mapping[str, Any]) -> str:
    bounds = []
    for name, op in (
        ("minimum", ">="),
        ("exclusiveMinimum", ">"),
        ("maximum", "<="),
        ("exclusiveMaximum", "<"),
    ):
        if name in schema:
            bounds.append(f"{op} {schema[name]}")
    kind = schema.get("type", "number")
    article = "an" if str(kind)[0] in "aeiou" else "a"
    return f"{article} {kind} " + " and ".join(bounds)


def _check_paths(config: Mapping[str, Any]) -> list[str]:
    data = config.get("data", {})
    problems = []
    exclusions = data.get("exclusions")
    if exclusions and not Path(exclusions).is_file():
        problems.append(
            f"config key 'data.exclusions': {exclusions!r} does not exist; expected a TSV file"
            " with columns sample_id and reason (or null)"
        )
    if data.get("source") != "ntu":
        return problems
    ntu_dir = data.get("ntu_dir")
    if not ntu_dir or not Path(ntu_dir).is_dir():
        problems.append(
            f"config key 'data.ntu_dir': {ntu_dir!r} is not a directory; with data.source: ntu"
            " it must name the directory of NTU RGB-D .skeleton files"
        )
    missing = data.get("missing_list")
    if missing and not Path(missing).is_file():
        problems.append(
            f"config key 'data.missing_list': {missing!r} does not exist; expected the"
            " release's samples_with_missing_skeletons.txt (or null)"
        )
    return problems


def _check_synthetic_actions(config: Mapping[str, Any]) -> list[str]:
    from .actions import THESIS_ACTIONS

    data = config.get("data", {})
    if data.get("source", "synthetic") != "synthetic":
        return []
    unscripted = [a for a in data.get("actions", []) if a not in THESIS_ACTIONS]
    if not unscripted:
        return []
    return [
        f"config key 'data.actions': {', '.join(map(str, unscripted))} cannot be synthesized;"
        f" with data.source: synthetic expected actions out of {', '.join(THESIS_ACTIONS)}"
        " (the generator's scripts), or set data.source: ntu for real files of any action"
    ]


def _check_figure_actions(config: Mapping[str, Any]) -> list[str]:
    from .figures.registry import FIGURES

    allowed = sorted(key for key, spec in FIGURES.items() if spec.single_action)
    unknown = sorted(set(config.get("figures", {}).get("actions", {})) - set(allowed))
    if not unknown:
        return []
    return [
        f"config key 'figures.actions': unknown figure(s) {', '.join(unknown)}; expected"
        f" single-action figures out of {', '.join(allowed)}"
    ]


def _check_prediction_runs(config: Mapping[str, Any]) -> list[str]:
    """The prediction and generation experiments use runs that the autoencoder grid trains."""
    prediction, autoencoders = config.get("prediction"), config.get("autoencoders")
    if not isinstance(prediction, Mapping) or not isinstance(autoencoders, Mapping):
        return []
    problems = []
    seeds = autoencoders.get("seeds", [])
    generation = config.get("generation", {})
    used = {f"prediction.{key}.seed": prediction.get(key, {}).get("seed")
            for key in ("sweep", "timing", "pictures")}  # fmt: skip
    used["generation.timing.seed"] = generation.get("timing", {}).get("seed")
    used["generation.examples_seed"] = generation.get("examples_seed")
    n_examples, n_samples = generation.get("n_examples", 0), generation.get("n_samples", 0)
    if n_examples > n_samples:
        problems.append(
            f"config key 'generation.n_examples': {n_examples} examples are more than the"
            f" {n_samples} motions of generation.n_samples they are taken from"
        )
    for key, seed in used.items():
        if seed is not None and seed not in seeds:
            problems.append(
                f"config key '{key}': {seed!r} is not trained; expected one of"
                f" autoencoders.seeds ({', '.join(map(str, seeds))})"
            )
    untrained_models = sorted(
        set(config.get("baselines", {}).get("models", [])) - set(autoencoders.get("models", []))
    )
    if untrained_models:
        problems.append(
            f"config key 'baselines.models': {', '.join(untrained_models)} not trained; expected"
            f" models out of autoencoders.models ({', '.join(autoencoders.get('models', []))})"
        )
    factors = [float(f) for f in autoencoders.get("kl", {}).get("kl_factor", [])]
    wanted = prediction.get("pictures", {}).get("kl_factors", [])
    untrained = [f for f in wanted if float(f) not in factors]
    if untrained:
        problems.append(
            f"config key 'prediction.pictures.kl_factors': {untrained} are not trained; expected"
            f" factors out of autoencoders.kl.kl_factor ({', '.join(f'{f:g}' for f in factors)})"
        )
    return problems
