"""The README's list of tables is the tables the pipeline declares (aepromp.tables, at their
aepromp.layout paths), each row naming every column of its schema; its list of claims is the
claims registry's (aepromp.claims), in its order."""

from __future__ import annotations

import re
from pathlib import Path

from aepromp import layout
from aepromp.claims import CLAIMS
from aepromp.tables import COORD_COLUMNS, SCHEMAS, STATE_COLUMNS

README = (Path(__file__).resolve().parents[1] / "README.md").read_text(encoding="utf-8")


def table_rows() -> dict[str, str]:
    """File -> text of the README's table list rows (``| `path` | what it holds |``)."""
    rows = {}
    for line in README.splitlines():
        match = re.match(r"\| `((?:results|resources)/[^`]+\.parquet)` \| (.*) \|$", line)
        if match:
            rows[match.group(1)] = match.group(2)
    return rows


def declared() -> dict[str, str]:
    """Path -> schema name of the tables of results/data, results/tables and the manifest."""
    paths = {layout.data_table(name): name for name in layout.DATA_TABLES}
    paths.update({layout.action_part(name, "<action>"): name for name in ("frames", "kept")})
    paths.update({layout.result_table(name): name for name in layout.RESULT_TABLES})
    paths[layout.synthetic_manifest()] = "manifest"
    return paths


def test_the_readme_lists_exactly_the_declared_tables() -> None:
    assert sorted(table_rows()) == sorted(declared())


def test_every_row_names_every_column_of_its_table() -> None:
    rows = table_rows()
    missing = {
        path: [c for c in SCHEMAS[name].columns
               if c not in COORD_COLUMNS and c not in STATE_COLUMNS and f"`{c}`" not in rows[path]]
        for path, name in declared().items()
    }  # fmt: skip
    assert not {path: columns for path, columns in missing.items() if columns}


def claim_rows() -> list[tuple[str, str, str]]:
    """(id, section, statement) of the rows of the README's list of claims, in order."""
    section = README.split("## Claims of the thesis", 1)[1].split("\n## ", 1)[0]
    return [(m.group(1), m.group(2), m.group(3)) for line in section.splitlines()
            if (m := re.match(r"\| `(\w+)` \| ([\d.]+) \| (.+?) \| .* \|$", line))]  # fmt: skip


def test_the_readme_lists_the_claims_of_the_registry_in_its_order() -> None:
    listed = claim_rows()
    assert [row[0] for row in listed] == list(CLAIMS)
    assert listed == [(c.id, c.section, c.claim) for c in CLAIMS.values()]
