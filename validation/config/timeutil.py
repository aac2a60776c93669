"""UTC instants at the edges: ISO-8601 strings and aware datetimes; Orekit dates inside."""

from __future__ import annotations

from datetime import datetime, timedelta, timezone

import numpy as np


def parse_utc(text: str) -> datetime:
    """An ISO-8601 instant in UTC ('Z' or '+00:00') as an aware datetime.

    Other offsets are refused rather than converted: the README promises UTC with a 'Z', and a
    local time that is silently shifted would hide a mistake in the scenario."""
    value = datetime.fromisoformat(text.strip().replace("Z", "+00:00"))
    if value.tzinfo is None:
        raise ValueError("has no time zone; write it in UTC with a trailing 'Z'")
    if value.utcoffset() != timedelta(0):
        raise ValueError(f"has the UTC offset {value:%z}, not 'Z'; write it in UTC with a "
                         "trailing 'Z'")
    try:
        return value.astimezone(timezone.utc)
    except OverflowError:
        raise ValueError("is outside the years 1 … 9999 once converted to UTC") from None


def iso_utc(value: datetime) -> str:
    """An aware datetime as ISO-8601 with a trailing 'Z' (microsecond precision when needed)."""
    value = value.astimezone(timezone.utc)
    text = f"{value.year:04d}-{value:%m-%dT%H:%M:%S}"  # strftime does not pad years below 1000
    if value.microsecond:
        text += f".{value.microsecond:06d}"
    return text + "Z"


def to_absolute_date(value: datetime):
    """An Orekit AbsoluteDate in UTC. Needs the JVM (runtime.start())."""
    from org.orekit.time import AbsoluteDate, TimeScalesFactory

    value = value.astimezone(timezone.utc)
    seconds = value.second + value.microsecond * 1e-6
    return AbsoluteDate(value.year, value.month, value.day, value.hour, value.minute, seconds,
                        TimeScalesFactory.getUTC())


def utc_timestamps(epoch: datetime, elapsed_s: np.ndarray, utc_minus_tai_s: np.ndarray) -> np.ndarray:
    """UTC datetime64[ns] for samples given as physical seconds since the epoch.

    A leap second inside the run makes UTC drift from epoch + elapsed by one second; the
    UTC-TAI offset recorded with each sample corrects for that exactly.
    """
    base = np.datetime64(epoch.astimezone(timezone.utc).replace(tzinfo=None), "ns")
    leap = utc_minus_tai_s - utc_minus_tai_s[0] if len(utc_minus_tai_s) else utc_minus_tai_s
    offset_ns = np.round((elapsed_s + leap) * 1e9).astype("int64")
    return base + offset_ns.astype("timedelta64[ns]")
