"""The Orekit truth model as the plant of the Sin 2017 MPC: closed loop on high fidelity.

Each call advances every satellite one planning step (a day) in Orekit with the commanded area
and returns the fleet state the MPC re-plans from, built from Eckstein-Hechler mean elements:
radius r = r₀ + (a_mean − a_mean(0)), rate ω = √(μ/r³) (the planner's own relation), along-track
angle θ = unwrapped mean argument of latitude − its initial value. J2's common-mode drift of θ
cancels in the spacings the MPC constrains.
"""

from __future__ import annotations

import math
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from ..config.scenario import Density, Scenario
from ..config.schedule import AreaProfile
from ..config.timeutil import to_absolute_date
from ..orekit import runtime
from ..orekit.atmosphere import build_atmosphere
from ..orekit.forces import environment
from ..orekit.propagation import build_propagator, initial_orbit
from ..orekit.sampling import mean_circular_orbit, mean_converter
from ..orekit.space_weather import weather_grid_detector, weather_step_s
from .specs import density_spec, force_model_spec, member_orbit, spacecraft_spec


class OrekitPlant:
    """Callable `plant(state, u_m2, p, day) -> FleetState` for `planners.sin2017.mpc.run_mpc`."""

    def __init__(self, scenario: Scenario, density: Density, threads: int = 2):
        """`density`: one of the scenario's `truth.density` cases (a schema object)."""
        runtime.start()
        from org.orekit.forces.drag import TimeSpanDragForce

        env = environment()
        self.env, self.scenario, self.threads = env, scenario, threads
        self.epoch = to_absolute_date(scenario.epoch_utc)
        sc = scenario.spacecraft
        nominal = AreaProfile(sc.area_nominal_m2, (), ())
        density = density_spec(density)
        step = weather_step_s(density)
        end = self.epoch.shiftedBy(scenario.duration_days * 86400.0)
        atm = build_atmosphere(density, env.earth, sun=env.sun, span=(self.epoch, end, env.utc))
        forces, spacecraft = force_model_spec(scenario.truth), spacecraft_spec(sc)
        self.props, self.drags, self.converters = [], [], []
        self.area = np.full(len(scenario.fleet.members()), sc.area_nominal_m2)
        for k in range(len(scenario.fleet.members())):
            orbit = initial_orbit(member_orbit(scenario, k), self.epoch, env)
            prop = build_propagator(forces, spacecraft, orbit, nominal, atm, env, None, extendable_drag=True)
            if step:
                detector = weather_grid_detector(step, self.epoch, end, env.utc)
                if detector is not None:
                    prop.addEventDetector(detector)
            self.props.append(prop)
            # the schedule is not known ahead: each day adds its span to the drag force
            self.drags.append(next(f for f in prop.getAllForceModels() if isinstance(f, TimeSpanDragForce)))
            self.converters.append(mean_converter(scenario.truth.gravity.degree, self.epoch))
        first = [self._mean(k, prop.getInitialState().getOrbit()) for k, prop in enumerate(self.props)]
        self.a0_m = first[0][0]
        self.alpha0 = np.array([alpha for _, alpha in first])
        self.theta = np.zeros(len(self.props))

    def _mean(self, k: int, orbit) -> tuple[float, float]:
        mean = mean_circular_orbit(self.converters[k], orbit)
        return float(mean.getA()), float(mean.getAlphaM())

    def __call__(self, state, u_m2, p, day: int):
        from org.orekit.forces.drag import IsotropicDrag

        from ..planners.sin2017.model import FleetState

        start = self.epoch.shiftedBy(day * p.dt_s)
        stop = self.epoch.shiftedBy((day + 1) * p.dt_s)
        cd = self.scenario.spacecraft.drag_coefficient
        for k, area in enumerate(np.asarray(u_m2, float)):
            if area != self.area[k]:
                self.drags[k].addDragSensitiveValidAfter(IsotropicDrag(float(area), cd), start)
                self.area[k] = area

        def advance(k: int):
            final = self.props[k].propagate(stop)
            with runtime.jpype_lock:
                return self._mean(k, final.getOrbit())

        with ThreadPoolExecutor(max_workers=self.threads) as pool:
            means = list(pool.map(advance, range(len(self.props))))
        a = np.array([m[0] for m in means])
        alpha = np.array([m[1] for m in means])
        r = p.r0_m + (a - self.a0_m)
        omega = np.sqrt(p.mu_m3_s2 / r ** 3)
        # one day is ~15 revolutions: unwrap against the angle the mean motion predicts
        predicted = self.theta + omega * p.dt_s
        raw = alpha - self.alpha0
        self.theta = raw + 2 * math.pi * np.round((predicted - raw) / (2 * math.pi))
        return FleetState.from_absolute(r, omega, self.theta, (day + 1) * p.dt_s)
