"""One main gear's brake units as an FMI 2.0 co-simulation FMU (built with pythonfmu).

The FMU's step is the co-simulation step the JSBSim adapter uses
(:class:`brake_model.solvers.cosim.GearBrakes`, the kernel :mod:`brake_model.solvers.cosim_kernel`
built from :mod:`brake_model.laws`): no third statement of the physics. Its parameters are the
brake-unit layout of :mod:`brake_model.solvers.brake_unit` (SI, each with its FMI unit), with the
parameter file's values as start values; the master may change them before initialisation, and a
value outside its valid range is refused then, with an error in the FMU's log and an FMI error
status.

Inputs (held over a communication step): ground speed [m/s], the gear's normal load [N], the
pressure command [Pa] and the pedal [0..1] (the command is their sum, the pedal scaled by the
maximum pressure: drive one of them), the ambient temperature [K] and the air speed over the brakes
for their convection [m/s]. The FMU advances in internal steps of ``dt``, its inputs sampled at
the start of each (a sample-and-hold slave): a communication step of any size advances it to the
internal step nearest the step's end, so that its outputs lag the communication point by at most
dt / 2 (steps that are whole numbers of dt, as the DefaultExperiment's stepSize = dt, are exact).

What it refuses, with a logged reason naming the variable, its value and its range (pythonfmu
0.7 turns a doStep that returns False into fmi2Discard and a Python exception into fmi2Fatal:
fmi2Error cannot be returned from Python; see the README): a parameter outside its range at
initialisation; an input outside its physical range (INPUTS) at a step; a communication point that
is not where the last step ended; a step longer than ``max_communication_step``. A pressure
command above ``max_pressure`` is clipped to it (the hydraulics give no more), with a warning; a
heat stack hotter than ``heat_stack_temperature_limit`` logs a warning once.

``brake-model fmu`` writes a small script that subclasses :class:`BrakeGear` with the start values
of one parameter set, and pythonfmu packs it. The FMU needs a Python with this package installed
(pythonfmu's FMUs run their model in Python; ``needsExecutionTool`` is set).
"""
from __future__ import annotations

import math
from typing import Any
from xml.etree.ElementTree import Element, SubElement

from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real
from pythonfmu.enums import Fmi2Initial, Fmi2Status

from brake_model.solvers import brake_unit as bu
from brake_model.solvers import cosim_kernel as K
from brake_model.solvers.cosim import GearBrakes

#: FMI units by base-unit exponents (FMI 2.0 section 2.2.2)
UNITS: dict[str, dict[str, int]] = {
    "m": {"m": 1}, "s": {"s": 1}, "K": {"K": 1}, "m/s": {"m": 1, "s": -1}, "N": {"kg": 1, "m": 1, "s": -2},
    "Pa": {"kg": 1, "m": -1, "s": -2}, "Pa/s": {"kg": 1, "m": -1, "s": -3}, "J": {"kg": 1, "m": 2, "s": -2},
    "N.m": {"kg": 1, "m": 2, "s": -2}, "kg.m2": {"kg": 1, "m": 2}, "rad/s": {"rad": 1, "s": -1},
    "s/m": {"s": 1, "m": -1}, "J/K": {"kg": 1, "m": 2, "s": -2, "K": -1}, "m2": {"m": 2},
    "W/(m2.K)": {"kg": 1, "s": -3, "K": -1}, "1/K2": {"K": -2},
}

