"""Files of ``letgo force``: electrode/force CSV recordings and their tares (``docs/force/``).

Layout (that of the real recordings the shipped model was fitted on):

* a data file: a header, then one row per sample; columns ``e1``..``e19`` (raw 12-bit
  electrode counts, E1..E19 of ``docs/biotac.md``) and, for fitting, ``fx_N, fy_N, fz_N``
  (the force sensor's force on the BioTAC, in its own axes, newtons). Other columns are
  ignored; the order of the columns does not matter.
* a rest (tare) file: a header ``e1..e19`` and rows of the same sensor touching nothing;
  exactly those 19 columns.

Every error names the file and the line (the header is line 1) in one line.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from letgo.core.force_model import Recording

ELECTRODE_COLUMNS = tuple(f"e{i}" for i in range(1, 20))
FORCE_COLUMNS = ("fx_N", "fy_N", "fz_N")


class ForceFileError(ValueError):
    """A force CSV file that cannot be read as documented (the message names file and line)."""


def read_columns(path: str | Path, columns: tuple[str, ...], *, exact: bool = False):
    """``(n, len(columns))`` floats from a CSV file with a header, checked cell by cell.

    ``exact``: the header must hold these columns and no others (a rest file).
    """
    path = Path(path)
    try:
        fh = path.open(newline="")
    except OSError as exc:
        raise ForceFileError(f"{path}: cannot open: {exc.strerror}") from None
    with fh:
        reader = csv.reader(fh)
        header = [h.strip() for h in next(reader, [])]
        if not header:
            raise ForceFileError(f"{path}: line 1: empty file, expected a header")
        missing = [c for c in columns if c not in header]
        if missing:
            raise ForceFileError(f"{path}: line 1: missing column(s) {', '.join(missing)}")
        if exact and len(header) != len(columns):
            raise ForceFileError(
                f"{path}: line 1: {len(header)} columns, expected exactly {len(columns)} "
                f"({columns[0]}..{columns[-1]})"
            )
        index = [header.index(c) for c in columns]
        rows: list[list[float]] = []
        for line, row in enumerate(reader, start=2):
            if not row or all(not cell.strip() for cell in row):
                continue
            if len(row) != len(header):
                raise ForceFileError(
                    f"{path}: line {line}: {len(row)} cells, the header has {len(header)}"
                )
            values = []
            for i in index:
                try:
                    v = float(row[i])
                except ValueError:
                    raise ForceFileError(
                        f"{path}: line {line}: column {header[i]}: not a number: {row[i]!r}"
                    ) from None
                if not math.isfinite(v):
                    raise ForceFileError(f"{path}: line {line}: column {header[i]}: {row[i]}")
                values.append(v)
            rows.append(values)
    if not rows:
        raise ForceFileError(f"{path}: no data rows")
    return np.array(rows, dtype=np.float64)


def read_rest(path: str | Path) -> NDArray[np.float64]:
    """``(m, 19)`` no-contact electrode frames of a rest file."""
    return read_columns(path, ELECTRODE_COLUMNS, exact=True)


def read_electrodes(path: str | Path) -> NDArray[np.float64]:
    """``(n, 19)`` electrode counts of a data file (other columns ignored)."""
    return read_columns(path, ELECTRODE_COLUMNS)


def read_recording(data_path: str | Path, rest_path: str | Path) -> Recording:
    """A data file with forces and its rest file, as a :class:`Recording` for a fit."""
    table = read_columns(data_path, ELECTRODE_COLUMNS + FORCE_COLUMNS)
    return Recording(
        electrodes_counts=table[:, :19],
        force_N=table[:, 19:],
        rest_counts=read_rest(rest_path),
        name=Path(data_path).name,
    )


def write_forces(path: str | Path, force_N: NDArray[np.float64]) -> None:
    """One row per sample, header ``fx_N,fy_N,fz_N``."""
    with Path(path).open("w", newline="") as fh:
        fh.write(",".join(FORCE_COLUMNS) + "\n")
        for fx, fy, fz in force_N.tolist():
            fh.write(f"{fx:.6f},{fy:.6f},{fz:.6f}\n")
