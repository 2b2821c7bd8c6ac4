"""Preprocessing of NTU RGB-D skeletons: filtering, alignment, idle trimming, fixed length.

Reproduces the data preparation of Baierl (2020), sections 4.1-4.2 ("The NTU RGB-D
Dataset", "Data Preprocessing"): of the five actions, demonstrations that are corrupted
(occlusions, "some random object" recognised as a human) or, for *throw*, not
right-handed overhead throws are discarded; "all skeletons were moved to the same
position and rotated in the same direction"; leading frames are cut "depending on when
the average joint velocity first reaches a certain threshold"; sequences are cut off or
extended to 50 frames.

Array functions take and return numpy arrays (``joints`` of shape ``(frames, 25, 3)``,
metres); the DataFrame functions (:func:`filter_samples`, :func:`summarise_filter`,
:func:`align_trim_samples`) orchestrate them over tables in the layouts of
:mod:`aepromp.tables`. No file I/O happens here.

Files:

- ``configs.py``: the settings of both steps (:class:`FilterConfig` with its per-action
  :class:`ActionRule`, :class:`AlignTrimConfig`) and the sample statuses
  (:data:`STATUSES`, ``BODY_REASONS``, ``HANDS``);
- ``measures.py``: the motion measures shared by filtering and trimming (joint speeds,
  flatness, :func:`smoothed_speed`, ...) and the input checks of arrays and tables;
- ``filtering.py``: the filter step: body selection, wrist metrics and per-action rules,
  the status of a sample, :func:`filter_samples` and :func:`summarise_filter`;
- ``align_trim.py``: alignment, idle trimming and fixed length: the aligned frame,
  :func:`idle_onset`, :func:`fix_length`, :func:`fill_frame_gaps` and
  :func:`align_trim_samples`.
"""

from .align_trim import (
    align,
    align_trim_samples,
    alignment_problem,
    alignment_transform,
    fill_frame_gaps,
    fix_length,
    idle_onset,
    yaw_degrees,
)
from .configs import STATUSES, ActionRule, AlignTrimConfig, FilterConfig
from .filtering import (
    filter_samples,
    rule_failures,
    sample_status,
    select_main_body,
    summarise_filter,
    wrist_metrics,
)
from .measures import smoothed_speed

__all__ = [
    "STATUSES",
    "ActionRule",
    "AlignTrimConfig",
    "FilterConfig",
    "align",
    "align_trim_samples",
    "alignment_problem",
    "alignment_transform",
    "fill_frame_gaps",
    "filter_samples",
    "fix_length",
    "idle_onset",
    "rule_failures",
    "sample_status",
    "select_main_body",
    "smoothed_speed",
    "summarise_filter",
    "wrist_metrics",
    "yaw_degrees",
]
