"""Reading a recording back for the telemetry tests: record batches by entity path."""

from __future__ import annotations

from pathlib import Path

import pyarrow as pa
import rerun.chunk as rrc

Chunks = dict[str, list[pa.RecordBatch]]


def read_rrd(path: Path, *, blueprint: bool = False) -> Chunks:
    """Return the record batches of a recording (or of its blueprint) by entity path."""
    reader = rrc.RrdReader(path)
    store = reader.blueprints()[0] if blueprint else None
    by_path: Chunks = {}
    for chunk in reader.stream(store=store).to_chunks():
        by_path.setdefault(chunk.entity_path, []).append(chunk.to_record_batch())
    return by_path


def column(batches: list[pa.RecordBatch], name: str) -> list[object]:
    """Return one column's rows across batches, in the order they were logged."""
    return [v for b in batches if name in b.schema.names for v in b.column(name).to_pylist()]
