"""The settings of the preprocessing steps (:mod:`aepromp.preprocess.configs`)."""

from __future__ import annotations

import pytest

from aepromp.preprocess import AlignTrimConfig, FilterConfig


def test_config_from_mapping() -> None:
    assert FilterConfig(**{"min_frames": 40}).min_frames == 40
    assert AlignTrimConfig(**{"seq_len": 64}).seq_len == 64
    with pytest.raises(TypeError):
        FilterConfig(**{"min_frame": 40})
    with pytest.raises(ValueError, match="seq_len must be positive"):
        AlignTrimConfig(seq_len=0)