#: the brake-unit layout as FMU parameters: (index, name, unit or "" for dimensionless, lo, hi,
#: description); a value outside [lo, hi] is refused at initialisation
PARAMETERS: list[tuple[int, str, str, float, float, str]] = [
    (bu.U_R, "wheel_radius", "m", 0.1, 1.5, "dynamic rolling radius of the tire"),
    (bu.U_I, "wheel_inertia", "kg.m2", 1e-3, 500.0, "rotary inertia of a wheel, tire and rotors"),
    (bu.U_TAUF, "bearing_torque", "N.m", 0.0, 1e3, "bearing friction torque"),
    (bu.U_WEPS, "friction_smoothing_speed", "rad/s", 1e-4, 10.0, "Coulomb friction smoothed below this"),
    (bu.U_PEAK, "tire_peak_mu", "", 0.01, 1.5, "tire-runway peak friction coefficient at rest (A4)"),
    (bu.U_C4, "tire_speed_decay", "s/m", 0.0, 0.1, "C4 of the speed factor exp(-C4 v) (A4)"),
    (bu.U_VEPS, "slip_smoothing_speed", "m/s", 1e-4, 10.0, "slip regularised below this speed"),
    (bu.U_C1, "burckhardt_c1", "", 0.0, 10.0, "Burckhardt C1 (A1)"),
    (bu.U_C2, "burckhardt_c2", "", 0.0, 1e3, "Burckhardt C2 (A1)"),
    (bu.U_C3, "burckhardt_c3", "", 0.0, 10.0, "Burckhardt C3 (A1)"),
    (bu.U_TD, "actuator_dead_time", "s", 0.0, 1.0, "hydraulic dead time"),
    (bu.U_TAU, "actuator_time_constant", "s", 1e-4, 5.0, "first-order lag of the brake pressure"),
    (bu.U_RMAX, "actuator_max_rate", "Pa/s", 1e3, 1e10, "pressure rate limit"),
    (bu.U_PMAX, "max_pressure", "Pa", 1e5, 1e8, "maximum brake pressure"),
    (bu.U_IDEAL, "ideal_actuator", "", 0.0, 1.0, "1: the pressure follows the command at once"),
    (bu.U_ROTORS, "rotors_per_brake", "", 1.0, 20.0, "rotors (friction interfaces) of a brake (B1)"),
    (bu.U_RB, "friction_radius", "m", 0.01, 1.0, "effective friction radius (B1)"),
    (bu.U_AP, "piston_area", "m2", 1e-5, 0.1, "piston area of a brake (B2)"),
    (bu.U_MU0, "brake_mu_cold", "", 0.01, 1.0, "brake friction coefficient below the fade onset (B4)"),
    (bu.U_TSTAR, "fade_onset_temperature", "K", 200.0, 2000.0, "fade onset temperature (B4)"),
    (bu.U_XI, "fade_coefficient", "1/K2", 0.0, 1e-3, "fade coefficient (B4)"),
    (bu.U_CAP, "heat_capacity", "J/K", 1.0, 1e8, "heat capacity of one brake's heat stack"),
    (bu.U_AREA, "cooled_area", "m2", 1e-4, 100.0, "cooled area of one brake's heat stack"),
    (bu.U_COOLING, "cooling_correlation", "", 0.0, 1.0, "0: constant coefficient, 1: disc correlation (C7)"),
    (bu.U_ALPHA, "cooling_coefficient", "W/(m2.K)", 0.0, 1e4, "combined convection and radiation coefficient"),
    (bu.U_EPS, "emissivity", "", 0.0, 1.0, "heat-stack emissivity (with the correlation)"),
    (bu.U_KD, "air_conductivity_over_diameter", "W/(m2.K)", 0.0, 10.0, "lambda_air / D of the correlation"),
    (bu.U_REV, "reynolds_per_speed", "s/m", 0.0, 1e7, "Reynolds number per m/s of air speed (C7)"),
    (bu.U_CLAM, "correlation_laminar", "", 0.0, 10.0, "laminar constant of the correlation (C7)"),
    (bu.U_CTURB, "correlation_turbulent", "", 0.0, 10.0, "turbulent constant of the correlation (C7)"),
    (bu.U_FLOOR, "still_air_coefficient", "W/(m2.K)", 0.0, 1e3, "cooling coefficient in still air"),
    (bu.U_AS, "anti_skid", "", 0.0, 1.0, "1: the anti-skid channel is on"),
    (bu.U_SHI, "anti_skid_release_slip", "", 0.0, 1.0, "slip above which the anti-skid releases"),
    (bu.U_SLO, "anti_skid_reapply_slip", "", 0.0, 1.0, "slip below which it reapplies"),
    (bu.U_RF, "anti_skid_release_factor", "", 0.0, 1.0, "pressure kept at a release"),
    (bu.U_RR, "anti_skid_reapply_rate", "Pa/s", 0.0, 1e10, "pressure rate of a reapplication"),
    (bu.U_VMIN, "anti_skid_min_speed", "m/s", 0.0, 50.0, "the anti-skid works above this speed"),
    (bu.U_TS, "anti_skid_sample_time", "s", 0.0, 0.1, "the anti-skid's sample time"),
    (bu.U_DEEP, "anti_skid_deep_skid_slip", "", 0.0, 1.0, "slip of a deep skid (full release)"),
]
#: the other parameters: name -> (unit, lo, hi, description)
GEAR_PARAMETERS = {
    "wheels": ("", 1.0, 16.0, "braked wheels on this gear"),
    "dt": ("s", 1e-4, 0.05, "internal step; a communication step is a whole number of them"),
    "initial_brake_temperature": ("K", 200.0, 1500.0, "heat-stack temperature at the start"),
    "initial_ground_speed": ("m/s", 0.0, 150.0, "the wheels roll at this speed at the start"),
    "heat_stack_temperature_limit": ("K", 300.0, 3000.0, "the heat stack's limit (the design MBE's): a warning "
                                                          "is logged when a stack passes it"),
    "max_communication_step": ("s", 1e-4, 3600.0, "the longest communication step taken (a longer one is "
                                                   "refused: it would block the master)"),
}
#: inputs: name -> (unit, start, lo, hi, description); a value outside [lo, hi] is refused at the step
INPUTS = {
    "ground_speed": ("m/s", 0.0, 0.0, 150.0, "ground speed of the airplane (a transport airplane's stop)"),
    "normal_load": ("N", 0.0, 0.0, 1e7, "normal load of the gear, split evenly over its wheels (0 to 1,000 t)"),
    "pressure_command": ("Pa", 0.0, 0.0, 1e8, "brake pressure command (above max_pressure: clipped to it)"),
    "pedal": ("", 0.0, 0.0, 1.0, "pedal deflection 0..1, scaled by max_pressure and added to pressure_command"),
    "ambient_temperature": ("K", 288.15, 180.0, 700.0, "air temperature around the heat stacks (the coldest "
                                                       "day to a hot wheel well)"),
    "airspeed": ("m/s", 0.0, 0.0, 200.0, "air speed over the brakes, for their convection"),
}


