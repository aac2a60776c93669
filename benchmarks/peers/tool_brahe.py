"""brahe (Rust, PyPI `brahe`): the case, configured as close to dragval's physics as it allows.

* gravity: dragval's own EIGEN-6S, 10 x 10, its time-variable terms evaluated at the epoch
  (`case.eigen6s_static_gfc`), serial (ParallelMode.Never: one thread, as every tool here);
* ITRF from dragval's EOP file (finals2000A.all, IERS standard format), interpolated;
* space weather: dragval's own CSSI file (SpaceWeather-All-v1.2.txt, brahe reads the format);
* Sun and Moon point masses from brahe's analytical low-precision ephemerides: brahe's DE440s
  is a NAIF kernel it downloads on first use, and this machine reaches no server but the
  package registries (`EPHEMERIS` below: set it to DE440s where the kernel can be had);
* SRP: cannonball with the conical shadow (EclipseModel.CONICAL);
* drag: NRLMSISE-00, or, for the constant case, brahe's exponential atmosphere with a 1e15 m
  scale height (constant to 1e-10 over the orbit, as dragval does without its helpers);
* no relativity, no tides (dragval has neither).
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import case

NAME = "brahe"
PACKAGES = ("brahe",)
EPHEMERIS = "LowPrecision"


def available() -> str | None:
    try:
        import brahe  # noqa: F401
    except ImportError:
        return "not installed; pip install -e '.[peers]'"
    return None


def version() -> str:
    from importlib import metadata

    return metadata.version("brahe")


def supports(case_name: str) -> str | None:
    return None


class Propagator:
    def __init__(self, epoch_days: float):
        import brahe as b

        eop = b.FileEOPProvider.from_standard_file(str(case.eop_file()), True, "Hold")
        b.set_global_eop_provider_from_file_provider(eop)
        sw = b.FileSpaceWeatherProvider.from_file(str(case.cssi_file()), "Hold")
        b.set_global_space_weather_provider(sw)
        self._dir = tempfile.TemporaryDirectory(prefix="dragval-peers-brahe-")
        gfc = Path(self._dir.name) / "eigen6s_epoch.gfc"
        gfc.write_text(case.eigen6s_static_gfc(), encoding="utf-8")
        self.b = b
        self.sw = sw
        self.gravity = b.GravityConfiguration(
            degree=case.GRAVITY_DEGREE, order=case.GRAVITY_DEGREE,
            model_type=b.GravityModelType.from_file(str(gfc)), parallel=b.ParallelMode.Never)
        y, m, d = case.EPOCH
        self.t0 = b.Epoch.from_datetime(y, m, d, 0, 0, 0.0, 0.0, b.TimeSystem.UTC)

    def forces(self, case_name: str):
        b = self.b
        value = b.ParameterSource.value
        if case_name == "constant":
            atmosphere = b.AtmosphericModel.exponential(1e15, case.RHO_KG_M3, 400e3)
        else:
            atmosphere = b.AtmosphericModel.NRLMSISE00
        drag = b.DragConfiguration(model=atmosphere, area=value(case.AREA_M2), cd=value(case.CD))
        srp = b.SolarRadiationPressureConfiguration(
            area=value(case.AREA_M2), cr=value(case.CR), eclipse_model=b.EclipseModel.CONICAL)
        source = getattr(b.EphemerisSource, EPHEMERIS)
        third = [b.ThirdBodyConfiguration(b.ThirdBody.SUN, ephemeris_source=source),
                 b.ThirdBodyConfiguration(b.ThirdBody.MOON, ephemeris_source=source)]
        if case_name == "vacuum":
            drag = None
        return b.ForceModelConfig(gravity=self.gravity, drag=drag, srp=srp, third_body=third,
                                  relativity=False, mass=value(case.MASS_KG))

    def propagate(self, state0, case_name: str, setting: str, days: float):
        import numpy as np

        b = self.b
        s = case.BRAHE_SETTINGS[setting]
        config = (b.NumericalPropagationConfig.with_method(getattr(b.IntegrationMethod, s["method"]))
                  .with_abs_tol(s["tol"]).with_rel_tol(s["tol"]))
        prop = b.NumericalOrbitPropagator(self.t0, np.array(state0, dtype=float), config,
                                          self.forces(case_name), None)
        prop.propagate_to(self.t0 + days * 86400.0)
        return [float(v) for v in prop.current_state()]
