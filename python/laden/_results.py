"""A run folder as Python sees it: summary.json as a dict, the CSV series,
monitors and profiles as dicts of column name -> numpy array."""
from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


def read_csv_columns(file: Path) -> dict[str, np.ndarray]:
    """A CSV file of the run (a header line, then rows of numbers, as the
    program writes them with 10 significant digits) as column -> array."""
    with open(file) as stream:
        names = stream.readline().strip().split(",")
        rows = [line for line in stream if line.strip()]
    if not rows:
        return {name: np.empty(0) for name in names}
    values = np.loadtxt(rows, delimiter=",", ndmin=2)
    if values.shape[1] != len(names):
        raise ValueError(f"{file}: {values.shape[1]} values a row for {len(names)} columns")
    return {name: np.ascontiguousarray(values[:, i]) for i, name in enumerate(names)}


def read_csv_folder(folder: Path) -> dict[str, dict[str, np.ndarray]]:
    """Every CSV file under a folder, by its path relative to it without .csv."""
    if not folder.is_dir():
        return {}
    return {file.relative_to(folder).with_suffix("").as_posix(): read_csv_columns(file)
            for file in sorted(folder.rglob("*.csv"))}


@dataclass
class Run:
    """What a run left in its folder.

    summary:  summary.json (status, state_digest, results, parameters, ...)
    series:   series.csv, column -> array ("t" first)
    monitors: monitors/<name>.csv of each [[monitors]] entry, name -> column -> array
    profiles: profiles/*.csv an analysis writes, name -> column -> array
    """
    folder: Path
    summary: dict
    series: dict[str, np.ndarray] = field(default_factory=dict)
    monitors: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)
    profiles: dict[str, dict[str, np.ndarray]] = field(default_factory=dict)

    @property
    def status(self) -> str:
        return self.summary.get("status", "")

    @property
    def results(self) -> dict:
        return self.summary.get("results", {})

    @property
    def state_digest(self) -> str | None:
        return self.summary.get("state_digest")


def read_run(folder) -> Run:
    """The run in `folder` (a --out folder of `laden run` or of laden.run)."""
    folder = Path(folder)
    summary_file = folder / "summary.json"
    if not summary_file.is_file():
        raise FileNotFoundError(f"{folder}: no summary.json (not a run folder, or a run still going)")
    with open(summary_file) as stream:
        summary = json.load(stream)
    series_file = folder / "series.csv"
    return Run(folder=folder, summary=summary,
               series=read_csv_columns(series_file) if series_file.is_file() else {},
               monitors=read_csv_folder(folder / "monitors"),
               profiles=read_csv_folder(folder / "profiles"))
