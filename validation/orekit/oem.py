"""CCSDS Orbit Ephemeris Messages (OEM, CCSDS 502.0-B-3) through Orekit's own writer and parser.

Plain values in and out: epochs as seconds from an aware UTC datetime, positions and velocities
as numpy arrays in metres and m/s, GCRF (the replays' frame). The text is returned, not written:
where it goes and what it may replace is the caller's (runs.export).
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import datetime

import numpy as np

from ..config.timeutil import to_absolute_date

ORIGINATOR = "dragval"
# Hermite interpolation uses the velocities the file carries; 7th degree (4 samples) reproduces
# a 60 s sampled LEO arc to well below a millimetre.
_INTERPOLATION_DEGREE = 7


def oem_text(epoch_utc: datetime, elapsed_s: np.ndarray, position_m: np.ndarray,
             velocity_m_s: np.ndarray, *, object_name: str, object_id: str,
             created_utc: datetime, comments: tuple[str, ...] = ()) -> str:
    """One KVN OEM with one segment: CENTER_NAME EARTH, REF_FRAME GCRF, TIME_SYSTEM UTC.

    Sample k is at `epoch_utc` + `elapsed_s[k]` physical seconds (as trajectories.parquet has
    them), written by Orekit's UTC converter, so a leap second inside the span is exact. Dates
    keep Orekit's full precision (attoseconds) and numbers their shortest exact decimal form
    (AccurateFormatter): reading the file back gives the same doubles to a few ulp."""
    from java.lang import StringBuilder
    from java.util import ArrayList
    from org.hipparchus.geometry.euclidean.threed import Vector3D
    from org.orekit.data import DataContext
    from org.orekit.files.ccsds.definitions import BodyFacade, CenterName, FrameFacade, TimeSystem
    from org.orekit.files.ccsds.ndm import WriterBuilder
    from org.orekit.files.ccsds.ndm.odm import OdmHeader
    from org.orekit.files.ccsds.ndm.odm.oem import (
        InterpolationMethod,
        Oem,
        OemData,
        OemMetadata,
        OemSegment,
        OemWriter,
    )
    from org.orekit.files.ccsds.utils.generation import KvnGenerator
    from org.orekit.frames import FramesFactory
    from org.orekit.utils import Constants, IERSConventions, TimeStampedPVCoordinates

    elapsed_s = np.asarray(elapsed_s, dtype=float)
    position_m = np.asarray(position_m, dtype=float)
    velocity_m_s = np.asarray(velocity_m_s, dtype=float)
    if len(elapsed_s) < 2 or position_m.shape != (len(elapsed_s), 3) or \
            velocity_m_s.shape != position_m.shape:
        raise ValueError("an OEM needs at least two samples, with (n, 3) positions and velocities")
    epoch = to_absolute_date(epoch_utc)
    header = OdmHeader()
    header.setOriginator(ORIGINATOR)
    header.setCreationDate(to_absolute_date(created_utc))
    metadata = OemMetadata(_INTERPOLATION_DEGREE, None)
    for line in comments:
        metadata.addComment(line)
    metadata.setObjectName(object_name)
    metadata.setObjectID(object_id)
    metadata.setCenter(BodyFacade.create(CenterName.EARTH))
    metadata.setReferenceFrame(FrameFacade.map(FramesFactory.getGCRF()))
    metadata.setTimeSystem(TimeSystem.UTC)
    metadata.setInterpolationMethod(InterpolationMethod.HERMITE)
    dates = [epoch.shiftedBy(float(t)) for t in elapsed_s]
    metadata.setStartTime(dates[0])
    metadata.setStopTime(dates[-1])
    data = OemData()
    for date, p, v in zip(dates, position_m.tolist(), velocity_m_s.tolist()):
        data.addData(TimeStampedPVCoordinates(date, Vector3D(*p), Vector3D(*v)), False)
    mu = Constants.EIGEN5C_EARTH_MU  # only for Orekit's orbit views of the data; never written
    segments = ArrayList()
    segments.add(OemSegment(metadata, data, mu))
    message = Oem(header, segments, IERSConventions.IERS_2010, DataContext.getDefault(), mu)
    buffer = StringBuilder()
    generator = KvnGenerator(buffer, OemWriter.KVN_PADDING_WIDTH, object_id, Constants.JULIAN_DAY, 0)
    try:
        WriterBuilder().buildOemWriter().writeMessage(generator, message)
    finally:
        generator.close()
    return str(buffer.toString())


@dataclass(frozen=True)
class OemEphemeris:
    """An OEM's samples in GCRF: seconds from the epoch asked for, metres, m/s."""

    object_name: str
    elapsed_s: np.ndarray
    position_m: np.ndarray
    velocity_m_s: np.ndarray


def _parse(text: str, name: str):
    import jpype
    from java.io import StringReader
    from org.orekit.data import DataSource
    from org.orekit.files.ccsds.ndm import ParserBuilder
    from org.orekit.utils import Constants

    opener = jpype.JProxy(DataSource.ReaderOpener, dict={"openOnce": lambda: StringReader(text)})
    source = DataSource(name, opener)
    return ParserBuilder().withMu(Constants.EIGEN5C_EARTH_MU).buildOemParser().parseMessage(source)


def read_oem(text: str, epoch_utc: datetime, name: str = "OEM") -> list[OemEphemeris]:
    """Every segment of an OEM, its samples in GCRF, parsed by Orekit's OemParser (KVN or XML).
    Raises Orekit's exception (a JException) for a file it cannot parse."""
    from org.orekit.frames import FramesFactory

    gcrf = FramesFactory.getGCRF()
    epoch = to_absolute_date(epoch_utc)
    found = []
    for segment in _parse(text, name).getSegments():
        frame = segment.getMetadata().getReferenceFrame().asFrame()
        rows = []
        for pv in segment.getCoordinates():
            moved = frame.getTransformTo(gcrf, pv.getDate()).transformPVCoordinates(pv)
            p, v = moved.getPosition(), moved.getVelocity()
            rows.append((pv.getDate().durationFrom(epoch), p.getX(), p.getY(), p.getZ(),
                         v.getX(), v.getY(), v.getZ()))
        values = np.array(rows, dtype=float).reshape(-1, 7)
        found.append(OemEphemeris(str(segment.getMetadata().getObjectName()), values[:, 0],
                                  values[:, 1:4], values[:, 4:7]))
    return found


def oem_state_at(text: str, epoch_utc: datetime, name: str = "OEM") -> tuple[np.ndarray, np.ndarray]:
    """The GCRF state (m, m/s) at `epoch_utc` of an OEM's only object, interpolated as its
    metadata says (Orekit's OEM ephemeris). ValueError when the file holds another number of
    objects or does not cover the epoch; Orekit's exception when it cannot parse it."""
    from org.orekit.frames import FramesFactory

    satellites = list(_parse(text, name).getSatellites().values())
    if len(satellites) != 1:
        raise ValueError(f"holds {len(satellites)} objects, not one")
    ephemeris = satellites[0]
    date = to_absolute_date(epoch_utc)
    if date.isBefore(ephemeris.getStart()) or date.isAfter(ephemeris.getStop()):
        raise ValueError("does not cover the scenario epoch")
    pv = ephemeris.getPropagator().getPVCoordinates(date, FramesFactory.getGCRF())
    p, v = pv.getPosition(), pv.getVelocity()
    return np.array([p.getX(), p.getY(), p.getZ()]), np.array([v.getX(), v.getY(), v.getZ()])
