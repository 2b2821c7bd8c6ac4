"""Reader and writer of NTU RGB-D ``.skeleton`` files.

Files:

- ``records.py``: the records of a file (:class:`SkeletonFile`, :class:`Body`), the
  sample name (:class:`SampleName`), :class:`SkeletonFormatError` and the constants of
  the format (fields of body and joint lines, largest counts);
- ``reader.py``: :func:`parse_skeleton` and :func:`read_skeleton`;
- ``writer.py``: :func:`write_skeleton`.
"""

from .reader import parse_skeleton, read_skeleton
from .records import Body, SampleName, SkeletonFile, SkeletonFormatError
from .writer import write_skeleton

__all__ = [
    "Body",
    "SampleName",
    "SkeletonFile",
    "SkeletonFormatError",
    "parse_skeleton",
    "read_skeleton",
    "write_skeleton",
]
