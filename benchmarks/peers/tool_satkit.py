"""satkit (Rust, PyPI `satkit`): the case, configured as close to dragval's physics as it allows.

* gravity: 10 x 10 of satkit's compiled-in fields (it loads no other file): ITU_GRACE16, a
  GRACE field of the same family as dragval's EIGEN-6S; ITRF from dragval's own EOP file
  (finals2000A.all, found first on satkit's search path);
* Sun and Moon point masses from JPL DE440 (satkit-data's linux_p1550p2650.440);
* SRP: cannonball C_R A / m, satkit's shadow function (conical umbra and penumbra);
* drag: NRLMSISE-00 (gtd7d), co-rotating air; no constant-density option exists, so the
  constant case is "n/a";
* space weather: dragval's own CSSI file (SpaceWeather-All-v1.2.txt), handed to satkit as the
  CelesTrak SW-All.csv table it reads (`case.cssi_as_celestrak_csv`, the same numbers);
* solid tides and the relativistic term off (dragval has neither);
* downloads forbidden (SATKIT_OFFLINE): every file comes from satkit-data or from us.
"""

from __future__ import annotations

import os

import case

NAME = "satkit"
PACKAGES = ("satkit", "satkit_data")


def available() -> str | None:
    """None when usable, else why not."""
    try:
        import satkit  # noqa: F401
        import satkit_data  # noqa: F401
    except ImportError as exc:
        return f"not installed ({exc.name}); pip install -e '.[peers]'"
    return None


def version() -> str:
    import satkit

    return satkit.__version__


def supports(case_name: str) -> str | None:
    if case_name == "constant":
        return "satkit's drag has NRLMSISE-00 only (no constant density)"
    return None


class Propagator:
    def __init__(self, epoch_days: float):
        import datetime as dt

        os.environ["SATKIT_OFFLINE"] = "1"
        import satkit as sk
        import satkit_data

        sk.utils.set_offline(True)
        # dragval's EOP file first (satkit reads finals2000A.all), then satkit-data's JPL DE440
        sk.utils.add_search_dir(str(case.eop_file().parent))
        sk.utils.add_search_dir(os.path.join(os.path.dirname(satkit_data.__file__), "data"))
        # Our weather, loaded before anything reads satkit-data's SW-All.csv: 100 days before the
        # epoch (the 81-day centred means are in the rows already) to 5 days after the end.
        y, m, d = case.EPOCH
        t0 = dt.date(y, m, d)
        first = (t0 - dt.timedelta(days=100)).timetuple()[:3]
        last = (t0 + dt.timedelta(days=epoch_days + 5)).timetuple()[:3]
        self.table = case.cssi_as_celestrak_csv(case.cssi_file(), first, last)
        sk.spaceweather.init_from_bytes(self.table.encode())
        self.sk = sk
        self.t0 = sk.time(y, m, d)

    def weather(self, day_offset: float) -> dict:
        """satkit's space-weather record for a day (a check that it reads our table)."""
        return self.sk.spaceweather.get(self.t0 + self.sk.duration.from_days(day_offset))

    def propagate(self, state0, case_name: str, setting: str, days: float):
        sk = self.sk
        s = case.SATKIT_SETTINGS[setting]
        settings = sk.propsettings(
            abs_error=s["tol"], rel_error=s["tol"], gravity_degree=case.GRAVITY_DEGREE,
            gravity_order=case.GRAVITY_DEGREE, gravity_model=sk.gravmodel.itugrace16,
            use_spaceweather=True,  # F10.7, Ap from the table loaded above (ours)
            use_sun_gravity=True, use_moon_gravity=True,
            tide_model=sk.tidemodel.none, use_relativistic_correction=False,
            enable_interp=False, integrator=getattr(sk.integrator, s["integrator"]))
        cdaoverm = 0.0 if case_name == "vacuum" else case.CD * case.AREA_M2 / case.MASS_KG
        props = sk.satproperties(cdaoverm=cdaoverm,
                                 craoverm=case.CR * case.AREA_M2 / case.MASS_KG)
        res = sk.propagate(list(state0), self.t0, duration_secs=days * 86400.0,
                           propsettings=settings, satproperties=props)
        return list(res.pos) + list(res.vel)