class _UnitReal(Real):
    """A Real with its FMI unit (pythonfmu 0.7 writes none)."""

    def __init__(self, name: str, unit: str, **kw: Any) -> None:
        super().__init__(name, **kw)
        self.unit = unit

    def to_xml(self) -> Element:
        node = super().to_xml()
        if self.unit:
            node.find("Real").set("unit", self.unit)  # type: ignore[union-attr]
        return node


class BrakeGear(Fmi2Slave):
    """The FMU's model: subclassed by the generated script with the start values (``START``)."""

    START: dict[str, float] = {}
    author = "brake-model"
    description = "brake units of one main gear (wheels, brakes, heat stacks, actuator, anti-skid)"

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        for _i, name, unit, _lo, _hi, text in PARAMETERS:
            self._parameter(name, unit, text)
        for name, (unit, _lo, _hi, text) in GEAR_PARAMETERS.items():
            self._parameter(name, unit, text)
        for name, (unit, start, _lo, _hi, text) in INPUTS.items():
            setattr(self, name, start)
            self.register_variable(_UnitReal(name, unit, causality=Fmi2Causality.input,
                                             variability=Fmi2Variability.continuous, description=text))
        self.gear: GearBrakes | None = None
        self._outputs()
        from pythonfmu.default_experiment import DefaultExperiment
        # a master that follows the DefaultExperiment (FMPy's simulate_fmu) steps by dt
        self.default_experiment = DefaultExperiment(start_time=0.0, stop_time=10.0,
                                                    step_size=float(self.START.get("dt", 1.0 / 120.0)))
        self._start_time = 0.0          #: the experiment's start [s]
        self._comm_time = 0.0           #: where the last communication step ended [s]
        self._steps = 0                 #: internal steps taken
        self._warned: set[str] = set()

    def _parameter(self, name: str, unit: str, text: str) -> None:
        setattr(self, name, float(self.START.get(name, 0.0)))
        self.register_variable(_UnitReal(name, unit, causality=Fmi2Causality.parameter,
                                         variability=Fmi2Variability.fixed, description=text))

    def _outputs(self) -> None:
        n = int(self.START.get("wheels", 1))
        real = [("braking_force", "N", "braking force of the gear (positive retarding)"),
                ("slip", "", "longitudinal slip of the gear's wheels"),
                ("wheel_speed", "rad/s", "wheel angular speed"),
                ("brake_pressure", "Pa", "brake pressure"),
                ("brake_mu", "", "brake friction coefficient (after fade)"),
                ("brake_heat", "J", "heat into the gear's heat stacks (the brake_heat_* of the commands)"),
                ("tire_slip_energy", "J", "energy dissipated by the gear's tire slip"),
                ("max_heat_stack_temperature", "K", "hottest heat stack of the gear")]
        real += [(f"heat_stack_temperature_{k + 1}", "K", f"heat-stack temperature of brake {k + 1}") for k in range(n)]
        for name, unit, text in real:
            setattr(self, name, 0.0)
            self.register_variable(_UnitReal(name, unit, causality=Fmi2Causality.output,
                                             variability=Fmi2Variability.continuous, initial=Fmi2Initial.calculated,
                                             description=text))
        self.anti_skid_release = 0
        self.register_variable(Integer("anti_skid_release", causality=Fmi2Causality.output,
                                       variability=Fmi2Variability.discrete, initial=Fmi2Initial.calculated,
                                       description="1 while the anti-skid releases the first wheel"))

    def to_xml(self, model_options: dict[str, str] = dict()) -> Element:  # noqa: B006 - pythonfmu's signature
        root = super().to_xml(model_options)
        defs = Element("UnitDefinitions")
        for name, exps in UNITS.items():
            SubElement(SubElement(defs, "Unit", name=name), "BaseUnit", {k: str(v) for k, v in exps.items()})
        root.insert(list(root).index(root.find("CoSimulation")) + 1, defs)  # type: ignore[arg-type]
        # the outputs are calculated at initialisation too (FMI 2.0 section 2.2.8)
        structure = root.find("ModelStructure")
        initial = SubElement(structure, "InitialUnknowns")  # type: ignore[arg-type]
        for i, v in enumerate(self.vars.values()):
            if v.causality == Fmi2Causality.output:
                SubElement(initial, "Unknown", index=str(i + 1))
        return root

    # ------------------------------------------------------------------ FMI calls
    def setup_experiment(self, start_time: float, stop_time: float | None = None,
                         tolerance: float | None = None) -> None:
        self._start_time = self._comm_time = float(start_time)

    def exit_initialization_mode(self) -> None:
        """Check every parameter, then build the gear (an error in the log and an FMI error status
        for a value outside its range)."""
        bad = [(n, getattr(self, n), lo, hi) for _i, n, _u, lo, hi, _t in PARAMETERS
               if not (math.isfinite(getattr(self, n)) and lo <= getattr(self, n) <= hi)]
        bad += [(n, getattr(self, n), lo, hi) for n, (_u, lo, hi, _t) in GEAR_PARAMETERS.items()
                if not (math.isfinite(getattr(self, n)) and lo <= getattr(self, n) <= hi)]
        if not bad and int(self.wheels) != int(self.START.get("wheels", self.wheels)):
            bad.append(("wheels", self.wheels, self.START["wheels"], self.START["wheels"]))
        if bad:
            msg = "; ".join(f"{n} = {v:g} is outside [{lo:g}, {hi:g}]" for n, v, lo, hi in bad)
            self.log(f"brake-model: parameter refused: {msg}", Fmi2Status.error)
            raise ValueError(msg)
        import numpy as np
        unit = np.zeros(bu.NU)
        for i, name, *_ in PARAMETERS:
            unit[i] = getattr(self, name)
        self.gear = GearBrakes(unit, self.dt, self.initial_ground_speed, int(self.wheels),
                               self.initial_brake_temperature)
        self._read()

    def do_step(self, current_time: float, step_size: float) -> bool:
        """Advance to the internal step nearest the end of the communication step, the inputs held;
        a step refused (see the module docstring) logs why and returns False (fmi2Discard)."""
        assert self.gear is not None
        why = self._refused(current_time, step_size)
        if why:
            self.log(f"brake-model: step refused: {why}", Fmi2Status.error)
            return False
        p_cmd = self.pressure_command + self.pedal * self.max_pressure
        if p_cmd > self.max_pressure:
            self._warn("pressure", f"pressure command {p_cmd:g} Pa clipped to max_pressure = {self.max_pressure:g} Pa")
            p_cmd = self.max_pressure
        end = current_time + step_size
        target = round((end - self._start_time) / self.dt)
        for _ in range(max(target - self._steps, 0)):
            self.braking_force = self.gear.step(self.ground_speed, self.normal_load, p_cmd, self.ambient_temperature,
                                                airspeed=self.airspeed)
        self._steps = max(target, self._steps)
        self._comm_time = end
        self._read()
        if self.max_heat_stack_temperature > self.heat_stack_temperature_limit:
            self._warn("limit", f"heat stack at {self.max_heat_stack_temperature:.1f} K, beyond its limit "
                                f"heat_stack_temperature_limit = {self.heat_stack_temperature_limit:.1f} K")
        return True

    def _refused(self, current_time: float, step_size: float) -> str:
        """Why a step cannot be taken ("" if it can): the time, the step, the inputs."""
        tol = 1e-9 * max(1.0, abs(self._comm_time))
        if not math.isfinite(current_time) or abs(current_time - self._comm_time) > tol:
            return (f"communication point {current_time:g} s is not where the last step ended "
                    f"({self._comm_time:g} s): the FMU cannot jump in time")
        if not (math.isfinite(step_size) and 0.0 < step_size <= self.max_communication_step):
            return (f"communication step {step_size:g} s is outside (0, {self.max_communication_step:g}] s "
                    f"(max_communication_step)")
        for name, (unit, _start, lo, hi, _text) in INPUTS.items():
            v = getattr(self, name)
            if not (math.isfinite(v) and lo <= v <= hi):
                return f"input {name} = {v:g}{' ' + unit if unit else ''} is outside [{lo:g}, {hi:g}]"
        return ""

    def _warn(self, key: str, message: str) -> None:
        """A warning logged once per kind (a master steps thousands of times)."""
        if key not in self._warned:
            self._warned.add(key)
            self.log(f"brake-model: {message}", Fmi2Status.warning)

    def _read(self) -> None:
        g = self.gear
        assert g is not None
        w = g.wheels[0]
        self.slip, self.wheel_speed, self.brake_pressure = w.slip, w.w, w.p
        self.brake_mu = float(g.W[0, K.W_MUB])
        temps = g.temperatures
        for k, t in enumerate(temps):
            setattr(self, f"heat_stack_temperature_{k + 1}", t)
        self.max_heat_stack_temperature = max(temps)
        self.brake_heat = sum(ws.e_brake for ws in g.wheels)
        self.tire_slip_energy = sum(ws.e_slip for ws in g.wheels)
        self.anti_skid_release = int(w.mode == "RELEASE")
